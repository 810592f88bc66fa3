// libFuzzer target for one of multigoal's file readers, chosen by MULTIGOAL_FUZZ_READER at
// compile time (fuzz/CMakeLists.txt builds one binary per reader). The input is written to a
// file and read the way the command reads it: a DataError or InvalidArgument is the reader's
// answer to bad input; anything else (another exception, a crash, a sanitizer report, a hang)
// is a bug that libFuzzer reports with the input that caused it.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "multigoal/collision/robot_geometry.h"
#include "multigoal/collision/scene.h"
#include "multigoal/comparison/sweep.h"
#include "multigoal/core/errors.h"
#include "multigoal/goalsets/joint_limits.h"
#include "multigoal/kinematics/ur_model.h"
#include "multigoal/tasks/moveit_request.h"
#include "multigoal/tasks/task.h"
#include "multigoal/trajectory/path_csv.h"

namespace {

// One file per fuzzer process, in TMPDIR, rewritten for each input and removed after it (a
// crash leaves it, and libFuzzer keeps the input that caused it anyway).
const std::string& inputPath() {
  static const std::string path =
      (std::filesystem::temp_directory_path() /
       ("multigoal_fuzz_" + std::to_string(::getpid()) + MULTIGOAL_FUZZ_EXTENSION))
          .string();
  return path;
}

void read(const std::string& path) {
  using namespace multigoal;
  const std::string reader = MULTIGOAL_FUZZ_READER;
  if (reader == "task") {
    const tasks::Task task = tasks::loadTask(path);
    (void)task;
  } else if (reader == "scene_yaml") {
    (void)collision::loadSceneYaml(path);
  } else if (reader == "moveit_scene") {
    (void)collision::loadMoveItScene(path);
  } else if (reader == "moveit_scene_yaml") {
    (void)collision::loadScene(path);  // a planning scene by its `world` key
  } else if (reader == "motion_plan_request") {
    (void)tasks::readMotionPlanRequest(path);
  } else if (reader == "robot") {
    (void)kinematics::loadUrModel(path);
  } else if (reader == "robot_geometry") {
    (void)collision::loadRobotGeometry(path);
  } else if (reader == "tool") {
    (void)collision::loadTool(path);
  } else if (reader == "profile") {
    (void)goalsets::loadJointLimits(path);
  } else if (reader == "path_csv") {
    (void)trajectory::readPathCsv(path, 6);
  } else if (reader == "runs_csv") {
    (void)comparison::readRows(path);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(inputPath(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    read(inputPath());
  } catch (const multigoal::DataError&) {
  } catch (const multigoal::InvalidArgument&) {
  }
  std::error_code ignored;
  std::filesystem::remove(inputPath(), ignored);
  return 0;
}
