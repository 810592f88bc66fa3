// MoveIt's planning scene as YAML: a moveit_msgs/PlanningScene message as `rostopic echo`,
// `ros2 topic echo` and MotionBenchMaker write it. Read here:
//   name: NAME                                   (optional)
//   world:
//     collision_objects:
//       - id: ID
//         header: {frame_id: F}                  (optional; the scene's frame or a fixed one)
//         pose: {position: P, orientation: Q}    (optional, newer MoveIt; primitives relative)
//         operation: 0                           (optional; ADD only: 0, "\0" or "ADD")
//         primitives:
//           - {type: 1 | box, dimensions: [x, y, z]}       1 box, 2 sphere [r],
//                                                          3 cylinder and 4 cone [height, r]
//         primitive_poses:
//           - {position: P, orientation: Q}
// with P as {x, y, z} or [x, y, z] and Q as {x, y, z, w} or [x, y, z, w] (ROS order; all
// zero is the identity, as MoveIt reads it). The allowed_collision_matrix is read apart
// (readAllowedCollisionMatrix); robot_state is the request reader's. Every other key of the
// message (colours, link_padding, ...) is ignored, except
//   fixed_frame_transforms:                       (optional; geometry_msgs/TransformStamped[])
//     - header: {frame_id: FIXED_FRAME}
//       child_frame_id: PLANNING_FRAME
//       transform: {translation: P, rotation: Q}  (FIXED_FRAME's pose in PLANNING_FRAME)
// as MoveIt writes them (Transforms::copyTransforms: the child is its target frame, one entry
// per known frame, the planning frame's own, the identity, among them, which MotionBenchMaker's
// files give without a header; its dumps give every object in the planning frame). The scene's
// frame is that planning frame, decided by the scene alone: without fixed frames it is "world".
// An object with no frame is in it; one in a fixed frame is placed by its transform; one in any
// other frame (a robot link's, say: its place depends on the robot's state, and this reader
// knows no robot) is refused, never taken for the scene's frame.
// Cylinders and cones are along their frame's z axis, centred on its origin, as in
// shape_msgs/SolidPrimitive and in collision::Shape.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <string>

#include "multigoal/collision/scene.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/yaml_reader.h"
#include "multigoal/kinematics/pose.h"

namespace multigoal::collision {
namespace {

// A vector given as a map of named components or as a list in the same order.
Eigen::VectorXd components(const YamlFile& file, const YamlNode& node, const std::string& where,
                           const char* const* names, int n) {
  if (node.isSequence()) return file.vector(node, where, n);
  if (!node.isMap()) {
    file.fail(node, where, "expected a map of " + std::string(names[0]) + "... or a list");
  }
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) {
    v[i] = file.number(file.required(node, where, names[i]), where + "." + names[i]);
  }
  return v;
}

}  // namespace

namespace {

// geometry_msgs/Pose or Transform: the translation under `position_key`, the rotation (a
// quaternion x y z w) under `rotation_key`, each optional.
Pose rosPose(const YamlFile& file, const YamlNode& node, const std::string& where,
             const char* position_key, const char* rotation_key) {
  static const char* const kXyz[] = {"x", "y", "z"};
  static const char* const kXyzw[] = {"x", "y", "z", "w"};
  if (!node.isMap()) {
    file.fail(node, where,
              std::string("expected a map with ") + position_key + " and " + rotation_key);
  }
  Pose X = Pose::Identity();
  const std::string p_where = where + "." + position_key, r_where = where + "." + rotation_key;
  if (node[position_key]) {
    const Eigen::Vector3d p = components(file, node[position_key], p_where, kXyz, 3);
    if (!(p.cwiseAbs().maxCoeff() <= kMaxExtent)) {
      file.fail(node[position_key], p_where, "coordinates beyond 1000 m");
    }
    X.translation() = p;
  }
  if (node[rotation_key]) {
    Eigen::Vector4d q = components(file, node[rotation_key], r_where, kXyzw, 4);
    // All zero is the identity, as MoveIt takes it (a ROS 1 Pose left unset has w = 0).
    // Otherwise scaled by a power of two first, so that no norm overflows (as readPose).
    const double scale = q.cwiseAbs().maxCoeff();
    if (scale > 0.0) {
      q = kinematics::powerOfTwoScaled(q);
      X.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
    }
  }
  return X;
}

}  // namespace

Pose readRosPose(const YamlFile& file, const YamlNode& node, const std::string& where) {
  return rosPose(file, node, where, "position", "orientation");
}

