#include "multigoal/optimisation/goal_set_optimiser.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "multigoal/collision/path_referee.h"
#include "multigoal/core/errors.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/inverse_kinematics.h"
#include "multigoal/kinematics/path_length.h"
#include "multigoal/kinematics/pose.h"

namespace multigoal::optimisation {

std::optional<GoalMode> parseGoalMode(const std::string& text) {
  if (text == "discrete") return GoalMode::kDiscrete;
  if (text == "continuous") return GoalMode::kContinuous;
  return std::nullopt;
}

const char* toString(GoalMode mode) {
  return mode == GoalMode::kContinuous ? "continuous" : "discrete";
}

std::string unsupportedMode(Backend backend, GoalMode mode) {
  if (backend == Backend::kCeres && mode == GoalMode::kContinuous) {
    return "ceres solves the discrete mode only (its end point is fixed)";
  }
  return "";
}

std::string recheck(const collision::CollisionWorld& world,
                    const std::vector<Configuration>& path) {
  return collision::pathProblem(world, path);
}

namespace {

// The initial path's offset configuration: the full approach distance when it is reachable,
// else the farthest of 3/4, 1/2 and 1/4 of it that is.
std::optional<Configuration> approachPoint(const kinematics::UrModel& model, const Configuration& q,
                                           const Pose& X_FT, const Eigen::Vector3d& axis_T,
                                           double distance) {
  for (double f : {1.0, 0.75, 0.5, 0.25}) {
    if (auto c = backedOff(model, q, X_FT, axis_T, f * distance)) return c;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Configuration> backedOff(const kinematics::UrModel& model, const Configuration& q,
                                       const Pose& X_FT, const Eigen::Vector3d& axis_T,
                                       double distance) {
  Pose X_WT = kinematics::flangePose(model, q) * X_FT;
  X_WT.translation() -= distance * (X_WT.linear() * axis_T.normalized());
  const auto ik = kinematics::inverseKinematics(model, X_WT * X_FT.inverse(), q[5]);
  std::optional<Configuration> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Configuration& s : ik) {
    Configuration unwrapped = q;
    for (int j = 0; j < 6; ++j) unwrapped[j] += kinematics::wrapToPi(s[j] - q[j]);
    const double d = (unwrapped - q).norm();
    if (d < best_distance) {
      best_distance = d;
      best = unwrapped;
    }
  }
  return best;
}

OptimisationResult optimiseToGoalSet(
    const collision::CollisionWorld& world, const Configuration& start,
    const goalsets::GoalSet& goals, const OptimiserOptions& options,
    const std::function<bool(const OptimisationResult&)>& after_start) {
  if (goals.empty()) throw InvalidArgument("the goal set is empty");
  if (const std::string why = collision::startProblem(world, start); !why.empty()) {
    throw InvalidArgument(why);
  }
  if (const std::string why = unsupportedMode(options.backend, options.mode); !why.empty()) {
    throw InvalidArgument(why);
  }
  const auto begin = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  ProblemOptions problem_options = options.problem;
  if (options.use_distance_field && !problem_options.field) {
    problem_options.field =
        std::make_shared<collision::DistanceField>(collision::distanceField(world, options.field));
  }
  std::optional<Configuration> start_off;
  if (options.approach_distance > 0.0) {
    start_off = approachPoint(world.model(), start, options.X_FT, options.approach_axis_T,
                              options.approach_distance);
  }
  OptimisationResult best;
  best.backend = toString(options.backend);
  double best_length = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> order(goals.size());
  for (std::size_t g = 0; g < order.size(); ++g) order[g] = g;
  if (options.nearest_first) {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return (goals[a].q - start).squaredNorm() < (goals[b].q - start).squaredNorm();
    });
  }
  for (const std::size_t g : order) {
    const auto& goal = goals[g];
    const double left = options.max_seconds - elapsed();
    if (left <= 0.0) {
      if (best.status != OptimisationResult::Status::kSolved) best.stop_reason = "time budget";
      break;
    }
    ++best.starts;
    if (!world.isValid(goal.q)) {
      best.progress.emplace_back(elapsed(), best_length);
      if (after_start && !after_start(best)) break;
      continue;  // an end point in collision cannot give a feasible result
    }
    ProblemOptions po = problem_options;
    if (options.approach_distance > 0.0) {
      const auto goal_off = approachPoint(world.model(), goal.q, options.X_FT,
                                          options.approach_axis_T, options.approach_distance);
      if (start_off) po.via.push_back(*start_off);
      if (goal_off) po.via.push_back(*goal_off);
    }
    std::optional<TrajectoryProblem> problem;
    if (options.mode == GoalMode::kDiscrete) {
      problem.emplace(world, start, goal.q, po);
    } else {
      GoalPoseConstraint c;
      c.X_FT = options.X_FT;
      c.X_WT = goals.flangePoses()[static_cast<std::size_t>(goal.pose_index)] * options.X_FT;
      c.free_axis_W = options.free_axis_W;
      problem.emplace(world, start, c, goal.q, po);
    }
    const Pose target =
        goals.flangePoses()[static_cast<std::size_t>(goal.pose_index)] * options.X_FT;
    // Why a path fails: the dense re-check, and in the continuous mode the end off the goal
    // pose (or region) by more than the solver's tolerance.
    const auto failureOf = [&](const std::vector<Configuration>& p) {
      std::string why = recheck(world, p);
      if (why.empty() && options.mode == GoalMode::kContinuous) {
        const Pose tcp = kinematics::flangePose(world.model(), p.back()) * options.X_FT;
        const bool position = kinematics::translationError(tcp, target) < 1e-4;
        const bool orientation =
            options.free_axis_W
                ? tcp.linear().col(1).cross(options.free_axis_W->normalized()).norm() < 1e-3
                : kinematics::rotationError(tcp, target) < 1e-3;
        if (!position || !orientation) why = "end point off the goal";
      }
      return why;
    };
    // The solver's iterates are not all feasible (an interior-point method's need not be, and
    // one stopped at its limit may end in contact): the result is the cheapest iterate that
    // passes the re-check. Iterates are kept and re-checked afterwards, cheapest first, so
    // that usually one or two re-checks are made rather than one per iteration.
    std::vector<std::pair<double, Eigen::VectorXd>> iterates;
    SolverOptions solver = options.solver;
    solver.max_seconds = std::min(solver.max_seconds, left);
    solver.on_iterate = [&](const Eigen::VectorXd& x, double cost) {
      iterates.emplace_back(cost, x);
      return true;
    };
    const SolveResult r = solve(options.backend, *problem, problem->initialGuess(), solver);
    best.iterations += r.iterations;
    best.converged_starts += r.converged ? 1 : 0;
    std::vector<Configuration> path = problem->path(r.x);
    std::string failure = failureOf(path);
    double cost = r.cost;
    std::stable_sort(iterates.begin(), iterates.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [c, x] : iterates) {
      if (failure.empty() && !(c < r.cost)) break;  // the final point is as cheap and feasible
      std::vector<Configuration> candidate = problem->path(x);
      if (failureOf(candidate).empty()) {
        path = std::move(candidate);
        cost = c;
        failure.clear();
        break;
      }
    }
    if (failure.empty()) {
      ++best.feasible_starts;
      const double length = kinematics::pathLength(path);
      if (length < best_length) {
        best_length = length;
        best.status = OptimisationResult::Status::kSolved;
        best.path = path;
        best.length = length;
        best.cost = cost;
        best.goal = goal;
        best.stop_reason = r.stop_reason;
      }
    } else if (best.status != OptimisationResult::Status::kSolved) {
      best.stop_reason = r.stop_reason + "; re-check: " + failure;
    }
    best.progress.emplace_back(elapsed(), best_length);
    if (after_start && !after_start(best)) break;
  }
  best.seconds = elapsed();
  if (best.status == OptimisationResult::Status::kSolved) {
    best.nearest_goal = goals[goals.nearest(best.path.back())];
    best.nearest_goal_distance = (best.nearest_goal.q - best.path.back()).norm();
  }
  return best;
}

}  // namespace multigoal::optimisation
