// MoveIt's MotionPlanRequest in YAML, as `rostopic echo`, `ros2 topic echo` and
// MotionBenchMaker write it. Read here:
//   start_state:
//     joint_state: {name: [N, ...], position: [Q, ...]}
//   goal_constraints:                          (any one of them: MoveIt's meaning)
//     - joint_constraints:
//         - {joint_name: N, position: Q, ...}  (tolerances ignored: the goal is the value)
//     - position_constraints:
//         - link_name: tool0
//           target_point_offset: P             (optional, in the link's frame)
//           constraint_region: {primitive_poses: [{position: P}]}
//       orientation_constraints:
//         - {link_name: tool0, orientation: Q}
// with P and Q as collision::readRosPose reads them. Every other key (group_name,
// planner_id, allowed_planning_time, workspace_parameters, ...) is ignored.
#include "multigoal/tasks/moveit_request.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>

#include "multigoal/core/errors.h"
#include "multigoal/core/yaml_reader.h"
#include "multigoal/kinematics/forward_kinematics.h"

namespace multigoal::tasks {

std::optional<BaseFrame> parseBaseFrame(const std::string& text) {
  if (text == "dh") return BaseFrame::kDh;
  if (text == "base_link") return BaseFrame::kBaseLink;
  return std::nullopt;
}

Pose dhBaseInScene(const Pose& X_WB, BaseFrame frame) {
  if (frame == BaseFrame::kDh) return X_WB;
  Pose Rz = Pose::Identity();
  Rz.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X_WB * Rz;
}

collision::Scene sceneInFrame(const collision::Scene& scene, const Pose& X_DW) {
  collision::Scene out = scene;
  for (collision::SceneObject& object : out.objects) object.X_WS = X_DW * object.X_WS;
  return out;
}

namespace {

constexpr std::array<const char*, 6> kJointNames = {"shoulder_pan_joint", "shoulder_lift_joint",
                                                    "elbow_joint",        "wrist_1_joint",
                                                    "wrist_2_joint",      "wrist_3_joint"};

// The arm joint (0..5) that `name` is: the UR name alone or after a prefix ("ur5_", "left_");
// -1 for any other joint.
int armJoint(const std::string& name) {
  for (int j = 0; j < 6; ++j) {
    const std::string n = kJointNames[static_cast<std::size_t>(j)];
    if (name == n) return j;
    if (name.size() > n.size() && name.compare(name.size() - n.size(), n.size(), n) == 0 &&
        name[name.size() - n.size() - 1] == '_') {
      return j;
    }
  }
  return -1;
}

// A link name that is the flange: tool0, alone or after a prefix.
bool isFlange(const std::string& link) {
  const std::string f = "tool0";
  return link == f ||
         (link.size() > f.size() + 1 && link.compare(link.size() - f.size(), f.size(), f) == 0 &&
          link[link.size() - f.size() - 1] == '_');
}

// Six arm joint values from name -> value pairs, every arm joint once; `where` for messages.
Configuration armConfiguration(const YamlFile& file, const YAML::Node& at,
                               const std::vector<std::pair<std::string, double>>& joints,
                               const std::string& where) {
  Configuration q = Configuration::Zero();
  std::array<bool, 6> seen{};
  for (const auto& [name, value] : joints) {
    const int j = armJoint(name);
    if (j < 0) continue;
    if (seen[static_cast<std::size_t>(j)]) file.fail(at, where, "joint '" + name + "' twice");
    seen[static_cast<std::size_t>(j)] = true;
    q[j] = value;
  }
  for (int j = 0; j < 6; ++j) {
    if (!seen[static_cast<std::size_t>(j)]) {
      file.fail(at, where,
                std::string("no value for joint ") + kJointNames[static_cast<std::size_t>(j)]);
    }
  }
  return q;
}

Configuration startState(const YamlFile& file, const YAML::Node& request) {
  const YAML::Node state = file.required(request, "", "start_state");
  const YAML::Node js = file.required(state, "start_state", "joint_state");
  const YAML::Node names = file.required(js, "start_state.joint_state", "name");
  const YAML::Node positions = file.required(js, "start_state.joint_state", "position");
  if (!names.IsSequence() || !positions.IsSequence() || names.size() != positions.size()) {
    file.fail(js, "start_state.joint_state", "name and position must be lists of one length");
  }
  std::vector<std::pair<std::string, double>> joints;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string at = "start_state.joint_state.position[" + std::to_string(i) + "]";
    joints.emplace_back(file.text(names[i], "start_state.joint_state.name"),
                        file.angle(positions[i], at));
  }
  return armConfiguration(file, js, joints, "start_state.joint_state");
}

// The link frame's pose from a position and an orientation constraint on the flange.
Pose flangeGoal(const YamlFile& file, const YAML::Node& goal, const std::string& where) {
  const YAML::Node positions = goal["position_constraints"];
  const YAML::Node orientations = goal["orientation_constraints"];
  if (!orientations || !orientations.IsSequence() || orientations.size() == 0) {
    file.fail(goal, where, "a pose goal needs orientation_constraints (the whole pose)");
  }
  if (positions.size() != 1 || orientations.size() != 1) {
    file.fail(goal, where, "expected one position and one orientation constraint");
  }
  const YAML::Node p = positions[0];
  const YAML::Node o = orientations[0];
  const std::string pw = where + ".position_constraints[0]";
  const std::string ow = where + ".orientation_constraints[0]";
  for (const auto& [node, at] : {std::pair{p, pw}, std::pair{o, ow}}) {
    const std::string link = file.text(file.required(node, at, "link_name"), at + ".link_name");
    if (!isFlange(link)) {
      file.fail(node, at + ".link_name",
                "link '" + link + "': only the flange, tool0, is understood");
    }
  }
  const YAML::Node region = file.required(p, pw, "constraint_region");
  const YAML::Node poses = file.required(region, pw + ".constraint_region", "primitive_poses");
  if (!poses.IsSequence() || poses.size() == 0) {
    file.fail(region, pw + ".constraint_region.primitive_poses", "expected a list of poses");
  }
  const Pose X_WR =
      collision::readRosPose(file, poses[0], pw + ".constraint_region.primitive_poses[0]");
  YAML::Node orientation_only(YAML::NodeType::Map);
  orientation_only["orientation"] = file.required(o, ow, "orientation");
  Pose X_WF = collision::readRosPose(file, orientation_only, ow);
  // The region's centre is where the link's target point must be: the link's origin is that
  // point less the offset, which is in the link's frame.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  if (p["target_point_offset"]) {
    YAML::Node position_only(YAML::NodeType::Map);
    position_only["position"] = p["target_point_offset"];
    offset = collision::readRosPose(file, position_only, pw + ".target_point_offset").translation();
  }
  X_WF.translation() = X_WR.translation() - X_WF.linear() * offset;
  return X_WF;
}

}  // namespace

