// MoveIt's MotionPlanRequest in YAML, as `rostopic echo`, `ros2 topic echo` and
// MotionBenchMaker write it. Read here:
//   start_state:                               (absent, or naming no arm joint: the scene's
//     joint_state: {name: [N, ...], position: [Q, ...]}     robot_state.joint_state instead)
//   goal_constraints:                          (any one of them: MoveIt's meaning)
//     - joint_constraints:
//         - {joint_name: N, position: Q, ...}  (tolerances ignored: the goal is the value)
//     - position_constraints:
//         - link_name: tool0
//           target_point_offset: P             (optional, in the link's frame)
//           constraint_region: {primitive_poses: [{position: P}]}
//       orientation_constraints:
//         - {link_name: tool0, orientation: Q}
//   allowed_planning_time: S                   (optional; 0: unset)
//   max_velocity_scaling_factor: F             (optional, in [0, 1]; 0: unset, that is 1)
//   max_acceleration_scaling_factor: F         (likewise)
// with P and Q as collision::readRosPose reads them. Every other key (group_name, planner_id,
// num_planning_attempts, workspace_parameters, path_constraints, ...) is ignored.
#include "multigoal/tasks/moveit_request.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "multigoal/core/errors.h"
#include "multigoal/core/yaml_reader.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/pose.h"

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

constexpr const auto& kJointNames = kinematics::kUrJointNames;

// Whether `name` is `frame`, alone or after a prefix ("ur5_tool0").
bool names(const std::string& name, const std::string& frame) {
  return name == frame || (name.size() > frame.size() + 1 &&
                           name.compare(name.size() - frame.size(), frame.size(), frame) == 0 &&
                           name[name.size() - frame.size() - 1] == '_');
}

// The arm joint (0..5) that `name` is: the UR name alone or after a prefix ("ur5_", "left_");
// -1 for any other joint.
int armJoint(const std::string& name) {
  for (int j = 0; j < 6; ++j) {
    if (names(name, kJointNames[static_cast<std::size_t>(j)])) return j;
  }
  return -1;
}

// The UR description's frames other than base_link and base (ur_description).
constexpr std::array<const char*, 11> kRobotFrames = {
    "base_link_inertia", "shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link",
    "wrist_2_link",      "wrist_3_link",  "tool0",          "flange",       "ee_link",
    "tool0_controller"};

// A constraint's header.frame_id (a leading '/' of ROS 1 dropped, as tf2 does): the robot's
// base_link or base (the DH frame) with the joints' prefix, another robot frame refused, any
// other frame (or none) the scene's.
GoalFrame frameOf(const YamlFile& file, const YamlNode& constraint, const std::string& where,
                  const std::string& prefix) {
  const YamlNode header = constraint["header"];
  if (!header || !header.isMap() || !header["frame_id"]) return GoalFrame::kScene;
  std::string frame = file.text(header["frame_id"], where + ".header.frame_id");
  if (!frame.empty() && frame.front() == '/') frame.erase(0, 1);
  if (frame == prefix + "base_link") return GoalFrame::kBaseLink;
  if (frame == prefix + "base") return GoalFrame::kDhBase;
  for (const char* robot : kRobotFrames) {
    if (frame == prefix + robot) {
      file.fail(header["frame_id"], where + ".header.frame_id",
                "a goal in the robot's frame '" + frame +
                    "' is not understood; give it in the scene's frame, base_link or base");
    }
  }
  return GoalFrame::kScene;
}

