#include "multigoal/goalsets/joint_limits.h"

#include "multigoal/core/data_paths.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/yaml_reader.h"

namespace multigoal::goalsets {

bool JointLimits::contains(const Configuration& q) const { return firstViolation(q) < 0; }

int JointLimits::firstViolation(const Configuration& q) const {
  for (int i = 0; i < kinematics::kNumJoints; ++i) {
    if (!(q[i] >= lower[i] && q[i] < upper[i])) return i;
  }
  return -1;
}

JointLimits loadJointLimits(const std::string& path) {
  const YamlFile file(path);
  JointLimits limits;
  limits.name = file.text(file.required(file.root(), "", "name"), "name");
  limits.lower =
      file.vector(file.required(file.root(), "", "lower"), "lower", kinematics::kNumJoints, true);
  limits.upper =
      file.vector(file.required(file.root(), "", "upper"), "upper", kinematics::kNumJoints, true);
  for (int i = 0; i < kinematics::kNumJoints; ++i) {
    if (!(limits.lower[i] < limits.upper[i])) {
      file.fail(file.root()["lower"], "lower",
                "joint " + std::to_string(i + 1) + ": lower limit is not below upper limit");
    }
  }
  return limits;
}

JointLimits jointLimitProfile(const std::string& name_or_path) {
  return loadJointLimits(resolveDataFile("profiles", name_or_path));
}

JointLimits intersect(const JointLimits& profile, const kinematics::UrModel& model) {
  JointLimits out = profile;
  out.lower = profile.lower.cwiseMax(model.lower_limit);
  out.upper = profile.upper.cwiseMin(model.upper_limit);
  for (int i = 0; i < kinematics::kNumJoints; ++i) {
    if (!(out.lower[i] < out.upper[i])) {
      throw InvalidArgument("profile '" + profile.name + "' and robot '" + model.name +
                            "' leave joint " + std::to_string(i + 1) + " no range");
    }
  }
  return out;
}

std::vector<std::string> knownJointLimitProfiles() { return listDataNames("profiles"); }

}  // namespace multigoal::goalsets
