#pragma once
/// \file
/// \brief Joint-space paths: waypoint lists, their length, and the simple stop-at-every-waypoint
/// timing. Angles are never wrapped: a move from -3.1 to +3.1 rad is 6.2 rad long.

#include <Eigen/Core>
#include <vector>

namespace multigoal::trajectory {

/// \brief Waypoints, one per entry; every entry has the same size (the number of joints).
using Waypoints = std::vector<Eigen::VectorXd>;

/// \brief Sum of the Euclidean lengths of the segments (radians for arm paths): the paper's
/// path length.
double pathLength(const Waypoints& path);

/// \brief The waypoints with consecutive repeats (closer than `tolerance`) removed. Throws
/// InvalidArgument when sizes differ or a value is not finite.
Waypoints removeRepeatedWaypoints(const Waypoints& path, double tolerance = 1e-12);

/// \brief Duration of the fastest rest-to-rest straight-line motion along one segment of
/// length `length` when the path speed may not exceed `max_speed` nor its acceleration
/// `max_acceleration`: a trapezoid, or a triangle when the top speed is never reached.
double restToRestDuration(double length, double max_speed, double max_acceleration);

/// \brief The baseline parameterisation: stop at every waypoint, each segment a straight
/// rest-to-rest motion whose speed and acceleration are set by the slowest joint
/// (min_j v_j / |u_j| and min_j a_j / |u_j| for the segment direction u).
double stopAtWaypointsDuration(const Waypoints& path, const Eigen::VectorXd& max_velocity,
                               const Eigen::VectorXd& max_acceleration);

}  // namespace multigoal::trajectory
