#pragma once
/// \file
/// \brief Task goals: a fixed pose, or a goal region of the Berenson kind, a pose with a free
/// rotation about an axis through its origin (the vine cut: cutter centre at the cut point,
/// cutter axis perpendicular to the cane, rotation about the cane free).

#include <cstdint>
#include <vector>

#include "multigoal/kinematics/types.h"

namespace multigoal::goalsets {

using kinematics::Pose;

/// \brief Poses X_WT = Translation(p) * AngleAxis(theta, axis_W) * R_nominal for theta in
/// [min_angle, max_angle), where p and R_nominal are those of `nominal`. Poses are of the task
/// frame T (the tool centre point); the tool transform turns them into flange poses.
struct GoalRegion {
  Pose nominal = Pose::Identity();
  Eigen::Vector3d free_axis_W = Eigen::Vector3d::UnitZ();  ///< Unit axis, world frame.
  double min_angle = -M_PI;
  double max_angle = M_PI;

  /// \brief The region's pose for angle theta.
  Pose at(double theta) const;

  /// \brief Whether `pose` lies in the region: the same origin within `tolerance` metres and a
  /// rotation that differs from the nominal one only about the free axis (within `tolerance`).
  bool contains(const Pose& pose, double tolerance = 1e-9) const;

  /// \brief `count` distinct poses, with angles drawn uniformly and rejected when closer than
  /// `min_separation` radians to an earlier one. Throws InvalidArgument when the range cannot
  /// hold `count` poses that far apart.
  std::vector<Pose> sample(int count, std::uint64_t seed, double min_separation = 1e-3) const;
};

}  // namespace multigoal::goalsets
