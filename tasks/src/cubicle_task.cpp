// The cubicle-picking task: a UR5 with a parallel gripper in front of a shelf of 3 x 4
// cubicles like the 2015 Amazon Picking Challenge's pod shelf (3 columns x 4 rows), scaled to
// the UR5's reach. A query starts with the gripper in one cubicle and ends with it at the
// centre of another, pointing into the shelf.
#include <cmath>

#include "multigoal/core/errors.h"
#include "multigoal/core/random.h"
#include "multigoal/goalsets/goal_set.h"
#include "multigoal/kinematics/inverse_kinematics.h"
#include "multigoal/tasks/task.h"

namespace multigoal::tasks {
namespace {

// Shelf dimensions (metres). The APC 2015 shelf's bins are about 0.27-0.30 m wide,
// 0.23-0.27 m tall and 0.43 m deep; ours are 0.25 x 0.22 x 0.35 so that the UR5 (0.85 m reach)
// gets the tool centre point into all 12 with its 0.17 m gripper.
constexpr double kFrontX = 0.40;     // front face of the shelf, along the robot's x axis
constexpr double kDepth = 0.35;      // inner depth of a cubicle
constexpr double kBinWidth = 0.25;   // along y
constexpr double kBinHeight = 0.22;  // along z
constexpr double kWall = 0.02;       // wall and divider thickness
constexpr double kBottomZ = -0.19;   // top face of the shelf's bottom board
constexpr int kColumns = 3;
constexpr int kRows = 4;

collision::SceneObject box(const std::string& id, double sx, double sy, double sz, double x,
                           double y, double z) {
  collision::SceneObject o;
  o.id = id;
  o.shape = collision::Shape::box(quantise(sx), quantise(sy), quantise(sz));
  Pose pose = Pose::Identity();
  pose.translation() << x, y, z;
  o.X_WS = quantise(pose);
  return o;
}

collision::Scene shelf() {
  collision::Scene scene;
  scene.name = "shelf";
  const double width = kColumns * kBinWidth + (kColumns + 1) * kWall;
  const double height = kRows * kBinHeight + (kRows + 1) * kWall;
  const double depth = kDepth + kWall;  // with the back panel
  const double cx = kFrontX + 0.5 * depth;
  const double cz = kBottomZ - kWall + 0.5 * height;
  const double left = -0.5 * width;
  // Horizontal boards: bottom, the dividers between rows, top.
  for (int r = 0; r <= kRows; ++r) {
    const double z = kBottomZ - 0.5 * kWall + r * (kBinHeight + kWall);
    scene.objects.push_back(box("shelf_board_" + std::to_string(r), depth, width, kWall, cx, 0, z));
  }
  // Vertical walls: left side, the dividers between columns, right side.
  for (int c = 0; c <= kColumns; ++c) {
    const double y = left + 0.5 * kWall + c * (kBinWidth + kWall);
    scene.objects.push_back(
        box("shelf_wall_" + std::to_string(c), depth, kWall, height, cx, y, cz));
  }
  scene.objects.push_back(
      box("shelf_back", kWall, width, height, kFrontX + kDepth + 0.5 * kWall, 0, cz));
  // The robot stands on a pedestal whose top is 1 mm below the base.
  scene.objects.push_back(box("pedestal", 0.3, 0.3, 0.6, 0, 0, -0.301));
  return scene;
}

// Tool centre point at the centre of cubicle (row, column), pointing into the shelf (+x), the
// fingers opening along y.
Pose cubiclePose(int row, int column) {
  const double left = -0.5 * (kColumns * kBinWidth + (kColumns + 1) * kWall);
  Pose pose = Pose::Identity();
  pose.translation() << kFrontX + 0.5 * kDepth,
      left + kWall + 0.5 * kBinWidth + column * (kBinWidth + kWall),
      kBottomZ + 0.5 * kBinHeight + row * (kBinHeight + kWall);
  Eigen::Matrix3d r;
  r.col(2) = Eigen::Vector3d::UnitX();  // approach into the shelf
  r.col(1) = Eigen::Vector3d::UnitY();  // finger opening direction
  r.col(0) = r.col(1).cross(r.col(2));  // = -z
  pose.linear() = r;
  return quantise(pose);
}

std::string binName(int bin) {
  return std::string(1, static_cast<char>('A' + bin));  // A..L, row-major from the top left
}

}  // namespace

Task generateCubicleTask(std::uint64_t seed, int queries, CubicleStarts start_range) {
  const bool wide = start_range == CubicleStarts::kWholeRange;
  Task t;
  t.name = wide ? "cubicle-wide" : "cubicle";
  t.robot = "ur5";
  t.tool = "gripper";
  t.profile = "cubicle";
  t.generator = std::string(wide ? "cubicle-wide" : "cubicle") + " seed " + std::to_string(seed);
  t.scenes.push_back(shelf());
  const TaskContext context = loadContext(t);
  collision::CollisionWorld world(context.model, context.geometry, t.scenes[0], context.limits);

  const int bins = kRows * kColumns;
  std::vector<Pose> poses;
  for (int b = 0; b < bins; ++b)
    poses.push_back(cubiclePose(kRows - 1 - b / kColumns, b % kColumns));

  // Start configurations per bin: the valid IK solutions, joints in [-pi, pi); or, over the
  // whole range, the valid goal configurations of the bin (every equivalent in the profile).
  std::vector<std::vector<Configuration>> starts(static_cast<std::size_t>(bins));
  for (int b = 0; b < bins; ++b) {
    const Pose& X_WT = poses[static_cast<std::size_t>(b)];
    std::vector<Configuration> candidates;
    if (wide) {
      for (const auto& g : goalsets::computeGoalConfigurations(
               context.model, context.limits, std::vector<Pose>{X_WT}, context.tool.X_FT)) {
        candidates.push_back(g.q);
      }
    } else {
      const Pose X_BF = X_WT * context.tool.X_FT.inverse();
      for (const auto& q : kinematics::inverseKinematics(context.model, X_BF)) {
        candidates.push_back(q);
      }
    }
    for (const auto& q : candidates) {
      const Configuration qq = quantise(q);
      if (world.isValid(qq)) starts[static_cast<std::size_t>(b)].push_back(qq);
    }
    if (starts[static_cast<std::size_t>(b)].empty()) {
      throw InvalidArgument("cubicle " + binName(b) + " has no collision-free IK solution");
    }
  }

  Random rng(seed);
  for (int k = 0; k < queries; ++k) {
    const auto from = static_cast<int>(rng.index(static_cast<std::uint64_t>(bins)));
    auto to = static_cast<int>(rng.index(static_cast<std::uint64_t>(bins - 1)));
    if (to >= from) ++to;
    const auto& options = starts[static_cast<std::size_t>(from)];
    Query q;
    q.id = std::to_string(k) + ":" + binName(from) + "->" + binName(to);
    q.scene = 0;
    q.start = options[rng.index(options.size())];
    q.goal_poses.push_back({poses[static_cast<std::size_t>(to)], -1});
    t.queries.push_back(q);
  }
  return t;
}

}  // namespace multigoal::tasks
