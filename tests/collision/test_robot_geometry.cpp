// Loading robot and tool bodies: a node of the wrong kind is a file:line error. The first case
// is the crash the tool fuzzer found (fuzz/corpus/tool/crash_scalar_tcp.yaml): a scalar where
// a map was expected made yaml-cpp throw past every handler (exit 4, or abort in the fuzzer).
#include "multigoal/collision/robot_geometry.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "multigoal/core/errors.h"

namespace multigoal::collision {
namespace {

std::string write(const std::string& name, const std::string& content) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("multigoal_geometry_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << content;
  return path.string();
}

std::string errorOf(const std::function<void()>& load) {
  try {
    load();
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LoadTool, AScalarWhereAMapBelongsIsAFileLineError) {
  const std::string tool =
      write("scalar_tcp.yaml",
            "name: t\nbodies:\n  - {name: palm, shape: box, size: [0.1, 0.1, 0.1]}\n"
            "tool_centre_point: 15\n");
  EXPECT_EQ(errorOf([&] { loadTool(tool); }),
            tool + ":4: tool_centre_point: expected a map with position and orientation");
  const std::string fuzzed =
      std::string(MULTIGOAL_SOURCE_DIR) + "/fuzz/corpus/tool/crash_scalar_tcp.yaml";
  EXPECT_EQ(errorOf([&] { loadTool(fuzzed); }).rfind(fuzzed + ":9: ", 0), 0u);
}

TEST(LoadRobotGeometry, AScalarWhereAMapBelongsIsAFileLineError) {
  const std::string robot = write("scalar_body.yaml", "robot: ur5\nbodies:\n  - 7\n");
  const std::string message = errorOf([&] { loadRobotGeometry(robot); });
  EXPECT_EQ(message.rfind(robot + ":3: ", 0), 0u) << message;
}

// A link index is read as a number: one beyond int's range (the robot_geometry fuzzer's
// fuzz/corpus/robot_geometry/crash_link_overflow.yaml) was converted to int before its range
// was checked, undefined behaviour that UBSan stopped on. Every bad index is one error.
TEST(LoadRobotGeometry, ALinkIndexOutsideZeroToSixIsAFileLineError) {
  for (const char* link : {"2e87", "7", "-1", "2.5", "-1e300"}) {
    const std::string robot =
        write("bad_link.yaml", std::string("robot: ur5\nbodies:\n  - {name: base, link: ") + link +
                                   ", shape: sphere, radius: 0.1}\n");
    EXPECT_EQ(errorOf([&] { loadRobotGeometry(robot); }),
              robot + ":3: body 'base'.link: must be an integer in 0..6")
        << link;
  }
  const std::string fuzzed =
      std::string(MULTIGOAL_SOURCE_DIR) + "/fuzz/corpus/robot_geometry/crash_link_overflow.yaml";
  EXPECT_NE(errorOf([&] { loadRobotGeometry(fuzzed); }), "no error");
}

}  // namespace
}  // namespace multigoal::collision