namespace {

// shape_msgs/SolidPrimitive: its type by number or name, its dimensions in the message's order.
Shape primitive(const YamlFile& file, const YamlNode& node, const std::string& where) {
  if (!node.isMap()) file.fail(node, where, "expected a map with type and dimensions");
  const YamlNode type_node = file.required(node, where, "type");
  std::string type = file.text(type_node, where + ".type");
  std::transform(type.begin(), type.end(), type.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (type == "1") type = "box";
  if (type == "2") type = "sphere";
  if (type == "3") type = "cylinder";
  if (type == "4") type = "cone";
  const int n = type == "box"                          ? 3
                : type == "sphere"                     ? 1
                : type == "cylinder" || type == "cone" ? 2
                                                       : 0;
  if (n == 0) {
    file.fail(type_node, where + ".type",
              "unknown primitive type '" + type_node.scalar() +
                  "' (known: 1 box, 2 sphere, 3 cylinder, 4 cone)");
  }
  const YamlNode dims = file.required(node, where, "dimensions");
  if (!dims.isSequence() || static_cast<int>(dims.size()) != n) {
    file.fail(dims, where + ".dimensions",
              "a " + type + " has " + std::to_string(n) + " dimension" + (n > 1 ? "s" : "") +
                  (type == "box"      ? " [x, y, z]"
                   : type == "sphere" ? " [radius]"
                                      : " [height, radius]"));
  }
  const Eigen::VectorXd d = file.vector(dims, where + ".dimensions", n);
  if (!(d.minCoeff() > 0.0)) file.fail(dims, where + ".dimensions", "must be positive");
  if (!(d.maxCoeff() <= kMaxExtent)) file.fail(dims, where + ".dimensions", "beyond 1000 m");
  if (type == "box") return Shape::box(d[0], d[1], d[2]);
  if (type == "sphere") return Shape::sphere(d[0]);
  Shape s = Shape::cylinder(d[1], d[0]);
  if (type == "cone") s.type = Shape::Type::kCone;
  return s;
}

// A value for a message: in quotes, control characters as \xNN.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) {
      const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  return out + "'";
}

bool nonEmpty(const YamlNode& node) { return node && node.isSequence() && node.size() > 0; }

// A header's frame_id ("" when there is none), ROS 1's leading '/' dropped as tf2 does.
std::string frameId(const YamlFile& file, const YamlNode& header, const std::string& where) {
  if (!header || header.isNull()) return "";
  if (!header.isMap()) file.fail(header, where, "expected a map with frame_id");
  if (!header["frame_id"] || header["frame_id"].isNull()) return "";
  std::string frame = file.text(header["frame_id"], where + ".frame_id");
  if (!frame.empty() && frame.front() == '/') frame.erase(0, 1);
  return frame;
}

// The frames a scene's objects may name: its planning frame (the identity) and each fixed frame
// of fixed_frame_transforms, placed in it.
struct Frames {
  std::string scene;  // "" until known
  std::vector<std::pair<std::string, Pose>> fixed;
};

Frames fixedFrames(const YamlFile& file, const YamlNode& root) {
  Frames frames;
  const YamlNode list = root["fixed_frame_transforms"];
  if (!list || list.isNull()) return frames;
  if (!list.isSequence()) {
    file.fail(list, "fixed_frame_transforms", "expected a list of transforms");
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "fixed_frame_transforms[" + std::to_string(i) + "]";
    const YamlNode t = list[i];
    if (!t.isMap()) file.fail(t, at, "expected a transform (a map)");
    // MoveIt's order: the fixed frame in the header, the planning frame as the child. Without a
    // header (or frame), the entry is the planning frame's own.
    std::string planning =
        file.text(file.required(t, at, "child_frame_id"), at + ".child_frame_id");
    if (!planning.empty() && planning.front() == '/') planning.erase(0, 1);
    if (planning.empty()) file.fail(t["child_frame_id"], at + ".child_frame_id", "empty");
    if (!frames.scene.empty() && planning != frames.scene) {
      file.fail(t["child_frame_id"], at + ".child_frame_id",
                "'" + planning + "', but an earlier transform's is '" + frames.scene +
                    "' (all are to the planning frame)");
    }
    frames.scene = planning;
    std::string fixed = frameId(file, t["header"], at + ".header");
    if (fixed.empty()) fixed = planning;
    const Pose X = rosPose(file, file.required(t, at, "transform"), at + ".transform",
                           "translation", "rotation");
    if (fixed == planning) {
      // The planning frame's own entry: the identity, or the file contradicts itself.
      if (!X.isApprox(Pose::Identity(), 1e-9)) {
        file.fail(t["transform"], at + ".transform",
                  "the planning frame '" + planning + "' placed other than at itself");
      }
      continue;
    }
    for (const auto& [name, placed] : frames.fixed) {
      if (name == fixed) file.fail(t["header"], at + ".header.frame_id", "given twice");
    }
    frames.fixed.emplace_back(fixed, X);
  }
  return frames;
}

// The scene's frame when no fixed_frame_transforms names one (MoveIt's and tf2's world frame).
constexpr const char* kDefaultSceneFrame = "world";

// Where an object's frame lies in the scene's frame.
Pose objectFrame(const YamlFile& file, const YamlNode& object, const std::string& named,
                 const Frames& frames) {
  const std::string frame = frameId(file, object["header"], named + ".header");
  if (frame.empty() || frame == frames.scene) return Pose::Identity();
  for (const auto& [name, X] : frames.fixed) {
    if (name == frame) return X;
  }
  file.fail(object["header"], named + ".header.frame_id",
            "'" + frame + "' is neither the scene's frame '" + frames.scene +
                "' nor one of its fixed_frame_transforms (a robot link's frame is placed by the "
                "robot's state, which a scene file does not fix)");
}

}  // namespace