PlanRequest readMotionPlanRequest(const std::string& path) {
  const YamlFile file(path);
  try {
    YAML::Node request = file.root();
    if (!request.IsMap()) file.fail(request, "", "expected a MotionPlanRequest map");
    for (const char* key : {"motion_plan_request", "request"}) {
      if (request[key]) request = request[key];
    }
    PlanRequest out;
    out.start = startState(file, request);
    const YAML::Node goals = file.required(request, "", "goal_constraints");
    if (!goals.IsSequence() || goals.size() == 0) {
      file.fail(goals, "goal_constraints", "the request has no goal");
    }
    for (std::size_t g = 0; g < goals.size(); ++g) {
      const std::string where = "goal_constraints[" + std::to_string(g) + "]";
      const YAML::Node goal = goals[g];
      if (!goal.IsMap()) file.fail(goal, where, "expected a map of constraints");
      const YAML::Node joints = goal["joint_constraints"];
      if (joints && joints.IsSequence() && joints.size() > 0) {
        std::vector<std::pair<std::string, double>> values;
        for (std::size_t i = 0; i < joints.size(); ++i) {
          const std::string at = where + ".joint_constraints[" + std::to_string(i) + "]";
          values.emplace_back(
              file.text(file.required(joints[i], at, "joint_name"), at + ".joint_name"),
              file.angle(file.required(joints[i], at, "position"), at + ".position"));
        }
        out.joint_goals.push_back(
            armConfiguration(file, joints, values, where + ".joint_constraints"));
      } else if (goal["position_constraints"] && goal["position_constraints"].size() > 0) {
        out.flange_goals.push_back(flangeGoal(file, goal, where));
      } else {
        file.fail(goal, where, "neither joint constraints nor a pose goal");
      }
    }
    return out;
  } catch (const YAML::Exception& e) {
    throw yamlError(path, e);
  }
}

