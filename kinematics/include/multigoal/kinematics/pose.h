#pragma once
/// \file
/// \brief Pose helpers and the pose convention used everywhere in multigoal: the pose of the
/// DH flange frame (frame 6) in the DH base frame, position in metres, quaternion w x y z.

#include <cmath>

#include "multigoal/kinematics/types.h"

namespace multigoal::kinematics {

/// \brief `v` times the power of two that brings its largest component into [1, 2): exact (no
/// bit of a normalised result changes), and its norm then neither overflows nor underflows,
/// for components near the largest double or subnormal alike. Zero stays zero; a component
/// that is not finite makes the result not finite.
Eigen::VectorXd powerOfTwoScaled(const Eigen::VectorXd& v);

/// \brief A pose from a position and a quaternion (w, x, y, z). The quaternion is normalised;
/// throws InvalidArgument when an entry is not finite or its norm is below 1e-12.
Pose poseFromPositionQuaternion(double x, double y, double z, double qw, double qx, double qy,
                                double qz);

/// \brief Translation error ||p_a - p_b|| in metres.
double translationError(const Pose& a, const Pose& b);

/// \brief Rotation error: the angle of R_a^T R_b in radians, in [0, pi].
double rotationError(const Pose& a, const Pose& b);

/// \brief Wraps an angle to [-pi, pi).
inline double wrapToPi(double angle) {
  // Angles from IK and planners are within a few turns: whole turns are subtracted directly,
  // which is exact for those and far cheaper than fmod. Far-off angles take the fmod route.
  if (angle >= -M_PI && angle < M_PI) return angle;
  if (std::abs(angle) < 8.0 * M_PI) {
    while (angle >= M_PI) angle -= 2.0 * M_PI;
    while (angle < -M_PI) angle += 2.0 * M_PI;
    return angle;
  }
  double w = std::fmod(angle + M_PI, 2.0 * M_PI);
  if (w < 0.0) w += 2.0 * M_PI;
  w -= M_PI;
  return w >= M_PI ? w - 2.0 * M_PI : w;
}

/// \brief Each joint wrapped to [-pi, pi).
Configuration wrapToPi(const Configuration& q);

}  // namespace multigoal::kinematics
