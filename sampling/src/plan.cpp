#include "multigoal/sampling/plan.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <algorithm>
#include <chrono>

#include "multigoal/collision/path_referee.h"
#include "multigoal/kinematics/path_length.h"
#include "multigoal/sampling/planner_factory.h"
#include "multigoal/sampling/rrt_connect_star.h"

namespace multigoal::sampling {
namespace ob = ompl::base;

namespace {

// The problem's exact solution, when it ends at a goal of the set: its configurations and the
// goal's index (-1 and no path otherwise: some planners end within a tolerance of a goal).
int solutionPath(const Problem& problem, Path& path) {
  path.clear();
  if (!problem.pdef->hasExactSolution()) return -1;
  auto* solution = problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  const int g = problem.goal->indexOf(solution->getStates().back());
  if (g < 0) return -1;
  path = toPath(solution->getStates());
  return g;
}

}  // namespace

std::vector<double> budgetMarks(const Budget& budget, const std::vector<double>& checkpoints) {
  const double total =
      budget.iterations > 0 ? static_cast<double>(budget.iterations) : budget.seconds;
  std::vector<double> marks;
  for (double c : checkpoints) {
    if (c > 0.0 && c < total) marks.push_back(c);
  }
  std::sort(marks.begin(), marks.end());
  marks.push_back(total);
  return marks;
}

double timeToFirstSolution(const ob::Planner& planner,
                           const std::vector<PlanResult::Progress>& progress) {
  const auto& properties = planner.getPlannerProgressProperties();
  if (const auto first = properties.find("time to first solution REAL");
      first != properties.end()) {
    return std::stod(first->second());
  }
  return progress.empty() ? -1.0 : progress.front().time;
}

void refereeResult(const collision::CollisionWorld& world, PlanResult& result) {
  const collision::PathReferee referee(world);
  Path checked;
  std::string why;
  auto rejected = [&](const Path& path) {
    if (path != checked) {
      checked = path;
      why = referee.reject(path);
      if (!why.empty()) ++result.referee_rejections;
    }
    return !why.empty();
  };
  for (auto& snap : result.snapshots) {
    if (!snap.path.empty() && rejected(snap.path)) snap.path.clear();
  }
  if (result.status == PlanResult::Status::kSolved && rejected(result.path)) {
    result.status = PlanResult::Status::kNoPath;
    result.reason = "path rejected by the exact re-check (" + why + ")";
    result.path.clear();
    result.goal_index = -1;
    result.length = 0.0;
  }
}

PlanResult plan(const Problem& problem, const std::string& planner_name, const Budget& budget,
                std::uint64_t seed, const std::vector<double>& checkpoints) {
  PlanResult result;
  result.planner = planner_name;
  problem.pdef->clearSolutionPaths();
  problem.pdef->setOptimizationObjective(
      std::make_shared<ob::PathLengthOptimizationObjective>(problem.si));
  ob::PlannerPtr planner = makePlanner(planner_name, problem.si, seed, budget.iterations);
  planner->setProblemDefinition(problem.pdef);
  planner->setup();
  // A planner that declares max_iterations (RRTConnect*) counts its own iterations and reports
  // them as the progress property "iterations INTEGER"; OMPL's planners count one iteration
  // per evaluation of their termination condition. Every planner reports its improvements
  // through the problem's intermediate-solution callback: the anytime record.
  const bool own_iterations = planner->params().hasParam("max_iterations");
  const auto& goals = problem.goal->goalSet();

  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto rankOfState = [&](const ob::State* s) {
    const int i = problem.goal->indexOf(s);
    return i < 0 ? 0 : goals[static_cast<std::size_t>(i)].rank;
  };
  const IntermediateSolutionScope record(
      *problem.pdef,
      [&, rankOfState](const ob::Planner*, const std::vector<const ob::State*>& states,
                       const ob::Cost cost) {
        if (!result.progress.empty() && cost.value() >= result.progress.back().cost) return;
        // OMPL hands the states goal-first for some planners: the goal end is the one in the set.
        const int rank =
            states.empty() ? 0 : std::max(rankOfState(states.front()), rankOfState(states.back()));
        result.progress.push_back({elapsed(), cost.value(), rank});
      });
  std::uint64_t evaluations = 0;
  auto iterations = [&]() -> std::uint64_t {
    if (!own_iterations) return evaluations;
    return std::stoull(planner->getPlannerProgressProperties().at("iterations INTEGER")());
  };

  // One solve() per checkpoint, each continuing the last (the planners keep their trees).
  ob::PlannerStatus status = ob::PlannerStatus::TIMEOUT;
  for (double mark : budgetMarks(budget, checkpoints)) {
    ob::PlannerTerminationCondition ptc = ob::plannerNonTerminatingCondition();
    if (budget.iterations == 0) {
      ptc = ob::timedPlannerTerminationCondition(std::max(0.0, mark - elapsed()));
    } else if (own_iterations) {
      planner->params().setParam("max_iterations",
                                 std::to_string(static_cast<std::uint64_t>(mark)));
    } else {
      const auto limit = static_cast<std::uint64_t>(mark);
      ptc =
          ob::PlannerTerminationCondition([&evaluations, limit] { return ++evaluations > limit; });
    }
    const ob::PlannerStatus s = planner->solve(ptc);
    if (s == ob::PlannerStatus::EXACT_SOLUTION || status != ob::PlannerStatus::EXACT_SOLUTION) {
      status = s;
    }
    if (checkpoints.empty()) break;
    PlanResult::Snapshot snap{mark, elapsed(), iterations(), {}, {}};
    const int g = solutionPath(problem, snap.path);
    if (g >= 0) snap.goal = goals[static_cast<std::size_t>(g)];
    result.snapshots.push_back(std::move(snap));
  }
  result.planning_time = elapsed();
  result.reason = status.asString();
  result.iterations = iterations();

  result.time_to_first_solution = timeToFirstSolution(*planner, result.progress);
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    result.goal_index = solutionPath(problem, result.path);
    if (result.goal_index >= 0) {
      result.status = PlanResult::Status::kSolved;
      result.goal = goals[static_cast<std::size_t>(result.goal_index)];
      result.length = kinematics::pathLength(result.path);
      if (result.time_to_first_solution < 0.0) result.time_to_first_solution = result.planning_time;
      if (result.progress.empty() || result.progress.back().cost > result.length + 1e-9) {
        result.progress.push_back({result.planning_time, result.length, result.goal.rank});
      }
    }
  }
  refereeResult(*problem.world, result);
  return result;
}

}  // namespace multigoal::sampling