// Six arm joint values from name -> value pairs, every arm joint once; `where` for messages.
Configuration armConfiguration(const YamlFile& file, const YamlNode& at,
                               const std::vector<std::pair<std::string, double>>& joints,
                               const std::string& where) {
  Configuration q = Configuration::Zero();
  std::array<bool, 6> seen{};
  for (const auto& [name, value] : joints) {
    const int j = armJoint(name);
    if (j < 0) continue;
    if (seen[static_cast<std::size_t>(j)]) file.fail(at, where, "joint '" + name + "' twice");
    // Joints turn a few turns at most: beyond 100 rad a value is a mistake, as on the command
    // line (sin(1e308) would give an arbitrary goal pose).
    if (!(std::abs(value) <= 100.0)) file.fail(at, where, "joint '" + name + "' is beyond 100 rad");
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

// A joint_state's {name[], position[]} as name -> value pairs; in `prefix` what comes before
// the arm's joint names ("" or "ur5_"), when it names shoulder_pan_joint.
std::vector<std::pair<std::string, double>> jointState(const YamlFile& file, const YamlNode& js,
                                                       const std::string& where,
                                                       std::string& prefix) {
  if (!js.isMap()) file.fail(js, where, "expected a map with name and position");
  const YamlNode names = file.required(js, where, "name");
  const YamlNode positions = file.required(js, where, "position");
  if (!names.isSequence() || !positions.isSequence() || names.size() != positions.size()) {
    file.fail(js, where, "name and position must be lists of one length");
  }
  std::vector<std::pair<std::string, double>> joints;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string at = where + ".position[" + std::to_string(i) + "]";
    joints.emplace_back(file.text(names[i], where + ".name"), file.angle(positions[i], at));
    if (armJoint(joints.back().first) == 0) {
      prefix =
          joints.back().first.substr(0, joints.back().first.size() - 18);  // shoulder_pan_joint
    }
  }
  return joints;
}

bool namesAnArmJoint(const std::vector<std::pair<std::string, double>>& joints) {
  return std::any_of(joints.begin(), joints.end(),
                     [](const auto& joint) { return armJoint(joint.first) >= 0; });
}

// The arm's configuration in the moveit_msgs/RobotState `state`, found at `key` of `file`: nullopt
// where it is absent or null, has no joint_state, or names no arm joint.
std::optional<Configuration> armState(const YamlFile& file, const YamlNode& state,
                                      const std::string& key, std::string& prefix) {
  if (!state || state.isNull()) return std::nullopt;
  if (!state.isMap()) file.fail(state, key, "expected a robot state (a map with joint_state)");
  const YamlNode js = state["joint_state"];
  if (!js) return std::nullopt;
  const std::string where = key + ".joint_state";
  const auto joints = jointState(file, js, where, prefix);
  if (!namesAnArmJoint(joints)) return std::nullopt;
  return armConfiguration(file, js, joints, where);
}

// The start: the request's start_state, or where it names no arm joint the robot_state of the
// scene file `scene`. In `prefix` what comes before the arm's joint names.
Configuration startState(const YamlFile& file, const YamlNode& request, const std::string& scene,
                         std::string& prefix, bool& from_scene) {
  from_scene = false;
  const YamlNode state = request["start_state"];
  if (const auto q = armState(file, state, "start_state", prefix)) return *q;
  // MoveIt plans from the scene's robot state with the request's start applied over it.
  const bool given = state && !state.isNull();
  const YamlNode at = given ? state : request;
  const std::string why = given ? "names no arm joint" : "missing";
  if (scene.empty()) {
    file.fail(at, "start_state",
              why + ", and no planning scene is given whose robot_state would be the start");
  }
  const bool yaml = scene.size() < 6 || scene.compare(scene.size() - 6, 6, ".scene") != 0;
  if (yaml) {
    const YamlFile scene_file(scene);
    const YamlNode root = scene_file.root();
    const YamlNode robot = root.isMap() ? root["robot_state"] : YamlNode();
    if (const auto q = armState(scene_file, robot, "robot_state", prefix)) {
      from_scene = true;
      return *q;
    }
  }
  file.fail(at, "start_state",
            why + ", and the scene " + scene +
                (yaml ? " has no robot_state naming the arm's joints either"
                      : " is a .scene file, which holds no robot state"));
}

// An optional number of `request` in [lo, hi]; `unset` when the key is absent. Its line in
// `line` where given (0 when absent).
double boundedNumber(const YamlFile& file, const YamlNode& request, const char* key, double lo,
                     double hi, double unset, const std::string& range, int* line = nullptr) {
  const YamlNode node = request[key];
  if (!node || node.isNull()) return unset;
  if (line) *line = node.line();
  const double v = file.number(node, key);
  if (!(v >= lo && v <= hi)) file.fail(node, key, "must be in " + range);
  return v;
}

// A list under `key` of `node`, or fails naming it.
YamlNode list(const YamlFile& file, const YamlNode& node, const std::string& where,
              const std::string& key) {
  const YamlNode l = file.required(node, where, key);
  if (!l.isSequence()) file.fail(l, where + "." + key, "expected a list");
  return l;
}

// Three or four numbers as a map of `keys` or a list in that order.
Eigen::VectorXd components(const YamlFile& file, const YamlNode& node, const std::string& where,
                           const std::vector<const char*>& keys) {
  const int n = static_cast<int>(keys.size());
  if (node.isSequence()) return file.vector(node, where, n);
  if (!node.isMap()) file.fail(node, where, "expected a map or a list of " + std::to_string(n));
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) {
    const char* key = keys[static_cast<std::size_t>(i)];
    v[i] = file.number(file.required(node, where, key), where + "." + key);
  }
  return v;
}