Query requestQuery(const PlanRequest& request, const kinematics::UrModel& model,
                   const collision::Tool& tool, const Pose& X_DW) {
  Query q;
  q.start = request.start;
  for (const Configuration& g : request.joint_goals) {
    goalsets::GoalPose p;
    p.X_WT = kinematics::flangePose(model, g) * tool.X_FT;
    q.goal_poses.push_back(p);
  }
  for (const Pose& X_WF : request.flange_goals) {
    goalsets::GoalPose p;
    p.X_WT = X_DW * X_WF * tool.X_FT;
    q.goal_poses.push_back(p);
  }
  return q;
}

Task importMotionBenchMaker(const std::string& dir, const std::string& robot,
                            const std::string& tool, const std::string& profile, const Pose& X_WB,
                            BaseFrame frame) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(dir, error)) throw DataError(dir + ": not a directory");
  // NNNN -> (scene file, request file), in order of NNNN as text of one width or as number.
  std::map<std::pair<std::size_t, std::string>, std::pair<std::string, std::string>> pairs;
  const auto number = [](const std::string& name, const std::string& prefix) -> std::string {
    const std::string suffix = ".yaml";
    if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
      return "";
    }
    const std::string n = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    return std::all_of(n.begin(), n.end(), [](unsigned char c) { return std::isdigit(c); }) ? n
                                                                                            : "";
  };
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    for (const auto& [prefix, is_scene] : {std::pair{"scene", true}, {"request", false}}) {
      const std::string n = number(name, prefix);
      if (n.empty()) continue;
      auto& slot = pairs[{n.size(), n}];
      (is_scene ? slot.first : slot.second) = entry.path().string();
    }
  }
  if (error) throw DataError(dir + ": cannot be listed: " + error.message());
  if (pairs.empty()) throw DataError(dir + ": no sceneNNNN.yaml / requestNNNN.yaml pairs");

  const kinematics::UrModel model = kinematics::urModel(robot);
  const collision::Tool tool_data = collision::tool(tool);
  const Pose X_DW = dhBaseInScene(X_WB, frame).inverse();
  Task task;
  task.name = fs::path(dir).filename().empty() ? fs::path(dir).parent_path().filename().string()
                                               : fs::path(dir).filename().string();
  task.robot = robot;
  task.tool = tool;
  task.profile = profile;
  task.generator = "imported from a MotionBenchMaker directory";
  for (const auto& [key, files] : pairs) {
    const std::string& n = key.second;
    if (files.first.empty()) throw DataError(files.second + ": no scene" + n + ".yaml beside it");
    if (files.second.empty()) {
      throw DataError(files.first + ": no request" + n + ".yaml beside it");
    }
    collision::Scene scene = sceneInFrame(collision::loadScene(files.first), X_DW);
    scene.name = "scene" + n;
    Query q = requestQuery(readMotionPlanRequest(files.second), model, tool_data, X_DW);
    q.id = n;
    q.scene = static_cast<int>(task.scenes.size());
    task.scenes.push_back(std::move(scene));
    task.queries.push_back(std::move(q));
  }
  return task;
}

}  // namespace multigoal::tasks
