#pragma once
/// \file
/// \brief Time-optimal trajectory generation along a path under per-joint velocity and
/// acceleration limits, after Kunz and Stilman, "Time-optimal trajectory generation for path
/// following with bounded acceleration and velocity" (RSS 2012), the default of MoveIt.
///
/// The waypoint path becomes straight segments joined by circular blends (BlendedPath). The
/// path speed sdot(s) is found in the (s, sdot) phase plane, x = sdot^2, over cells of arc
/// length: each straight segment is one cell (its bounds are constant: the fastest
/// accelerate / cruise / decelerate profile is exact), each blend is cut into short cells of
/// constant path acceleration. Two passes, as in Kunz and Stilman:
///  * backward from rest at the end, at the largest admissible deceleration, giving the
///    highest speed at each cell boundary from which the rest of the path can still be
///    followed; it is capped by the velocity limit curve (joint speeds) and the acceleration
///    limit curve (where -a_j <= q'_j sddot + q''_j sdot^2 <= a_j leaves no admissible sddot,
///    on blends). On the grid this is the backward integration from every acceleration and
///    velocity switching point at once;
///  * forward from rest at the largest admissible acceleration, never above that curve.
/// Joint bounds hold at both ends of every blend cell and in between to O(cell^2).
#include <Eigen/Core>
#include <vector>

#include "multigoal/trajectory/blended_path.h"

namespace multigoal::trajectory {

struct TimeOptimalOptions {
  double max_deviation = 0.1;  ///< Blend deviation from each interior waypoint (rad).
  double path_step = 0.05;     ///< Largest cell on a blend (rad); blends also use R / 100.
};

/// \brief One sample of a trajectory: time, joint positions, velocities, accelerations.
struct TrajectorySample {
  double t = 0.0;
  Eigen::VectorXd q;
  Eigen::VectorXd qd;
  Eigen::VectorXd qdd;
};

class TimeOptimalTrajectory {
 public:
  /// \brief Throws InvalidArgument for fewer than two distinct waypoints, limits of the wrong
  /// size or not positive, NaN waypoints, or bad options.
  TimeOptimalTrajectory(const Waypoints& waypoints, const Eigen::VectorXd& max_velocity,
                        const Eigen::VectorXd& max_acceleration,
                        const TimeOptimalOptions& options = {});

  double duration() const { return duration_; }
  const BlendedPath& path() const { return path_; }

  /// \brief The state at time t, clamped to [0, duration()].
  TrajectorySample sample(double t) const;
  /// \brief Samples at 0, 1/rate, 2/rate, ... and a last one at duration().
  std::vector<TrajectorySample> sampleAtRate(double rate_hz) const;

 private:
  struct Cell {
    double s0, ds, t0;
    double v0, peak, v1;
    double accel, decel;  // magnitudes used within the cell
    double t_accel, t_cruise, t_decel;
  };
  double speedCap(double s) const;
  double capFrom(const Eigen::VectorXd& d1, const Eigen::VectorXd& d2, bool circular) const;

  BlendedPath path_;
  Eigen::VectorXd max_velocity_;
  Eigen::VectorXd max_acceleration_;
  std::vector<Cell> cells_;
  double duration_ = 0.0;
};

}  // namespace multigoal::trajectory
