#include "multigoal/planners/plan.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Console.h>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <mutex>

#include "multigoal/collision/path_referee.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/stopwatch.h"
#include "multigoal/kinematics/path_length.h"
#include "multigoal/planners/best_so_far.h"
#include "multigoal/planners/optimiser_planner.h"
#include "multigoal/sampling/ompl_adapters.h"
#include "multigoal/sampling/rrt_connect_star.h"

namespace multigoal::planners {
namespace {

namespace ob = ompl::base;

// OMPL's messages, for a library user as for the CLI: to stderr, warnings and errors only, unless
// the program has asked otherwise (another handler installed, or a level other than OMPL's
// default, debug) before its first run. OMPL's own handler prints debug and info lines on stdout.
class StderrOutput : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* filename,
           int line) override {
    static const char* const kLevels[] = {"Debug", "Info", "Warning", "Error"};
    const int l = static_cast<int>(level);
    std::cerr << (l >= 0 && l < 4 ? kLevels[l] : "OMPL") << ": " << text;
    if (level >= ompl::msg::LOG_WARN && filename != nullptr) {
      std::cerr << " (" << filename << ":" << line << ")";
    }
    std::cerr << '\n';
  }
};

void quietOmplOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    static StderrOutput to_stderr;
    if (dynamic_cast<ompl::msg::OutputHandlerSTD*>(ompl::msg::getOutputHandler()) == nullptr) {
      return;  // the program's own handler
    }
    ompl::msg::useOutputHandler(&to_stderr);
    if (ompl::msg::getLogLevel() == ompl::msg::LOG_DEBUG) {
      ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    }
  });
}

// The problem's exact solution, when it ends at a goal of the set: its configurations and the
// goal's index (-1 and no path otherwise: some planners end within a tolerance of a goal).
int solutionPath(const sampling::Problem& problem, kinematics::Path& path) {
  path.clear();
  if (!problem.pdef->hasExactSolution()) return -1;
  auto* solution = problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  const int g = problem.goal->indexOf(solution->getStates().back());
  if (g < 0) return -1;
  path = sampling::toPath(solution->getStates());
  return g;
}

