#pragma once
/// \file
/// \brief Basic types of the kinematics layer.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace multigoal::kinematics {

/// \brief Number of joints of a UR-family arm.
inline constexpr int kNumJoints = 6;

/// \brief A joint configuration in radians, joint 1 (base) first.
using Configuration = Eigen::Matrix<double, kNumJoints, 1>;

/// \brief A rigid transform. Names follow X_AB: the pose of frame B in frame A.
using Pose = Eigen::Isometry3d;

}  // namespace multigoal::kinematics
