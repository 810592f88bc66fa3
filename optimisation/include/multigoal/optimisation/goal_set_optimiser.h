#pragma once
/// \file
/// \brief The goal-set optimiser: one trajectory optimisation per goal of the selected subset
/// (multi-start), keeping the shortest result that passes a dense re-check by the collision
/// module. Discrete mode: each start's end point is that goal configuration, initialised with
/// the straight line to it. Continuous mode (after Dragan, Ratliff and Srinivasa 2011): the end
/// point is free but constrained to the goal's task pose (or goal region), started from that
/// goal configuration, so it can slide along the goal manifold.

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "multigoal/goalsets/goal_set.h"
#include "multigoal/optimisation/backends.h"

namespace multigoal::optimisation {

enum class GoalMode { kDiscrete, kContinuous };
std::optional<GoalMode> parseGoalMode(const std::string& text);  ///< discrete, continuous
const char* toString(GoalMode mode);                             ///< discrete, continuous

/// \brief Whether `backend` solves `mode`: every backend solves the discrete mode; Ceres, whose
/// end point is a fixed parameter block, not the continuous one. The one place the rule is
/// kept; "" when it does, else why not ("ceres solves the discrete mode only ...").
std::string unsupportedMode(Backend backend, GoalMode mode);

struct OptimiserOptions {
  Backend backend = Backend::kIpopt;
  GoalMode mode = GoalMode::kDiscrete;
  ProblemOptions problem;
  SolverOptions solver;
  /// \brief Continuous mode: the TCP y axis stays along this world axis and the rotation about
  /// it is free (the vine cut); unset: the full goal orientation is kept.
  std::optional<Eigen::Vector3d> free_axis_W;
  Pose X_FT = Pose::Identity();  ///< The tool, for the continuous mode's TCP pose.
  /// \brief The tool's approach (collision::Tool): with a positive distance the initial path
  /// backs the TCP out of the start pose along -axis, goes to the same offset before the goal
  /// and moves in (a pick from a bin), each offset configuration from the analytic IK on the
  /// configuration's own branch; otherwise the straight line.
  Eigen::Vector3d approach_axis_T = Eigen::Vector3d::UnitZ();
  double approach_distance = 0.0;
  /// \brief Distances from the scene's signed distance field (built once per call unless
  /// `problem.field` is given) rather than FCL's exact body distances.
  bool use_distance_field = true;
  collision::DistanceFieldOptions field;
  /// \brief Wall-clock budget for all starts (s): each start gets what is left (up to
  /// solver.max_seconds) and no start begins after it.
  double max_seconds = std::numeric_limits<double>::infinity();
  /// \brief Try the goals in order of joint-space distance from the start (the nearest first),
  /// not in the order given: with a budget, the starts most likely to pay come first.
  bool nearest_first = true;
  /// \brief Try the goals in order of their own start's cost before it is solved (the
  /// objective, smoothness plus obstacle penalty, at the straight or approach path), the
  /// cheapest first, instead of by distance: a goal whose straight path runs through an
  /// obstacle comes after one whose path is clear. Ties keep nearest_first's order.
  bool cheapest_initial_first = true;
  /// \brief Discrete mode: skip a goal whose straight-line distance from the start is no
  /// shorter than the best path found (no path to it can be shorter: a lower bound).
  bool prune_by_bound = true;
  /// \brief Paths from the start to a goal of the set (another planner's: the hybrid's
  /// sampled path), each tried as a start before the goals' own, in order: its interior
  /// vertices are the initial path's via configurations (no approach offsets) and its end's
  /// nearest goal is the start's goal. A path found elsewhere can be in another homotopy class
  /// than the straight line or the approach, which a local method cannot leave.
  std::vector<Path> initial_paths;
  /// \brief The length of a path already known (the hybrid's sampled one): with
  /// prune_by_bound, goals that cannot beat it are skipped as goals that cannot beat the best
  /// found. It does not enter the result, which holds the optimiser's own paths only.
  double incumbent_length = std::numeric_limits<double>::infinity();
  /// \brief Up to this many more starts for each goal whose own start (straight line or
  /// approach) gave no feasible result, each through one valid via configuration drawn about
  /// the middle of the start and the goal (each joint within max(0.5 rad, half its travel) of
  /// the midpoint, inside the limits): random restarts in the spirit of CHOMP's (Zucker et
  /// al. 2013), for the thin obstacle the straight line passes on the wrong side. They run
  /// after every goal's own start, round by round, with the budget left; a via whose straight
  /// lines cannot beat the best path is skipped. 0: none.
  int random_via_starts = 2;
  std::uint64_t seed = 1;  ///< Seeds the via draws: a run is repeatable for a seed.

  /// \brief Takes X_FT and the approach from the task's tool.
  void setTool(const collision::Tool& tool) {
    X_FT = tool.X_FT;
    approach_axis_T = tool.approach_axis_T;
    approach_distance = tool.approach_distance;
  }
};

/// \brief The configuration with the TCP moved `distance` along -axis_T (TCP frame) from its
/// pose at q, on q's IK branch and the nearest to q joint by joint; nullopt when unreachable.
std::optional<Configuration> backedOff(const kinematics::UrModel& model, const Configuration& q,
                                       const Pose& X_FT, const Eigen::Vector3d& axis_T,
                                       double distance);

/// \brief One result type for every backend.
struct OptimisationResult {
  enum class Status { kSolved, kNoFeasibleResult };
  Status status = Status::kNoFeasibleResult;
  std::string backend;
  Path path;
  double length = 0.0;   ///< Joint-space path length (rad).
  double cost = 0.0;     ///< F_s + F_o of the kept result.
  int iterations = 0;    ///< Summed over all starts.
  int evaluations = 0;   ///< Cost evaluations (SolveResult::evaluations), summed likewise.
  double seconds = 0.0;  ///< Wall time of all starts.
  int starts = 0;
  int converged_starts = 0;
  int feasible_starts = 0;  ///< Starts whose result passed the dense re-check.
  int via_starts = 0;       ///< Of `starts`, those through a random via (random_via_starts).
  /// \brief The goal of each start (an index into the goal set), in the order tried.
  std::vector<std::size_t> start_goals;
  /// \brief The goal the kept result was started from (discrete: where it ends).
  goalsets::GoalConfiguration goal;
  /// \brief Continuous mode: the goal-set configuration nearest the result's end point.
  goalsets::GoalConfiguration nearest_goal;
  double nearest_goal_distance = 0.0;
  std::string stop_reason;  ///< Of the kept start, or why none was kept.
  /// \brief Best length after each start (for anytime records), +inf before the first.
  std::vector<std::pair<double, double>> progress;  ///< (seconds, length)
};

/// \brief Why a result fails the dense re-check, or "" when it passes: every waypoint valid
/// (limits, collisions) and every segment valid at the world's motion resolution.
std::string recheck(const collision::CollisionWorld& world, const Path& path);

/// \brief Runs the multi-start over `goals` (already selected: closest-N or random-N). Throws
/// InvalidArgument when the start is invalid or the goal set empty. A configuration the set
/// holds twice (within 1e-12 rad) gets one own start, the first copy's. `after_start`
/// (optional) sees the result so far after each start and may return false to stop early.
OptimisationResult optimiseToGoalSet(
    const collision::CollisionWorld& world, const Configuration& start,
    const goalsets::GoalSet& goals, const OptimiserOptions& options,
    const std::function<bool(const OptimisationResult&)>& after_start = {});

}  // namespace multigoal::optimisation