Scene readMoveItPlanningScene(const YamlFile& file, const YamlNode& root) {
  if (!root.isMap()) file.fail(root, "", "expected a planning scene (a map with world)");
  Scene scene;
  if (root["name"]) scene.name = file.text(root["name"], "name");
  const YamlNode world = file.required(root, "", "world");
  if (!world.isMap()) file.fail(world, "world", "expected a map with collision_objects");
  Frames frames = fixedFrames(file, root);
  if (frames.scene.empty()) frames.scene = kDefaultSceneFrame;
  const YamlNode objects = world["collision_objects"];
  if (!objects || objects.isNull()) return scene;
  if (!objects.isSequence()) {
    file.fail(objects, "world.collision_objects", "expected a list of collision objects");
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const YamlNode object = objects[i];
    const std::string at = "world.collision_objects[" + std::to_string(i) + "]";
    if (!object.isMap()) file.fail(object, at, "expected a collision object (a map)");
    const std::string id = file.text(file.required(object, at, "id"), at + ".id");
    const std::string named = "object '" + id + "'";
    if (scene.find(id) >= 0) file.fail(object["id"], named, "duplicate id");
    if (const YamlNode op = object["operation"]; op) {
      // A byte: 0 as rostopic echo writes it, the character "\0" as ros2 topic echo does.
      const std::string o = file.text(op, named + ".operation");
      if (o != "0" && o != std::string(1, '\0') && o != "ADD" && o != "add") {
        file.fail(op, named + ".operation", "only ADD (0) is supported, got " + quoted(o));
      }
    }
    if (nonEmpty(object["meshes"])) {
      file.fail(object["meshes"], named + ".meshes", "meshes are not supported; use primitives");
    }
    if (nonEmpty(object["planes"])) {
      file.fail(object["planes"], named + ".planes", "planes are not supported; use primitives");
    }
    const Pose X_WF = objectFrame(file, object, named, frames);
    const Pose X_WO = X_WF * (object["pose"] ? readRosPose(file, object["pose"], named + ".pose")
                                             : Pose::Identity());
    const YamlNode primitives = file.required(object, named, "primitives");
    const YamlNode poses = file.required(object, named, "primitive_poses");
    if (!primitives.isSequence() || primitives.size() == 0) {
      file.fail(primitives, named + ".primitives", "expected a non-empty list of primitives");
    }
    if (!poses.isSequence() || poses.size() != primitives.size()) {
      file.fail(poses, named + ".primitive_poses",
                "expected one pose per primitive (" + std::to_string(primitives.size()) + ")");
    }
    for (std::size_t k = 0; k < primitives.size(); ++k) {
      const std::string each = named + ".primitives[" + std::to_string(k) + "]";
      SceneObject placed;
      placed.id = k == 0 ? id : id + "/" + std::to_string(k);
      placed.moveit_id = id;
      if (scene.find(placed.id) >= 0) file.fail(object["id"], named, "duplicate id " + placed.id);
      placed.shape = primitive(file, primitives[k], each);
      placed.X_WS =
          X_WO * readRosPose(file, poses[k], named + ".primitive_poses[" + std::to_string(k) + "]");
      scene.objects.push_back(placed);
    }
  }
  return scene;
}