// A goal's orientation: a zero quaternion is refused rather than read as the identity.
Eigen::Matrix3d goalOrientation(const YamlFile& file, const YamlNode& node,
                                const std::string& where) {
  Eigen::Vector4d q = components(file, node, where, {"x", "y", "z", "w"});
  const double scale = q.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) file.fail(node, where, "the quaternion is zero");
  q = kinematics::powerOfTwoScaled(q);  // so that no norm overflows or underflows
  return Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
}

// The flange's pose from one position and one orientation constraint on tool0.
FlangeGoal flangeGoal(const YamlFile& file, const YamlNode& goal, const std::string& where,
                      const std::string& prefix) {
  const YamlNode positions = list(file, goal, where, "position_constraints");
  const YamlNode orientations = goal["orientation_constraints"];
  if (!orientations || !orientations.isSequence() || orientations.size() == 0) {
    file.fail(goal, where, "a pose goal needs orientation_constraints (the whole pose)");
  }
  if (positions.size() != 1 || orientations.size() != 1) {
    file.fail(goal, where, "expected one position and one orientation constraint");
  }
  const YamlNode p = positions[0];
  const YamlNode o = orientations[0];
  const std::string pw = where + ".position_constraints[0]";
  const std::string ow = where + ".orientation_constraints[0]";
  for (const auto& [node, at] : {std::pair{p, pw}, std::pair{o, ow}}) {
    if (!node.isMap()) file.fail(node, at, "expected a map");
    const std::string link = file.text(file.required(node, at, "link_name"), at + ".link_name");
    if (!names(link, "tool0")) {
      file.fail(node, at + ".link_name",
                "link '" + link + "': only the flange, tool0, is understood");
    }
  }
  FlangeGoal out;
  out.frame = frameOf(file, p, pw, prefix);
  if (frameOf(file, o, ow, prefix) != out.frame) {
    file.fail(o, ow + ".header.frame_id", "not the frame of the position constraint");
  }
  const YamlNode region = file.required(p, pw, "constraint_region");
  const YamlNode poses = list(file, region, pw + ".constraint_region", "primitive_poses");
  if (poses.size() != 1) {
    file.fail(poses, pw + ".constraint_region.primitive_poses",
              "expected one pose (the goal position), got " + std::to_string(poses.size()));
  }
  const Pose X_R =
      collision::readRosPose(file, poses[0], pw + ".constraint_region.primitive_poses[0]");
  out.X.linear() = goalOrientation(file, file.required(o, ow, "orientation"), ow + ".orientation");
  // The region's centre is where the link's target point must be: the link's origin is that
  // point less the offset, which is in the link's frame.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  if (const YamlNode t = p["target_point_offset"]) {
    offset = components(file, t, pw + ".target_point_offset", {"x", "y", "z"});
    if (!(offset.cwiseAbs().maxCoeff() <= collision::kMaxExtent)) {
      file.fail(t, pw + ".target_point_offset", "beyond 1000 m");
    }
  }
  out.X.translation() = X_R.translation() - out.X.linear() * offset;
  return out;
}

}  // namespace

