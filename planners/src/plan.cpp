#include "multigoal/planners/plan.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "multigoal/collision/path_referee.h"
#include "multigoal/core/errors.h"
#include "multigoal/kinematics/path_length.h"
#include "multigoal/planners/best_so_far.h"
#include "multigoal/planners/optimiser_planner.h"
#include "multigoal/sampling/ompl_adapters.h"

namespace multigoal::planners {
namespace {

using sampling::PlanResult;

// At each checkpoint the best path of the record (a planner's best so far after each start or
// improvement, in time order) by then; at the last, the run's end (an optimiser's last start
// may end just past the budget).
std::vector<PlanResult::Snapshot> snapshotsOf(const std::vector<BestSoFar>& record,
                                              const BestSoFar& end, const sampling::Budget& budget,
                                              const std::vector<double>& checkpoints) {
  const bool by_iterations = budget.iterations > 0;
  std::vector<PlanResult::Snapshot> out;
  for (std::size_t c = 0; c < checkpoints.size(); ++c) {
    const double at = checkpoints[c];
    PlanResult::Snapshot s{at, 0.0, 0, {}, {}};
    if (c + 1 == checkpoints.size()) {
      s.time = end.time;
      s.iterations = end.iterations;
      s.path = end.path;
    } else {
      for (const BestSoFar& b : record) {
        const double when = by_iterations ? static_cast<double>(b.iterations) : b.time;
        if (when > at) break;
        s.time = b.time;
        s.iterations = b.iterations;
        s.path = b.path;
      }
      if (!by_iterations) s.time = std::max(s.time, std::min(at, end.time));
    }
    out.push_back(std::move(s));
  }
  return out;
}

// The result's path, length and goal from its last snapshot, after the exact referee; the
// goal a path reaches is the one nearest its end (the continuous mode's end slides), as
// sampling::plan's ends exactly at one.
void finishResult(const sampling::Problem& problem, PlanResult& result) {
  if (!result.snapshots.back().path.empty()) {
    result.status = PlanResult::Status::kSolved;
    result.path = result.snapshots.back().path;
  }
  sampling::refereeResult(*problem.world, result);  // the snapshots' paths and the result's
  const goalsets::GoalSet& goals = problem.goal->goalSet();
  for (auto& snap : result.snapshots) {
    if (!snap.path.empty()) snap.goal = goals[goals.nearest(snap.path.back())];
  }
  if (result.status == PlanResult::Status::kSolved) {
    result.length = kinematics::pathLength(result.path);
    result.goal_index = static_cast<int>(goals.nearest(result.path.back()));
    result.goal = goals[static_cast<std::size_t>(result.goal_index)];
  }
}

// The planner's settings for a run of `budget`.
PlannerSettings runSettings(const sampling::Problem& problem, const sampling::Budget& budget,
                            std::uint64_t seed, const optimisation::OptimiserOptions& optimiser) {
  PlannerSettings settings;
  settings.world = problem.world;
  settings.seed = seed;
  settings.optimiser = optimiser;
  if (budget.iterations > 0) {
    settings.max_iterations = budget.iterations;
  } else {
    settings.optimiser.max_seconds = budget.seconds;
  }
  return settings;
}

// A planner solved once that records its best so far (the optimiser, the hybrid): one solve()
// within the budget (the optimiser polls the condition between starts, its own budget bounds
// each start), the anytime record from OMPL's intermediate-solution callback (the road
// sampling::plan reads the sampling family's on) at the time of the planner's record entry,
// and each checkpoint's best path from the record.
PlanResult planRecorded(const sampling::Problem& problem, const PlannerId& id,
                        const sampling::Budget& budget, std::uint64_t seed,
                        const std::vector<double>& checkpoints,
                        const optimisation::OptimiserOptions& optimiser,
                        optimisation::OptimisationResult* optimiser_result) {
  const bool unbounded = budget.iterations == 0 && !std::isfinite(budget.seconds);
  if (unbounded && (id.family != Family::kOptimiser || !(budget.seconds > 0.0))) {
    throw InvalidArgument("planner " + id.name +
                          ": an unbounded time budget is the optimiser's "
                          "alone (every start runs)");
  }
  const ompl::base::PlannerPtr planner =
      makePlanner(id, problem.si, runSettings(problem, budget, seed, optimiser));
  const auto* ours = dynamic_cast<const RecordsBestSoFar*>(planner.get());
  if (ours == nullptr) throw InvalidArgument("planner " + id.name + " keeps no record");
  problem.pdef->clearSolutionPaths();
  problem.pdef->setOptimizationObjective(
      std::make_shared<ompl::base::PathLengthOptimizationObjective>(problem.si));
  planner->setProblemDefinition(problem.pdef);
  planner->setup();
  PlanResult result;
  result.planner = id.name;
  {
    const goalsets::GoalSet& goals = problem.goal->goalSet();
    const sampling::IntermediateSolutionScope record(
        *problem.pdef,
        [&](const ompl::base::Planner*, const std::vector<const ompl::base::State*>& states,
            const ompl::base::Cost cost) {
          if (states.empty() || ours->record().empty()) return;
          // Every recorded planner tells its paths start first.
          const int rank = goals[goals.nearest(sampling::toConfiguration(states.back()))].rank;
          result.progress.push_back({ours->record().back().time, cost.value(), rank});
        });
    const ompl::base::PlannerStatus status =
        planner->solve(budget.iterations > 0 || unbounded
                           ? ompl::base::plannerNonTerminatingCondition()
                           : ompl::base::timedPlannerTerminationCondition(budget.seconds));
    result.reason = status.asString();
  }
  result.planning_time = ours->end().time;
  result.iterations = ours->end().iterations;
  result.time_to_first_solution = sampling::timeToFirstSolution(*planner, result.progress);
  result.snapshots =
      snapshotsOf(ours->record(), ours->end(), budget, sampling::budgetMarks(budget, checkpoints));
  finishResult(problem, result);
  if (optimiser_result != nullptr) {
    if (const auto* o = dynamic_cast<const OptimiserPlanner*>(planner.get())) {
      *optimiser_result = o->result();
    }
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
                          const optimisation::OptimiserOptions& optimiser,
                          optimisation::OptimisationResult* optimiser_result) {
  if (id.family == Family::kSampling) {
    if (!std::isfinite(budget.seconds) && budget.iterations == 0) {
      throw InvalidArgument("planner " + id.name +
                            ": an unbounded time budget is the "
                            "optimiser's alone (every start runs)");
    }
    return sampling::plan(problem, id.name, budget, seed, checkpoints);
  }
  return planRecorded(problem, id, budget, seed, checkpoints, optimiser, optimiser_result);
}

}  // namespace multigoal::planners
