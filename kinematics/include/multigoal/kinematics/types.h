#pragma once
/// \file
/// \brief Basic types of the kinematics layer.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace multigoal::kinematics {

/// \brief Number of joints of a UR-family arm.
inline constexpr int kNumJoints = 6;

/// \brief A joint configuration in radians, joint 1 (base) first.
using Configuration = Eigen::Matrix<double, kNumJoints, 1>;

/// \brief A joint-space path, the start first, consecutive configurations joined by straight
/// segments: the one path type between the layers (collision, sampling, optimisation,
/// planners, comparison). trajectory/ takes any joint count as Waypoints, built from a Path by
/// its iterators.
using Path = std::vector<Configuration>;

/// \brief A rigid transform. Names follow X_AB: the pose of frame B in frame A.
using Pose = Eigen::Isometry3d;

}  // namespace multigoal::kinematics