PlanRequest readMotionPlanRequest(const std::string& path, const std::string& scene) {
  const YamlFile file(path);
  // Nested under one of these keys by some tools.
  YamlNode request = file.root();
  for (const char* key : {"motion_plan_request", "request"}) {
    const YamlNode child = request[key];
    if (!child) continue;
    if (!child.isMap()) file.fail(child, key, "expected a MotionPlanRequest map");
    request = child;
  }
  PlanRequest out;
  std::string prefix;
  out.start = startState(file, request, scene, prefix, out.start_from_scene);
  out.allowed_planning_time = boundedNumber(file, request, "allowed_planning_time", 0.0, 1e6, 0.0,
                                            "[0, 1e6] s (0: unset, the caller's budget)");
  // MoveIt's meaning: a factor in (0, 1] scales the limits, 0 (unset) is 1.
  for (const auto& [key, factor, line] :
       {std::tuple{"max_velocity_scaling_factor", &out.velocity_scaling,
                   &out.velocity_scaling_line},
        std::tuple{"max_acceleration_scaling_factor", &out.acceleration_scaling,
                   &out.acceleration_scaling_line}}) {
    *factor =
        boundedNumber(file, request, key, 0.0, 1.0, 0.0, "[0, 1] (0: unset, that is 1)", line);
    if (*factor == 0.0) *factor = 1.0;
  }
  const YamlNode goals = file.required(request, "", "goal_constraints");
  if (!goals.isSequence()) file.fail(goals, "goal_constraints", "expected a list of goals");
  if (goals.size() == 0) file.fail(goals, "goal_constraints", "the request has no goal");
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const std::string where = "goal_constraints[" + std::to_string(g) + "]";
    const YamlNode goal = goals[g];
    if (!goal.isMap()) file.fail(goal, where, "expected a map of constraints");
    const YamlNode joints = goal["joint_constraints"];
    if (joints && !joints.isSequence()) {
      file.fail(joints, where + ".joint_constraints", "expected a list");
    }
    const YamlNode poses = goal["position_constraints"];
    const bool has_pose = poses && (!poses.isSequence() || poses.size() > 0);
    if (joints && joints.size() > 0 && has_pose) {
      file.fail(goal, where, "both joint and pose constraints: give one goal per entry");
    }
    if (joints && joints.size() > 0) {
      std::vector<std::pair<std::string, double>> values;
      for (std::size_t i = 0; i < joints.size(); ++i) {
        const std::string at = where + ".joint_constraints[" + std::to_string(i) + "]";
        values.emplace_back(
            file.text(file.required(joints[i], at, "joint_name"), at + ".joint_name"),
            file.angle(file.required(joints[i], at, "position"), at + ".position"));
      }
      out.joint_goals.push_back(
          armConfiguration(file, joints, values, where + ".joint_constraints"));
    } else if (has_pose) {
      out.flange_goals.push_back(flangeGoal(file, goal, where, prefix));
    } else {
      file.fail(goal, where, "neither joint constraints nor a pose goal");
    }
  }
  out.joint_prefix = prefix;
  return out;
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
  // base_link in the DH frame: the same turn by pi about z (its own inverse).
  const Pose X_DB = dhBaseInScene(Pose::Identity(), BaseFrame::kBaseLink);
  for (const FlangeGoal& g : request.flange_goals) {
    goalsets::GoalPose p;
    const Pose X_DG = g.frame == GoalFrame::kBaseLink ? X_DB
                      : g.frame == GoalFrame::kDhBase ? Pose::Identity()
                                                      : X_DW;
    p.X_WT = X_DG * g.X * tool.X_FT;
    q.goal_poses.push_back(p);
  }
  return q;
}

namespace {

// The links of the UR description (ur_description) that carry the collision geometry of DH frame
// `frame`, as a MoveIt matrix names them: ROS 1's base_link, ROS 2's base_link_inertia.
std::vector<const char*> urLinks(int frame) {
  switch (frame) {
    case 0:
      return {"base_link", "base_link_inertia"};
    case 1:
      return {"shoulder_link"};
    case 2:
      return {"upper_arm_link"};
    case 3:
      return {"forearm_link"};
    case 4:
      return {"wrist_1_link"};
    case 5:
      return {"wrist_2_link"};
    default:
      return {"wrist_3_link"};
  }
}

// A tool body's link: urdf_fragment names them LINK, LINK/2, ... (a hand-written one: its name).
std::string toolLink(const std::string& body) {
  const auto slash = body.rfind('/');
  if (slash == std::string::npos || slash + 1 == body.size() ||
      !std::all_of(body.begin() + static_cast<std::ptrdiff_t>(slash) + 1, body.end(),
                   [](unsigned char c) { return std::isdigit(c) != 0; })) {
    return body;
  }
  return body.substr(0, slash);
}

}  // namespace

