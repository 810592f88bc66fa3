#include "multigoal/trajectory/path.h"

#include <cmath>
#include <limits>

#include "multigoal/core/errors.h"
#include "multigoal/kinematics/path_length.h"

namespace multigoal::trajectory {

double pathLength(const Waypoints& path) { return kinematics::pathLength(path); }

Waypoints removeRepeatedWaypoints(const Waypoints& path, double tolerance) {
  Waypoints out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i].size() != path.front().size()) {
      throw InvalidArgument("waypoint " + std::to_string(i + 1) + " has " +
                            std::to_string(path[i].size()) + " joints, the first has " +
                            std::to_string(path.front().size()));
    }
    if (!path[i].allFinite()) {
      throw InvalidArgument("waypoint " + std::to_string(i + 1) +
                            " has a value that is not finite");
    }
    if (out.empty() || (path[i] - out.back()).norm() > tolerance) out.push_back(path[i]);
  }
  return out;
}

double restToRestDuration(double length, double max_speed, double max_acceleration) {
  if (length <= 0.0) return 0.0;
  if (length * max_acceleration < max_speed * max_speed) {
    return 2.0 * std::sqrt(length / max_acceleration);  // triangle
  }
  return length / max_speed + max_speed / max_acceleration;  // trapezoid
}

double stopAtWaypointsDuration(const Waypoints& path, const Eigen::VectorXd& max_velocity,
                               const Eigen::VectorXd& max_acceleration) {
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd delta = path[i] - path[i - 1];
    const double length = delta.norm();
    if (length <= 0.0) continue;
    double speed = std::numeric_limits<double>::infinity();
    double acceleration = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < delta.size(); ++j) {
      const double u = std::abs(delta[j]) / length;
      if (u <= 0.0) continue;
      speed = std::min(speed, max_velocity[j] / u);
      acceleration = std::min(acceleration, max_acceleration[j] / u);
    }
    total += restToRestDuration(length, speed, acceleration);
  }
  return total;
}

}  // namespace multigoal::trajectory
