#pragma once
/// \file
/// \brief The timed trajectory a robot executes, checked the way returned paths are.
///
/// The time-optimal parameterisation (trajectory/time_optimal.h) rounds each corner of a path
/// with a circular blend within a deviation, and a blend leaves the straight segments that the
/// planner and the referee checked: beside an obstacle it can cut into it (a gripper finger
/// 3 mm into a shelf board, on a path whose segments are all clear). Here each blend is checked
/// by the exact referee (FCL, the bodies as they are, 2 mm apart) as a chain of chords close
/// enough to the arc (at most 1e-5 rad from it, a few hundredths of a millimetre at the arm's
/// reach); a blend in contact is halved until it is clear, and after kMaxHalvings the corner is
/// passed at rest (no blend: the path's own corner). The path's own waypoints and segments are
/// checked first; the straight pieces of the trajectory lie on them. So every sample of the
/// trajectory returned, at any rate, lies on a checked curve.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "multigoal/collision/path_referee.h"
#include "multigoal/trajectory/time_optimal.h"

namespace multigoal::collision {

/// \brief A time-optimal trajectory whose every blend the referee passed.
struct CheckedTrajectory {
  /// \brief Empty when the path itself is rejected (`problem` says where).
  std::optional<trajectory::TimeOptimalTrajectory> trajectory;
  std::string problem;
  /// \brief The deviation used at each waypoint of the path with repeats removed.
  std::vector<double> corner_deviations;
  std::size_t corners_shrunk = 0;   ///< Blends made smaller than asked (stopped ones too).
  std::size_t corners_stopped = 0;  ///< Corners passed at rest: no blend was clear.
};

/// \brief Halvings of a blend in contact before its corner is passed at rest (0.1 rad / 2^8 is
/// about 4e-4 rad).
inline constexpr int kMaxHalvings = 8;

/// \brief The time-optimal trajectory of `path` under the limits and `options`, its blends
/// checked by `referee` and shrunk where they touch. Throws as TimeOptimalTrajectory does for
/// bad limits or options; a path in collision is a `problem`, not an exception.
CheckedTrajectory checkedTimeOptimal(const PathReferee& referee, const trajectory::Waypoints& path,
                                     const Eigen::VectorXd& max_velocity,
                                     const Eigen::VectorXd& max_acceleration,
                                     const trajectory::TimeOptimalOptions& options = {});

/// \brief The trajectory a robot executes along a reported path (one plan() handed out, which
/// the referee passed): checkedTimeOptimal under the limits with the default options (a 0.1 rad
/// deviation at each corner), the one rule of `plan`, `optimise` and the comparison's
/// execution times. A path that does not move (fewer than two distinct waypoints) has no
/// trajectory and no problem. Throws std::logic_error when the referee rejects the path: a
/// reported path in collision is a defect, never a motion to hand out.
CheckedTrajectory executedTrajectory(const PathReferee& referee, const trajectory::Waypoints& path,
                                     const Eigen::VectorXd& max_velocity,
                                     const Eigen::VectorXd& max_acceleration);

/// \brief "" when the piece `piece` of `blended` (a blend or a straight piece) passes the
/// referee, checked as chords within 1e-5 rad of it; otherwise what is wrong.
std::string pieceProblem(const PathReferee& referee, const trajectory::BlendedPath& blended,
                         std::size_t piece);

}  // namespace multigoal::collision