MatrixContacts matrixContacts(const collision::AllowedCollisionMatrix& matrix,
                              const collision::RobotGeometry& robot, const collision::Tool& tool,
                              const collision::Scene& scene, const std::string& prefix) {
  std::set<std::string> mentioned(matrix.names.begin(), matrix.names.end());
  for (const auto& entry : matrix.defaults) mentioned.insert(entry.first);
  // Each body as the matrix names it: the first of its link's names the matrix mentions.
  std::vector<std::pair<std::string, std::string>> bodies;  // (body, link)
  for (const collision::Body& b : robot.bodies) {
    std::string link = prefix + urLinks(b.link).front();
    for (const char* name : urLinks(b.link)) {
      if (mentioned.count(prefix + name)) {
        link = prefix + name;
        break;
      }
    }
    bodies.emplace_back(b.name, link);
  }
  for (const collision::Body& b : tool.bodies) bodies.emplace_back(b.name, toolLink(b.name));
  std::set<std::string> known;
  for (const auto& body : bodies) known.insert(body.second);
  MatrixContacts out;
  for (const auto& [body, link] : bodies) {
    for (const collision::SceneObject& o : scene.objects) {
      const std::string& id = o.moveit_id.empty() ? o.id : o.moveit_id;
      known.insert(id);
      if (matrix.allows(link, id)) out.contacts.emplace_back(body, o.id);
    }
  }
  // What the matrix allows that is not applied: links with links (counted), names of nothing.
  const auto link = [&](const std::string& n) {
    return std::any_of(bodies.begin(), bodies.end(), [&](const auto& b) { return b.second == n; });
  };
  std::vector<char> in_true_entry(matrix.names.size(), 0);
  for (std::size_t i = 0; i < matrix.names.size(); ++i) {
    for (std::size_t j = i + 1; j < matrix.names.size(); ++j) {
      if (!matrix.enabled[i][j]) continue;
      in_true_entry[i] = in_true_entry[j] = 1;
      if (link(matrix.names[i]) && link(matrix.names[j])) ++out.self_pairs;
    }
  }
  std::set<std::string> said;
  const auto note = [&](const std::string& n) {
    if (!known.count(n) && said.insert(n).second) out.unmatched.push_back(n);
  };
  for (std::size_t i = 0; i < matrix.names.size(); ++i) {
    if (in_true_entry[i]) note(matrix.names[i]);
  }
  for (const auto& [name, value] : matrix.defaults) {
    if (value) note(name);
  }
  return out;
}

