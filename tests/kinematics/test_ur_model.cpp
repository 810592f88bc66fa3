#include "multigoal/kinematics/ur_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "multigoal/core/errors.h"
#include "scratch_dir.h"

namespace multigoal::kinematics {
namespace {

TEST(UrModel, AllSevenModelsLoadWithTheirDhTables) {
  const std::vector<std::string> expected = {"ur10", "ur10e", "ur16e", "ur3",
                                             "ur3e", "ur5",   "ur5e"};
  EXPECT_EQ(knownUrModels(), expected);
  const UrModel ur5 = urModel("ur5");
  EXPECT_EQ(ur5.name, "ur5");
  EXPECT_DOUBLE_EQ(ur5.dh.d1, 0.089159);
  EXPECT_DOUBLE_EQ(ur5.dh.a2, -0.425);
  EXPECT_DOUBLE_EQ(ur5.dh.a3, -0.39225);
  EXPECT_DOUBLE_EQ(ur5.dh.d4, 0.10915);
  EXPECT_DOUBLE_EQ(ur5.dh.d5, 0.09465);
  EXPECT_DOUBLE_EQ(ur5.dh.d6, 0.0823);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_NEAR(ur5.max_velocity[i], M_PI, 1e-15);  // 180 deg/s, UR5 manual
    EXPECT_DOUBLE_EQ(ur5.lower_limit[i], -2 * M_PI);
    EXPECT_DOUBLE_EQ(ur5.upper_limit[i], 2 * M_PI);
  }
  const UrModel ur10 = urModel("ur10");
  EXPECT_NEAR(ur10.max_velocity[0], 2 * M_PI / 3, 1e-15);  // 120 deg/s base
  EXPECT_DOUBLE_EQ(urModel("ur16e").dh.a2, -0.4784);
}

class MalformedRobotFile : public ::testing::Test {
 protected:
  std::string write(const std::string& content) {
    path_ = (multigoal::tests::scratchDir() / "bad_robot.yaml").string();
    std::ofstream(path_) << content;
    return path_;
  }
  std::string error() {
    try {
      loadUrModel(path_);
    } catch (const DataError& e) {
      return e.what();
    }
    return "no error";
  }
  std::string path_;
};

std::string validWithReplaced(const std::string& from, const std::string& to) {
  std::ifstream in(std::string(MULTIGOAL_TEST_DATA_DIR) + "/robots/ur5.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST_F(MalformedRobotFile, NamesFileLineAndKey) {
  write(validWithReplaced("d4: 0.10915", "d4: zero"));
  EXPECT_EQ(error(), path_ + ":8: dh.d4: expected a number, got 'zero'");
  write(validWithReplaced("  d6: 0.0823\n", ""));
  EXPECT_EQ(error(), path_ + ":4: dh: missing key 'd6'");
  write(validWithReplaced("values: [pi, pi, pi, pi, pi, pi]", "values: [pi, pi, pi]"));
  EXPECT_EQ(error(), path_ + ":17: joint_velocity_limits.values: expected 6 numbers, got 3");
  write(validWithReplaced("values: [pi, pi, pi, pi, pi, pi]", "values: [pi, pi, -1, pi, pi, pi]"));
  EXPECT_EQ(error(), path_ + ":17: joint_velocity_limits.values: joint 3: must be positive");
  write(validWithReplaced("upper: [2*pi,", "upper: [-3*pi,"));
  EXPECT_EQ(error(),
            path_ + ":12: joint_position_limits: joint 1: lower limit is not below upper limit");
  // A length that would overflow the geometry (1e308 made every configuration valid).
  write(validWithReplaced("d4: 0.10915", "d4: 1e308"));
  EXPECT_EQ(error(), path_ + ":8: dh.d4: beyond 100 m");
  write("name: x\ndh: [1, 2\n");
  EXPECT_EQ(error().rfind(path_ + ":", 0), 0u);
}

TEST(UrModelLookup, UnknownRobotListsKnownOnes) {
  try {
    urModel("ur7");
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown robot 'ur7' (known: ur10, ur10e, ur16e, ur3, ur3e, ur5, ur5e)");
  }
}

}  // namespace
}  // namespace multigoal::kinematics