namespace multigoal::sampling {

bool reachable(const collision::CollisionWorld& world, const Configuration& start,
               const goalsets::GoalSet& goals, std::uint64_t iterations, std::uint64_t seed) {
  if (goals.empty() || !world.isValid(start)) return false;
  const Problem problem =
      makeProblem(std::make_shared<collision::CollisionWorld>(world), start, goals);
  RRTConnectStar::Options options;
  options.shortcut = false;
  options.seed = seed;
  options.max_iterations = iterations;
  options.stop_at_first_solution = true;
  RRTConnectStar planner(problem.si, options);
  planner.setProblemDefinition(problem.pdef);
  planner.setup();
  return planner.solve(ompl::base::plannerNonTerminatingCondition()) ==
         ompl::base::PlannerStatus::EXACT_SOLUTION;
}

Reachability reachabilityWithin(std::uint64_t iterations) {
  Reachability r;
  r.test = [iterations](const collision::CollisionWorld& world, const Configuration& start,
                        const goalsets::GoalSet& goals) {
    collision::CollisionWorld spheres = world;
    spheres.setChecker(collision::CollisionWorld::Checker::kSpheres);
    return reachable(spheres, start, goals, iterations);
  };
  r.description = "cuts kept when RRTConnect* reaches them within " + std::to_string(iterations) +
                  " iterations";
  return r;
}

}  // namespace multigoal::sampling