namespace {

// A bool as YAML 1.2's core schema writes it.
bool flag(const YamlFile& file, const YamlNode& node, const std::string& where) {
  const std::string text = node.isScalar() ? node.scalar() : "";
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  file.fail(node, where, "expected true or false");
}

// A list of names, each once.
std::vector<std::string> names(const YamlFile& file, const YamlNode& node,
                               const std::string& where) {
  std::vector<std::string> out;
  if (!node || node.isNull()) return out;
  if (!node.isSequence()) file.fail(node, where, "expected a list of names");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < node.size(); ++i) {
    out.push_back(file.text(node[i], where));
    if (!seen.insert(out.back()).second) {
      file.fail(node[i], where, "name " + quoted(messageText(out.back())) + " twice");
    }
  }
  return out;
}

// Values given for `count` names: a list of that length; absent, null or [] when none.
void requireCount(const YamlFile& file, const YamlNode& values, const YamlNode& parent,
                  const std::string& where, std::size_t count, const std::string& what) {
  const bool none = !values || values.isNull() || (values.isSequence() && values.size() == 0);
  if (count == 0 && !none) file.fail(values, where, "values without names");
  if (count > 0 && (!values.isSequence() || values.size() != count)) {
    file.fail(values ? values : parent, where,
              "expected one " + what + " per name (" + std::to_string(count) + ")");
  }
}

}  // namespace

bool AllowedCollisionMatrix::allows(const std::string& a, const std::string& b) const {
  const auto at = [this](const std::string& n) {
    const auto it = std::find(names.begin(), names.end(), n);
    return it == names.end() ? names.size() : static_cast<std::size_t>(it - names.begin());
  };
  const std::size_t i = at(a), j = at(b);
  if (i < names.size() && j < names.size()) return enabled[i][j] != 0;
  const auto fallback = [this](const std::string& n) -> int {
    for (const auto& [name, value] : defaults) {
      if (name == n) return value ? 1 : 0;
    }
    return -1;
  };
  const int da = fallback(a), db = fallback(b);
  if (da < 0 && db < 0) return false;
  return da != 0 && db != 0;  // one absent (-1) is no veto; a false one is
}

bool AllowedCollisionMatrix::empty() const {
  for (const auto& row : enabled) {
    if (std::find(row.begin(), row.end(), 1) != row.end()) return false;
  }
  return std::none_of(defaults.begin(), defaults.end(), [](const auto& d) { return d.second; });
}

AllowedCollisionMatrix readAllowedCollisionMatrix(const YamlFile& file, const YamlNode& root) {
  AllowedCollisionMatrix acm;
  const YamlNode node = root.isMap() ? root["allowed_collision_matrix"] : YamlNode();
  if (!node || node.isNull()) return acm;
  const std::string at = "allowed_collision_matrix";
  if (!node.isMap()) file.fail(node, at, "expected a map with entry_names and entry_values");
  acm.names = names(file, node["entry_names"], at + ".entry_names");
  const std::size_t n = acm.names.size();
  const YamlNode values = node["entry_values"];
  requireCount(file, values, node, at + ".entry_values", n, "row");
  // Row by row, each checked before it is kept, so that memory follows the file's size.
  for (std::size_t i = 0; i < n; ++i) {
    const std::string row_at = at + ".entry_values[" + std::to_string(i) + "]";
    YamlNode row = values[i];
    if (row.isMap()) row = file.required(row, row_at, "enabled");  // AllowedCollisionEntry
    if (!row.isSequence() || row.size() != n) {
      file.fail(row, row_at, "expected " + std::to_string(n) + " values, one per entry name");
    }
    std::vector<char>& kept = acm.enabled.emplace_back(n, 0);
    for (std::size_t j = 0; j < n; ++j) {
      const std::string cell = row_at + "[" + std::to_string(j) + "]";
      kept[j] = flag(file, row[j], cell) ? 1 : 0;
      if (j < i && kept[j] != acm.enabled[j][i]) {
        file.fail(row[j], cell,
                  "differs from entry_values[" + std::to_string(j) + "][" + std::to_string(i) +
                      "] (" + quoted(messageText(acm.names[i])) + " and " +
                      quoted(messageText(acm.names[j])) + "): the matrix must be symmetric");
      }
    }
  }
  const std::vector<std::string> defaults =
      names(file, node["default_entry_names"], at + ".default_entry_names");
  const YamlNode default_values = node["default_entry_values"];
  requireCount(file, default_values, node, at + ".default_entry_values", defaults.size(), "value");
  for (std::size_t i = 0; i < defaults.size(); ++i) {
    acm.defaults.emplace_back(
        defaults[i],
        flag(file, default_values[i], at + ".default_entry_values[" + std::to_string(i) + "]"));
  }
  return acm;
}

}  // namespace multigoal::collision
