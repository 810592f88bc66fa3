#include "multigoal/goalsets/goal_region.h"

#include <cmath>

#include "multigoal/core/errors.h"
#include "multigoal/core/random.h"

namespace multigoal::goalsets {

Pose GoalRegion::at(double theta) const {
  Pose pose = Pose::Identity();
  pose.translation() = nominal.translation();
  pose.linear() =
      Eigen::AngleAxisd(theta, free_axis_W.normalized()).toRotationMatrix() * nominal.linear();
  return pose;
}

bool GoalRegion::contains(const Pose& pose, double tolerance) const {
  if ((pose.translation() - nominal.translation()).norm() > tolerance) return false;
  const Eigen::Matrix3d relative = pose.linear() * nominal.linear().transpose();
  const Eigen::Vector3d axis = free_axis_W.normalized();
  // A rotation fixes a vector exactly when it turns about that vector; then check the angle.
  if ((relative * axis - axis).norm() > tolerance) return false;
  const double theta = Eigen::AngleAxisd(relative).angle() *
                       (Eigen::AngleAxisd(relative).axis().dot(axis) < 0.0 ? -1.0 : 1.0);
  const double span = max_angle - min_angle;
  if (span >= 2.0 * M_PI - 1e-12) return true;
  double t = std::fmod(theta - min_angle, 2.0 * M_PI);
  if (t < 0.0) t += 2.0 * M_PI;
  return t <= span + tolerance;
}

std::vector<Pose> GoalRegion::sample(int count, std::uint64_t seed, double min_separation) const {
  if (count < 0) throw InvalidArgument("GoalRegion::sample: count must be >= 0");
  if (!(max_angle > min_angle)) throw InvalidArgument("GoalRegion: max_angle <= min_angle");
  const double span = max_angle - min_angle;
  if (count > 1 && min_separation * count > span) {
    throw InvalidArgument("GoalRegion::sample: " + std::to_string(count) +
                          " poses cannot be min_separation apart in the angle range");
  }
  Random rng(seed);
  std::vector<double> angles;
  std::vector<Pose> poses;
  const bool circular = span >= 2.0 * M_PI - 1e-12;
  const int max_attempts = 1000 * (count + 1);
  for (int attempt = 0; attempt < max_attempts && static_cast<int>(angles.size()) < count;
       ++attempt) {
    const double theta = rng.uniform(min_angle, max_angle);
    bool distinct = true;
    for (double other : angles) {
      double gap = std::abs(theta - other);
      if (circular) gap = std::min(gap, 2.0 * M_PI - gap);
      if (gap < min_separation) distinct = false;
    }
    if (!distinct) continue;
    angles.push_back(theta);
    poses.push_back(at(theta));
  }
  if (static_cast<int>(poses.size()) < count) {
    throw InvalidArgument("GoalRegion::sample: could not draw " + std::to_string(count) +
                          " distinct poses");
  }
  return poses;
}

}  // namespace multigoal::goalsets
