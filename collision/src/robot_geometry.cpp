#include "multigoal/collision/robot_geometry.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "multigoal/collision/urdf_fragment.h"
#include "multigoal/core/data_paths.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/yaml_reader.h"

namespace multigoal::collision {
namespace {

namespace fs = std::filesystem;

std::vector<Body> readBodies(const YamlFile& file, const YamlNode& list, bool tool) {
  if (!list.isSequence()) file.fail(list, "bodies", "expected a list of bodies");
  std::vector<Body> bodies;
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YamlNode item = list[i];
    const std::string at = "bodies[" + std::to_string(i) + "]";
    Body body;
    body.name = file.text(file.required(item, at, "name"), at + ".name");
    const std::string named = "body '" + body.name + "'";
    if (!names.insert(body.name).second) file.fail(item, named, "duplicate name");
    if (tool) {
      body.link = 6;
    } else {
      const double link = file.number(file.required(item, named, "link"), named + ".link");
      // The range first: converting a double outside int's range is undefined behaviour.
      if (!(link >= 0 && link <= 6) || link != std::floor(link)) {
        file.fail(item["link"], named + ".link", "must be an integer in 0..6");
      }
      body.link = static_cast<int>(link);
    }
    const PlacedShape placed = readPlacedShape(file, item, named);
    body.shape = placed.shape;
    body.X_LS = placed.pose;
    bodies.push_back(body);
  }
  return bodies;
}

std::vector<std::pair<std::string, std::string>> readPairs(const YamlFile& file,
                                                           const YamlNode& node) {
  std::vector<std::pair<std::string, std::string>> pairs;
  if (!node) return pairs;
  if (!node.isSequence()) file.fail(node, "allowed_pairs", "expected a list of [a, b] pairs");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YamlNode p = node[i];
    const std::string at = "allowed_pairs[" + std::to_string(i) + "]";
    if (!p.isSequence() || p.size() != 2) file.fail(p, at, "expected a pair [a, b]");
    pairs.emplace_back(file.text(p[0], at), file.text(p[1], at));
  }
  return pairs;
}

}  // namespace

int RobotGeometry::find(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

RobotGeometry loadRobotGeometry(const std::string& path) {
  const YamlFile file(path);
  RobotGeometry geometry;
  geometry.robot = file.text(file.required(file.root(), "", "robot"), "robot");
  geometry.bodies = readBodies(file, file.required(file.root(), "", "bodies"), false);
  geometry.allowed_pairs = readPairs(file, file.root()["allowed_pairs"]);
  for (const auto& [a, b] : geometry.allowed_pairs) {
    for (const auto& n : {a, b}) {
      if (geometry.find(n) < 0) {
        file.fail(file.root()["allowed_pairs"], "allowed_pairs", "unknown body '" + n + "'");
      }
    }
  }
  return geometry;
}

RobotGeometry robotGeometry(const std::string& name_or_path) {
  return loadRobotGeometry(resolveDataFile("robots/collision", name_or_path));
}

Tool loadTool(const std::string& path) {
  const YamlFile file(path);
  Tool t;
  t.name = file.text(file.required(file.root(), "", "name"), "name");
  const YamlNode urdf = file.root()["urdf"];
  const YamlNode listed = file.root()["bodies"];
  if (!urdf && !listed) file.fail(file.root(), "", "missing key 'bodies' (or 'urdf')");
  if (listed) t.bodies = readBodies(file, listed, true);
  // Frames a tool centre point may be given in: the flange's, or a link of the URDF's.
  std::map<std::string, Pose> frames;
  if (urdf) {
    if (!urdf.isMap()) file.fail(urdf, "urdf", "expected a map with file, root, flange");
    UrdfFragmentSource source;
    // Files named relative to the tool file, as a user writes them beside it.
    const fs::path here = fs::path(path).parent_path();
    auto relative = [&](const std::string& name) {
      return fs::path(name).is_absolute() ? name : (here / name).lexically_normal().string();
    };
    source.urdf = relative(file.text(file.required(urdf, "urdf", "file"), "urdf.file"));
    source.root = file.text(file.required(urdf, "urdf", "root"), "urdf.root");
    if (urdf["flange"]) source.flange = file.text(urdf["flange"], "urdf.flange");
    if (urdf["package_directory"]) {
      source.package_directory =
          relative(file.text(urdf["package_directory"], "urdf.package_directory"));
    }
    if (const YamlNode joints = urdf["joints"]) {
      if (!joints.isSequence())
        file.fail(joints, "urdf.joints", "expected a list of {name, position}");
      for (std::size_t i = 0; i < joints.size(); ++i) {
        const std::string at = "urdf.joints[" + std::to_string(i) + "]";
        const YamlNode j = joints[i];
        if (!j.isMap()) file.fail(j, at, "expected a map with name and position");
        const std::string name = file.text(file.required(j, at, "name"), at + ".name");
        if (source.joints.count(name)) file.fail(j, at, "joint '" + name + "' given twice");
        source.joints[name] = file.number(file.required(j, at, "position"), at + ".position");
      }
    }
    UrdfFragment fragment = readUrdfFragment(source);
    for (auto& body : fragment.bodies) {
      for (const auto& mine : t.bodies) {
        if (mine.name == body.name)
          file.fail(listed, "bodies", "body '" + body.name + "' is also a URDF link's");
      }
      t.bodies.push_back(std::move(body));
    }
    frames = std::move(fragment.X_F_link);
  }
  const YamlNode tcp = file.required(file.root(), "", "tool_centre_point");
  t.X_FT = readPose(file, tcp, "tool_centre_point");
  if (tcp.isMap() && tcp["link"]) {
    const std::string link = file.text(tcp["link"], "tool_centre_point.link");
    const auto frame = frames.find(link);
    if (frame == frames.end()) {
      file.fail(tcp["link"], "tool_centre_point.link",
                "'" + link + "' is not a link of the tool's URDF fragment (or its flange)");
    }
    t.X_FT = frame->second * t.X_FT;
  }
  t.allowed_pairs = readPairs(file, file.root()["allowed_pairs"]);
  if (const YamlNode approach = file.root()["approach"]) {
    const Eigen::VectorXd axis =
        file.vector(file.required(approach, "approach", "axis"), "approach.axis", 3);
    if (axis.norm() < 1e-9) file.fail(approach["axis"], "approach.axis", "zero axis");
    t.approach_axis_T = axis.normalized();
    t.approach_distance =
        file.number(file.required(approach, "approach", "distance"), "approach.distance");
    if (!(t.approach_distance > 0.0)) {
      file.fail(approach["distance"], "approach.distance", "must be positive");
    }
  }
  return t;
}

Tool tool(const std::string& name_or_path) {
  return loadTool(resolveDataFile("tools", name_or_path));
}

RobotGeometry withTool(const RobotGeometry& robot, const Tool& t) {
  RobotGeometry out = robot;
  for (const auto& body : t.bodies) {
    if (out.find(body.name) >= 0) {
      throw InvalidArgument("tool '" + t.name + "' body '" + body.name +
                            "' has the name of a robot body");
    }
    out.bodies.push_back(body);
  }
  for (const auto& pair : t.allowed_pairs) out.allowed_pairs.push_back(pair);
  return out;
}

}  // namespace multigoal::collision
