#pragma once
/// \file
/// \brief Joint-limit profiles: the half-open box [lower, upper) that a task allows each joint.

#include <string>
#include <vector>

#include "multigoal/kinematics/types.h"
#include "multigoal/kinematics/ur_model.h"

namespace multigoal::goalsets {

using kinematics::Configuration;

/// \brief Per-joint limits, half-open: joint i may take values in [lower[i], upper[i]).
struct JointLimits {
  std::string name;
  Configuration lower;
  Configuration upper;

  bool contains(const Configuration& q) const;
  /// \brief The first joint (0-based) outside the limits, or -1.
  int firstViolation(const Configuration& q) const;
};

/// \brief Loads a profile file (data/profiles/NAME.yaml). Throws DataError on malformed data.
JointLimits loadJointLimits(const std::string& path);

/// \brief A profile by name ("full", "cubicle", "vine") or path.
JointLimits jointLimitProfile(const std::string& name_or_path);

/// \brief The profile's box intersected with the robot's hardware limits (inclusive upper
/// limits there become half-open here, which only drops the single value upper itself).
JointLimits intersect(const JointLimits& profile, const kinematics::UrModel& model);

std::vector<std::string> knownJointLimitProfiles();

}  // namespace multigoal::goalsets
