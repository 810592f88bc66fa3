#include "multigoal/trajectory/joint_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/core/yaml_reader.h"
#include "scratch_dir.h"

namespace multigoal::trajectory {
namespace {

// The text written, read back by the project's YAML reader (yaml-cpp underneath).
YamlFile writtenAndRead(const std::vector<TrajectorySample>& samples,
                        const std::vector<std::string>& names, const std::string& frame = "") {
  const std::string path = (tests::scratchDir() / "trajectory.yaml").string();
  std::ofstream out(path);
  writeJointTrajectoryYaml(samples, names, out, frame);
  out.close();
  return YamlFile(path);
}

TrajectorySample sample(double t, std::initializer_list<double> q, double qd, double qdd) {
  TrajectorySample s;
  s.t = t;
  s.q = Eigen::VectorXd(static_cast<Eigen::Index>(q.size()));
  Eigen::Index j = 0;
  for (const double v : q) s.q[j++] = v;
  s.qd = Eigen::VectorXd::Constant(s.q.size(), qd);
  s.qdd = Eigen::VectorXd::Constant(s.q.size(), qdd);
  return s;
}

TEST(JointTrajectoryYaml, ReadsBackToTheSamplesBitForBit) {
  const std::vector<TrajectorySample> samples = {
      sample(0.0, {0.0, -1.5707963267948966}, 0.0, 1.4), sample(0.01, {1e-5, -1.57}, 0.014, -1.4),
      sample(2.9999999996, {2.0 * M_PI, 1e20}, -3.0, 0.0)};
  const YamlFile f = writtenAndRead(samples, {"shoulder_pan_joint", "it's"}, "base_link");
  const YamlNode root = f.root();
  EXPECT_EQ(root["header"]["frame_id"].scalar(), "base_link");
  EXPECT_EQ(root["header"]["stamp"]["sec"].scalar(), "0");
  ASSERT_EQ(root["joint_names"].size(), 2u);
  EXPECT_EQ(root["joint_names"][1].scalar(), "it's");  // a quote in a name, doubled
  const YamlNode points = root["points"];
  ASSERT_EQ(points.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    for (const auto& [key, v] :
         {std::pair{"positions", &samples[i].q}, std::pair{"velocities", &samples[i].qd},
          std::pair{"accelerations", &samples[i].qdd}}) {
      const YamlNode list = points[i][key];
      ASSERT_EQ(list.size(), 2u) << key;
      for (std::size_t j = 0; j < 2; ++j) {
        const std::string text = list[j].scalar();
        // A float to YAML 1.1 and 1.2 readers alike: a point in the mantissa.
        EXPECT_NE(text.find('.'), std::string::npos) << text;
        EXPECT_EQ(*parseDouble(text), (*v)[static_cast<Eigen::Index>(j)]) << key << " " << i;
      }
    }
    EXPECT_EQ(points[i]["effort"].size(), 0u);
  }
  // time_from_start in whole seconds and nanoseconds, rounded; 2.9999999996 s carries.
  const auto duration = [&](std::size_t i) {
    return std::pair{points[i]["time_from_start"]["sec"].scalar(),
                     points[i]["time_from_start"]["nanosec"].scalar()};
  };
  EXPECT_EQ(duration(0), (std::pair<std::string, std::string>{"0", "0"}));
  EXPECT_EQ(duration(1), (std::pair<std::string, std::string>{"0", "10000000"}));
  EXPECT_EQ(duration(2), (std::pair<std::string, std::string>{"3", "0"}));
}

TEST(JointTrajectoryYaml, IsLaidOutAsRos2TopicEchoPrintsIt) {
  std::ostringstream out;
  writeJointTrajectoryYaml({sample(1.5, {1.0}, 0.5, -2.0)}, {"j"}, out);
  EXPECT_EQ(out.str(),
            "header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: ''\njoint_names:\n- 'j'\n"
            "points:\n- positions:\n  - 1.0\n  velocities:\n  - 0.5\n  accelerations:\n  - -2.0\n"
            "  effort: []\n  time_from_start:\n    sec: 1\n    nanosec: 500000000\n");
}

TEST(JointTrajectoryYaml, BadSamplesAreRefused) {
  std::ostringstream out;
  const auto error = [&](const std::vector<TrajectorySample>& samples) -> std::string {
    try {
      writeJointTrajectoryYaml(samples, {"a", "b"}, out);
    } catch (const InvalidArgument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error({}), "JointTrajectory: no samples");
  EXPECT_EQ(error({sample(0.0, {1.0}, 0.0, 0.0)}), "JointTrajectory: sample 0: expected 2 joints");
  EXPECT_EQ(error({sample(-1.0, {1.0, 2.0}, 0.0, 0.0)}),
            "JointTrajectory: sample 0: time_from_start outside [0, 2^31) s");
  EXPECT_EQ(error({sample(std::numeric_limits<double>::quiet_NaN(), {1.0, 2.0}, 0.0, 0.0)}),
            "JointTrajectory: sample 0: time_from_start outside [0, 2^31) s");
  EXPECT_EQ(error({sample(1.0, {1.0, 2.0}, 0.0, 0.0), sample(0.5, {1.0, 2.0}, 0.0, 0.0)}),
            "JointTrajectory: sample 1: time_from_start before the previous one");
  EXPECT_EQ(error({sample(0.0, {1.0, std::numeric_limits<double>::infinity()}, 0.0, 0.0)}),
            "JointTrajectory: sample 0: a value that is not finite");
  EXPECT_TRUE(out.str().empty());  // nothing half-written
}

}  // namespace
}  // namespace multigoal::trajectory
