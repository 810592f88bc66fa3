#include "multigoal/optimisation/goal_set_optimiser.h"

#include <chrono>
#include <limits>

#include "multigoal/core/errors.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/pose.h"

namespace multigoal::optimisation {

std::optional<GoalMode> parseGoalMode(const std::string& text) {
  if (text == "discrete") return GoalMode::kDiscrete;
  if (text == "continuous") return GoalMode::kContinuous;
  return std::nullopt;
}

std::string recheck(const collision::CollisionWorld& world,
                    const std::vector<Configuration>& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto report = world.check(path[i], false);
    if (!report.valid) return "waypoint " + std::to_string(i) + ": " + report.describe();
  }
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!world.isMotionValid(path[i - 1], path[i])) {
      return "segment " + std::to_string(i) + " is in collision";
    }
  }
  return "";
}

OptimisationResult optimiseToGoalSet(
    const collision::CollisionWorld& world, const Configuration& start,
    const goalsets::GoalSet& goals, const OptimiserOptions& options,
    const std::function<bool(const OptimisationResult&)>& after_start) {
  if (goals.empty()) throw InvalidArgument("the goal set is empty");
  const auto start_report = world.check(start);
  if (!start_report.valid) {
    throw InvalidArgument("start configuration is invalid: " + start_report.describe());
  }
  if (options.backend == Backend::kCeres && options.mode == GoalMode::kContinuous) {
    throw InvalidArgument("the Ceres backend solves the discrete mode only");
  }
  const auto begin = std::chrono::steady_clock::now();
  OptimisationResult best;
  best.backend = toString(options.backend);
  double best_length = std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const auto& goal = goals[g];
    ++best.starts;
    if (!world.isValid(goal.q)) {
      best.progress.emplace_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(),
          best_length);
      if (after_start && !after_start(best)) break;
      continue;  // an end point in collision cannot give a feasible result
    }
    std::optional<TrajectoryProblem> problem;
    if (options.mode == GoalMode::kDiscrete) {
      problem.emplace(world, start, goal.q, options.problem);
    } else {
      GoalPoseConstraint c;
      c.X_FT = options.X_FT;
      c.X_WT = goals.flangePoses()[static_cast<std::size_t>(goal.pose_index)] * options.X_FT;
      c.free_axis_W = options.free_axis_W;
      problem.emplace(world, start, c, goal.q, options.problem);
    }
    const SolveResult r = solve(options.backend, *problem, problem->initialGuess(), options.solver);
    best.iterations += r.iterations;
    best.converged_starts += r.converged ? 1 : 0;
    std::vector<Configuration> path = problem->path(r.x);
    std::string failure = recheck(world, path);
    if (failure.empty() && options.mode == GoalMode::kContinuous) {
      // The end must reach the goal pose (or region) within the solver's tolerance.
      const Pose tcp = kinematics::flangePose(world.model(), path.back()) * options.X_FT;
      const Pose target =
          goals.flangePoses()[static_cast<std::size_t>(goal.pose_index)] * options.X_FT;
      const bool position = kinematics::translationError(tcp, target) < 1e-4;
      const bool orientation =
          options.free_axis_W
              ? tcp.linear().col(1).cross(options.free_axis_W->normalized()).norm() < 1e-3
              : kinematics::rotationError(tcp, target) < 1e-3;
      if (!position || !orientation) failure = "end point off the goal";
    }
    if (failure.empty()) {
      ++best.feasible_starts;
      double length = 0.0;
      for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
      if (length < best_length) {
        best_length = length;
        best.status = OptimisationResult::Status::kSolved;
        best.path = path;
        best.length = length;
        best.cost = r.cost;
        best.goal = goal;
        best.stop_reason = r.stop_reason;
      }
    } else if (best.status != OptimisationResult::Status::kSolved) {
      best.stop_reason = r.stop_reason + "; re-check: " + failure;
    }
    best.progress.emplace_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(),
        best_length);
    if (after_start && !after_start(best)) break;
  }
  best.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (best.status == OptimisationResult::Status::kSolved) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& g : goals) {
      const double d = (g.q - best.path.back()).norm();
      if (d < nearest) {
        nearest = d;
        best.nearest_goal = g;
      }
    }
    best.nearest_goal_distance = nearest;
  }
  return best;
}

}  // namespace multigoal::optimisation
