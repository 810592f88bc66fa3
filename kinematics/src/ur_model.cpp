#include "multigoal/kinematics/ur_model.h"

#include <cmath>

#include "multigoal/core/data_paths.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/yaml_reader.h"

namespace multigoal::kinematics {

double UrModel::d(int i) const {
  switch (i) {
    case 1:
      return dh.d1;
    case 4:
      return dh.d4;
    case 5:
      return dh.d5;
    case 6:
      return dh.d6;
    default:
      return 0.0;
  }
}

double UrModel::a(int i) const {
  switch (i) {
    case 2:
      return dh.a2;
    case 3:
      return dh.a3;
    default:
      return 0.0;
  }
}

double UrModel::alpha(int i) {
  switch (i) {
    case 1:
    case 4:
      return M_PI / 2.0;
    case 5:
      return -M_PI / 2.0;
    default:
      return 0.0;
  }
}

UrModel loadUrModel(const std::string& path) {
  const YamlFile file(path);
  const YamlNode& root = file.root();
  UrModel model;
  model.name = file.text(file.required(root, "", "name"), "name");

  const YamlNode dh = file.required(root, "", "dh");
  // A UR arm's DH lengths are under a metre and a half; beyond 100 m a value is a mistake
  // (1e308 made every configuration collision-free).
  auto length = [&](const char* key) {
    const YamlNode value = file.required(dh, "dh", key);
    const double v = file.number(value, std::string("dh.") + key);
    if (!(std::abs(v) <= 100.0)) file.fail(value, std::string("dh.") + key, "beyond 100 m");
    return v;
  };
  model.dh = {length("d1"), length("a2"), length("a3"), length("d4"), length("d5"), length("d6")};

  const YamlNode pos = file.required(root, "", "joint_position_limits");
  model.lower_limit = file.vector(file.required(pos, "joint_position_limits", "lower"),
                                  "joint_position_limits.lower", kNumJoints, true);
  model.upper_limit = file.vector(file.required(pos, "joint_position_limits", "upper"),
                                  "joint_position_limits.upper", kNumJoints, true);
  for (int i = 0; i < kNumJoints; ++i) {
    if (!(model.lower_limit[i] < model.upper_limit[i])) {
      file.fail(pos, "joint_position_limits",
                "joint " + std::to_string(i + 1) + ": lower limit is not below upper limit");
    }
  }
  auto positive = [&](const char* key) {
    const YamlNode node = file.required(file.required(root, "", key), key, "values");
    Configuration v = file.vector(node, std::string(key) + ".values", kNumJoints, true);
    for (int i = 0; i < kNumJoints; ++i) {
      if (!(v[i] > 0.0)) {
        file.fail(node, std::string(key) + ".values",
                  "joint " + std::to_string(i + 1) + ": must be positive");
      }
    }
    return v;
  };
  model.max_velocity = positive("joint_velocity_limits");
  model.max_acceleration = positive("joint_acceleration_limits");
  return model;
}

UrModel urModel(const std::string& name_or_path) {
  return loadUrModel(resolveDataFile("robots", name_or_path));
}

std::vector<std::string> knownUrModels() { return listDataNames("robots"); }

}  // namespace multigoal::kinematics