// At each checkpoint the best path of the record (a planner's best so far after each start or
// improvement, in time order) by then; at the last, the run's end (an optimiser's last start
// may end just past the budget).
std::vector<PlanResult::Snapshot> snapshotsOf(const std::vector<BestSoFar>& record,
                                              const BestSoFar& end, const Budget& budget,
                                              const std::vector<double>& checkpoints) {
  const bool by_iterations = budget.byIterations();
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
// the sampling family's ends exactly at one.
void finishResult(const sampling::Problem& problem, PlanResult& result) {
  if (!result.snapshots.back().path.empty()) {
    result.status = PlanResult::Status::kSolved;
    result.path = result.snapshots.back().path;
  }
  refereeResult(*problem.world, result);  // the snapshots' paths and the result's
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
PlannerSettings runSettings(const sampling::Problem& problem, const Budget& budget,
                            std::uint64_t seed, const optimisation::OptimiserOptions& optimiser) {
  PlannerSettings settings;
  settings.world = problem.world;
  settings.seed = seed;
  settings.optimiser = optimiser;
  settings.budget = budget;
  return settings;
}

// A planner solved once that records its best so far (the optimiser, the hybrid): one solve()
// within the budget (the optimiser polls the condition between starts, its own budget bounds
// each start), the anytime record from OMPL's intermediate-solution callback (the road
// planSampling reads the sampling family's on) at the time of the planner's record entry,
// and each checkpoint's best path from the record.
PlanResult planRecorded(const sampling::Problem& problem, const PlannerId& id, const Budget& budget,
                        std::uint64_t seed, const std::vector<double>& checkpoints,
                        const optimisation::OptimiserOptions& optimiser,
                        optimisation::OptimisationResult* optimiser_result) {
  const bool unbounded = budget.isUnbounded();
  if (unbounded && id.family != Family::kOptimiser) {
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
        planner->solve(budget.byIterations() || unbounded
                           ? ompl::base::plannerNonTerminatingCondition()
                           : ompl::base::timedPlannerTerminationCondition(budget.seconds()));
    result.reason = status.asString();
  }
  result.planning_time = ours->end().time;
  result.iterations = ours->end().iterations;
  result.time_to_first_solution = timeToFirstSolution(*planner, result.progress);
  result.snapshots =
      snapshotsOf(ours->record(), ours->end(), budget, budgetMarks(budget, checkpoints));
  finishResult(problem, result);
  if (optimiser_result != nullptr) {
    if (const auto* o = dynamic_cast<const OptimiserPlanner*>(planner.get())) {
      *optimiser_result = o->result();
    }
  }
  return result;
}

PlanResult planSampling(const sampling::Problem& problem, const PlannerId& id, const Budget& budget,
                        std::uint64_t seed, const std::vector<double>& checkpoints) {
  PlanResult result;
  result.planner = id.name;
  problem.pdef->clearSolutionPaths();
  problem.pdef->setOptimizationObjective(
      std::make_shared<ob::PathLengthOptimizationObjective>(problem.si));
  PlannerSettings settings;
  settings.seed = seed;
  settings.budget = budget;
  ob::PlannerPtr planner = makePlanner(id, problem.si, settings);
  planner->setProblemDefinition(problem.pdef);
  planner->setup();
  // A planner that declares max_iterations (RRTConnect*) counts its own iterations and reports
  // them as the progress property "iterations INTEGER"; OMPL's planners count one iteration
  // per evaluation of their termination condition. Every planner reports its improvements
  // through the problem's intermediate-solution callback: the anytime record.
  const bool own_iterations = planner->params().hasParam("max_iterations");
  const auto& goals = problem.goal->goalSet();

  const Stopwatch clock;
  auto elapsed = [&clock] { return clock.seconds(); };
  auto rankOfState = [&](const ob::State* s) {
    const int i = problem.goal->indexOf(s);
    return i < 0 ? 0 : goals[static_cast<std::size_t>(i)].rank;
  };
  const sampling::IntermediateSolutionScope record(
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
    if (!budget.byIterations()) {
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

}  // namespace

std::vector<double> budgetMarks(const Budget& budget, const std::vector<double>& checkpoints) {
  const double total = budget.total();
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
  kinematics::Path checked;
  std::string why;
  auto rejected = [&](const kinematics::Path& path) {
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

PlanResult plan(const sampling::Problem& problem, const PlannerId& id, const Budget& budget,
                std::uint64_t seed, const std::vector<double>& checkpoints,
                const optimisation::OptimiserOptions& optimiser,
                optimisation::OptimisationResult* optimiser_result) {
  quietOmplOnce();
  if (id.family == Family::kSampling) {
    if (budget.isUnbounded()) {
      throw InvalidArgument("planner " + id.name +
                            ": an unbounded time budget is the "
                            "optimiser's alone (every start runs)");
    }
    return planSampling(problem, id, budget, seed, checkpoints);
  }
  return planRecorded(problem, id, budget, seed, checkpoints, optimiser, optimiser_result);
}

PlanResult plan(const PreparedQuery& query, const PlannerId& id, const Budget& budget,
                const std::vector<double>& checkpoints,
                const optimisation::OptimiserOptions* optimiser,
                optimisation::OptimisationResult* optimiser_result) {
  if (!query.start_problem.empty()) {
    throw InvalidArgument("query " + std::to_string(query.index) + ": " + query.start_problem);
  }
  if (query.goals.empty()) {
    PlanResult none;
    none.planner = id.name;
    none.reason = "no goal configuration";
    none.snapshots.resize(checkpoints.empty() ? 0 : budgetMarks(budget, checkpoints).size());
    return none;
  }
  return plan(sampling::makeProblem(query.world, query.start, query.goals), id, budget, query.seed,
              checkpoints, optimiser != nullptr ? *optimiser : query.optimiser, optimiser_result);
}

}  // namespace multigoal::planners

namespace multigoal::planners {

bool reachable(const collision::CollisionWorld& world, const kinematics::Configuration& start,
               const goalsets::GoalSet& goals, std::uint64_t iterations, std::uint64_t seed) {
  if (goals.empty() || !world.isValid(start)) return false;
  const sampling::Problem problem =
      sampling::makeProblem(std::make_shared<collision::CollisionWorld>(world), start, goals);
  sampling::RRTConnectStar::Options options;
  options.shortcut = false;
  options.seed = seed;
  options.max_iterations = iterations;
  options.stop_at_first_solution = true;
  sampling::RRTConnectStar planner(problem.si, options);
  planner.setProblemDefinition(problem.pdef);
  planner.setup();
  return planner.solve(ompl::base::plannerNonTerminatingCondition()) ==
         ompl::base::PlannerStatus::EXACT_SOLUTION;
}

Reachability reachabilityWithin(std::uint64_t iterations) {
  Reachability r;
  r.test = [iterations](const collision::CollisionWorld& world,
                        const kinematics::Configuration& start, const goalsets::GoalSet& goals) {
    collision::CollisionWorld spheres = world;
    spheres.setChecker(collision::CollisionWorld::Checker::kSpheres);
    return reachable(spheres, start, goals, iterations);
  };
  r.description = "cuts kept when RRTConnect* reaches them within " + std::to_string(iterations) +
                  " iterations";
  return r;
}

}  // namespace multigoal::planners