Task importMotionBenchMaker(const std::string& dir, const std::string& robot,
                            const std::string& tool, const std::string& profile, const Pose& X_WB,
                            BaseFrame frame, std::vector<std::string>* notes) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(dir, error)) throw DataError(dir + ": not a directory");
  // The number of `name` as PREFIX + digits + one of `suffixes`, or "".
  const auto number = [](const std::string& name, const std::string& prefix,
                         std::initializer_list<const char*> suffixes) -> std::string {
    for (const std::string suffix : suffixes) {
      if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
        continue;
      }
      const std::string n = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
      const bool digits =
          std::all_of(n.begin(), n.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
      if (!digits) continue;
      if (n.size() > 9) throw DataError(name + ": numbers of more than 9 digits are not read");
      return n;
    }
    return "";
  };
  // By number (scene1 and scene0001 are one problem, and an error): the files and their text.
  struct Pair {
    std::string n, scene, request;
  };
  std::map<long, Pair> pairs;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    for (const bool is_scene : {true, false}) {
      const std::string n = is_scene ? number(name, "scene", {".yaml", ".scene"})
                                     : number(name, "request", {".yaml"});
      if (n.empty()) continue;
      Pair& slot = pairs[std::stol(n)];
      std::string& file = is_scene ? slot.scene : slot.request;
      if (!file.empty()) {
        throw DataError(entry.path().string() + ": problem " + n + " again (also " + file + ")");
      }
      // scene0001 with request1: the same number written two ways, a mistake to point out
      // (and which spelling names the query would depend on the listing's order).
      if (!slot.n.empty() && slot.n != n) {
        throw DataError(entry.path().string() + ": problem " + n + " written as " + slot.n +
                        " beside it (" + (is_scene ? slot.request : slot.scene) + ")");
      }
      file = entry.path().string();
      slot.n = n;
    }
  }
  if (error) throw DataError(dir + ": cannot be listed: " + error.message());
  if (pairs.empty()) throw DataError(dir + ": no sceneNNNN.yaml / requestNNNN.yaml pairs");

  // Names stay names; paths (as resolveDataFile tells them: a '/' or ".yaml") become
  // absolute, so that the task loads from any directory.
  const auto kept = [](const std::string& name_or_path) {
    const bool path =
        name_or_path.find('/') != std::string::npos ||
        (name_or_path.size() > 5 && name_or_path.compare(name_or_path.size() - 5, 5, ".yaml") == 0);
    return path ? fs::absolute(name_or_path).lexically_normal().string() : name_or_path;
  };
  Task task;
  const fs::path canonical = fs::weakly_canonical(fs::absolute(dir), error);
  task.name = canonical.filename().empty() ? "imported" : canonical.filename().string();
  task.robot = kept(robot);
  task.tool = kept(tool);
  task.profile = kept(profile);
  task.generator = "imported from a MotionBenchMaker directory";
  const TaskContext context = loadContext(task);
  const collision::RobotGeometry arm = collision::robotGeometry(context.model.name);
  const Pose X_DW = dhBaseInScene(X_WB, frame).inverse();
  std::size_t self_pairs = 0, with_matrix = 0;  // the most in one scene; scenes with one
  std::set<std::string> unmatched_seen;
  std::string unmatched;
  std::vector<std::string> request_files;
  std::vector<std::string> start_sources;  // "FILE: start_state" or "SCENE: robot_state"
  for (const auto& [key, files] : pairs) {
    if (files.scene.empty()) {
      throw DataError(files.request + ": no scene" + files.n + ".yaml beside it");
    }
    if (files.request.empty()) {
      throw DataError(files.scene + ": no request" + files.n + ".yaml beside it");
    }
    collision::Scene scene = sceneInFrame(collision::loadScene(files.scene), X_DW);
    scene.name = "scene" + files.n;
    for (const collision::SceneObject& o : scene.objects) {
      if (!(o.X_WS.translation().cwiseAbs().maxCoeff() <= collision::kMaxExtent)) {
        throw DataError(files.scene + ": object '" + o.id +
                        "' is beyond 1000 m of the robot's base once placed by the base pose");
      }
    }
    const PlanRequest request = readMotionPlanRequest(files.request, files.scene);
    Query q = requestQuery(request, context.model, context.tool, X_DW);
    const collision::AllowedCollisionMatrix matrix =
        collision::loadAllowedCollisionMatrix(files.scene);
    if (!matrix.empty()) {
      ++with_matrix;
      const MatrixContacts allowed =
          matrixContacts(matrix, arm, context.tool, scene, request.joint_prefix);
      q.allowed_contacts = allowed.contacts;
      self_pairs = std::max(self_pairs, allowed.self_pairs);
      for (const std::string& name : allowed.unmatched) {
        if (unmatched_seen.insert(name).second) {
          unmatched += (unmatched.empty() ? "" : ", ") + messageText(name);
        }
      }
    }
    q.id = files.n;
    q.scene = static_cast<int>(task.scenes.size());
    task.scenes.push_back(std::move(scene));
    task.queries.push_back(std::move(q));
    request_files.push_back(files.request);
    // Where the start came from, for a start the checks below refuse.
    start_sources.push_back(request.start_from_scene ? files.scene + ": robot_state"
                                                     : files.request + ": start_state");
  }
  // Each query as a task's must be, the request named when it is not.
  for (std::size_t k = 0; k < task.queries.size(); ++k) {
    const collision::CollisionWorld world = collisionWorld(task, context, k);
    if (const std::string why = collision::startProblem(world, task.queries[k].start);
        !why.empty()) {
      throw DataError(start_sources[k] + ": " + why);
    }
    // goalSet's own error (std::domain_error, the CLI's "unreachable") names the task.
    const auto& poses = task.queries[k].goal_poses;
    if (goalsets::computeGoalConfigurations(context.model, context.limits, poses, context.tool.X_FT)
            .empty()) {
      throw DataError(request_files[k] +
                      ": goal_constraints: no goal configuration within the joint limits (the "
                      "goal is out of reach)");
    }
  }
  if (notes && with_matrix > 0) {
    std::size_t contacts = 0;
    for (const Query& q : task.queries) contacts += q.allowed_contacts.size();
    std::string line = "allowed_collision_matrix of " + std::to_string(with_matrix) +
                       " scene(s): " + std::to_string(contacts) +
                       " body-object contact(s) allowed; up to " + std::to_string(self_pairs) +
                       " entries between links per scene left checked (the robot's and the "
                       "tool's own allowed pairs apply)";
    if (!unmatched.empty()) line += "; no body or object here for " + unmatched;
    notes->push_back(line);
  }
  return task;
}

}  // namespace multigoal::tasks
