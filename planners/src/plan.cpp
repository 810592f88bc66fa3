#include "multigoal/planners/plan.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <algorithm>
#include <chrono>

#include "multigoal/collision/path_referee.h"
#include "multigoal/kinematics/path_length.h"
#include "multigoal/planners/optimiser_planner.h"
#include "multigoal/sampling/ompl_adapters.h"

namespace multigoal::planners {
namespace {

using sampling::PlanResult;

// At each checkpoint the best result of the starts finished by then; at the last, the
// optimiser's result when it returned (its last start may end just past the budget).
std::vector<PlanResult::Snapshot> snapshotsAfterStarts(const OptimiserPlanner& planner,
                                                       const sampling::Budget& budget,
                                                       const std::vector<double>& checkpoints) {
  const bool by_iterations = budget.iterations > 0;
  const optimisation::OptimisationResult& r = planner.result();
  std::vector<PlanResult::Snapshot> out;
  for (std::size_t c = 0; c < checkpoints.size(); ++c) {
    const double at = checkpoints[c];
    PlanResult::Snapshot s{at, 0.0, 0, {}, {}};
    if (c + 1 == checkpoints.size()) {
      s.time = r.seconds;
      s.iterations = static_cast<std::uint64_t>(r.iterations);
      if (r.status == optimisation::OptimisationResult::Status::kSolved) s.path = r.path;
    } else {
      for (const auto& st : planner.starts()) {
        const double when = by_iterations ? static_cast<double>(st.iterations) : st.time;
        if (when > at) break;
        s.time = st.time;
        s.iterations = st.iterations;
        s.path = st.path;
      }
      if (!by_iterations) s.time = std::max(s.time, std::min(at, r.seconds));
    }
    out.push_back(std::move(s));
  }
  return out;
}

PlanResult planOptimiser(const sampling::Problem& problem, const PlannerId& id,
                         const sampling::Budget& budget, std::uint64_t seed,
                         const std::vector<double>& checkpoints,
                         const optimisation::OptimiserOptions& optimiser) {
  const bool by_iterations = budget.iterations > 0;
  const std::vector<double> marks = sampling::budgetMarks(budget, checkpoints);

  PlannerSettings settings;
  settings.world = problem.world;
  settings.seed = seed;
  settings.optimiser = optimiser;
  if (by_iterations) {
    settings.max_iterations = budget.iterations;
  } else {
    settings.optimiser.max_seconds = budget.seconds;
  }
  const ompl::base::PlannerPtr planner = makePlanner(id, problem.si, settings);
  problem.pdef->clearSolutionPaths();
  planner->setProblemDefinition(problem.pdef);
  planner->setup();
  PlanResult result;
  result.planner = id.name;
  // The goal a path reaches is the one nearest its end (the continuous mode's end slides), as
  // sampling::plan's ends exactly at one.
  const goalsets::GoalSet& goals = problem.goal->goalSet();
  auto goalOf = [&](const kinematics::Path& path) { return goals[goals.nearest(path.back())]; };
  // Each improvement of the best path, told after the start that found it through OMPL's
  // intermediate-solution callback (the road sampling::plan reads the sampling family's on),
  // at the time of that start on the optimiser's own clock.
  const auto& ours = *planner->as<OptimiserPlanner>();
  {
    const sampling::IntermediateSolutionScope record(
        *problem.pdef,
        [&](const ompl::base::Planner*, const std::vector<const ompl::base::State*>& states,
            const ompl::base::Cost cost) {
          if (states.empty() || ours.starts().empty()) return;
          const int rank = goals[goals.nearest(sampling::toConfiguration(states.back()))].rank;
          result.progress.push_back({ours.starts().back().time, cost.value(), rank});
        });
    // The optimiser polls the condition between starts; its own budget bounds each start.
    const ompl::base::PlannerStatus status = planner->solve(
        by_iterations ? ompl::base::plannerNonTerminatingCondition()
                      : ompl::base::timedPlannerTerminationCondition(budget.seconds));
    result.reason = status.asString();
  }
  const optimisation::OptimisationResult& r = ours.result();
  result.planning_time = r.seconds;
  result.iterations = static_cast<std::uint64_t>(r.iterations);
  if (!result.progress.empty()) result.time_to_first_solution = result.progress.front().time;
  result.snapshots = snapshotsAfterStarts(ours, budget, marks);
  if (!result.snapshots.back().path.empty()) {
    result.status = PlanResult::Status::kSolved;
    result.path = result.snapshots.back().path;
  }
  sampling::refereeResult(*problem.world, result);  // the snapshots' paths and the result's
  for (auto& snap : result.snapshots) {
    if (!snap.path.empty()) snap.goal = goalOf(snap.path);
  }
  if (result.status == PlanResult::Status::kSolved) {
    result.length = kinematics::pathLength(result.path);
    result.goal_index = static_cast<int>(goals.nearest(result.path.back()));
    result.goal = goals[static_cast<std::size_t>(result.goal_index)];
  }
  return result;
}

}  // namespace

optimisation::OptimiserOptions taskOptions(const tasks::TaskContext& context,
                                           const tasks::Query& query) {
  optimisation::OptimiserOptions options;
  options.setTool(context.tool);
  if (query.has_region) options.free_axis_W = query.region.free_axis_W;
  return options;
}

sampling::PlanResult plan(const sampling::Problem& problem, const PlannerId& id,
                          const sampling::Budget& budget, std::uint64_t seed,
                          const std::vector<double>& checkpoints,
                          const optimisation::OptimiserOptions& optimiser) {
  if (id.family == Family::kSampling) {
    return sampling::plan(problem, id.name, budget, seed, checkpoints);
  }
  return planOptimiser(problem, id, budget, seed, checkpoints, optimiser);
}

}  // namespace multigoal::planners
