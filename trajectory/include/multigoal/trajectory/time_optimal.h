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
  double max_deviation = 0.1;  ///< Blend deviation from each interior waypoint (rad), >= 0.
  double path_step = 0.05;     ///< Largest cell on a blend (rad); blends also use R / 100.
  /// \brief When not empty, a deviation for each corner instead of max_deviation: one entry per
  /// waypoint of the path with repeats removed (BlendedPath's second constructor).
  std::vector<double> corner_deviations;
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
  /// size or outside [kMinLimit, kMaxLimit], NaN waypoints, a path of more than kMaxCells cells, or
  /// bad options. The trajectory is checked against its limits before the constructor returns
  /// (std::logic_error, a defect, if it breaks one).
  TimeOptimalTrajectory(const Waypoints& waypoints, const Eigen::VectorXd& max_velocity,
                        const Eigen::VectorXd& max_acceleration,
                        const TimeOptimalOptions& options = {});

  double duration() const { return duration_; }
  const BlendedPath& path() const { return path_; }

  /// \brief The state at time t, clamped to [0, duration()].
  TrajectorySample sample(double t) const;
  /// \brief Samples at 0, 1/rate, 2/rate, ... and a last one at duration(). Throws
  /// InvalidArgument for a rate that is not positive and finite or that gives more than
  /// kMaxSamples samples (about 400 bytes each for six joints).
  std::vector<TrajectorySample> sampleAtRate(double rate_hz) const;

  static constexpr std::size_t kMaxSamples = 1'000'000;
  /// Memory is linear in the cells of the phase plane: one per straight segment and about
  /// 100 per radian a blend turns, about kBytesPerCell each while constructing and 96 after
  /// (about 22 KB per waypoint on a random walk of +-0.5 rad steps). More cells than this
  /// (about 3.4 GB) are refused with InvalidArgument.
  static constexpr std::size_t kMaxCells = 25'000'000;
  static constexpr std::size_t kBytesPerCell = 136;
  /// The range accepted for every velocity (rad/s) and acceleration (rad/s^2) limit: wide
  /// enough for any arm, narrow enough that no squared speed in the phase plane underflows.
  static constexpr double kMinLimit = 1e-6;
  static constexpr double kMaxLimit = 1e6;

 private:
  struct Cell {
    std::size_t piece;  // of path_, and where the cell starts in its own arc length
    double u0;
    double ds, t0;
    double v0, peak, v1;
    double accel, decel;  // magnitudes used within the cell
    double t_accel, t_cruise, t_decel;
  };
  double speedCap(double s) const;
  /// Throws std::logic_error when a cell's profile breaks a joint's limit at its ends.
  void checkLimits() const;
  double capFrom(const Eigen::VectorXd& d1, const Eigen::VectorXd& d2, bool circular) const;
  // The steps of the constructor: the phase-plane grid (its cells; each pass computes their
  // constraint rows again rather than keeping them); the backward pass (the highest
  // admissible x = sdot^2 at each cell's start); the forward pass, which fills cells_ and
  // duration_.
  struct PhaseGrid;
  PhaseGrid buildGrid(const TimeOptimalOptions& options) const;
  std::vector<double> backwardPass(const PhaseGrid& grid) const;
  void forwardPass(const PhaseGrid& grid, const std::vector<double>& x_max);

  BlendedPath path_;
  Eigen::VectorXd max_velocity_;
  Eigen::VectorXd max_acceleration_;
  std::vector<Cell> cells_;
  double duration_ = 0.0;
};

}  // namespace multigoal::trajectory
