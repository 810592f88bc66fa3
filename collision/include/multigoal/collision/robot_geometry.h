#pragma once
/// \file
/// \brief The robot's collision bodies per link (data/robots/collision/*.yaml) and tools
/// (data/tools/*.yaml: bodies on the flange and the flange-to-tool-centre-point transform).

#include <string>
#include <utility>
#include <vector>

#include "multigoal/collision/shape.h"

namespace multigoal::collision {

/// \brief One rigid collision body. `link` is the DH frame it moves with: 0 = base, 1..6 = the
/// links, 6 also for tool bodies. `X_LS` is the shape's pose in that frame.
struct Body {
  std::string name;
  int link = 0;
  Shape shape;
  Pose X_LS = Pose::Identity();
};

/// \brief A robot's bodies and the pairs that are never checked against each other. Bodies on
/// the same or adjacent links are never checked; `allowed_pairs` names further pairs by body
/// name (the data says why).
struct RobotGeometry {
  std::string robot;
  std::vector<Body> bodies;
  std::vector<std::pair<std::string, std::string>> allowed_pairs;

  int find(const std::string& name) const;
};

/// \brief A tool on the flange: its bodies (link 6) and X_FT, the tool centre point in the
/// flange frame.
struct Tool {
  std::string name;
  std::vector<Body> bodies;
  Pose X_FT = Pose::Identity();
  std::vector<std::pair<std::string, std::string>> allowed_pairs;
  /// \brief How the tool enters and leaves a task pose (optional `approach: {axis, distance}`):
  /// along `approach_axis_T` (unit, TCP frame) over the last `approach_distance` metres, as a
  /// gripper goes into a bin. Zero distance: no such direction (the vine cutter).
  Eigen::Vector3d approach_axis_T = Eigen::Vector3d::UnitZ();
  double approach_distance = 0.0;
};

RobotGeometry loadRobotGeometry(const std::string& path);
/// \brief data/robots/collision/NAME.yaml, or a path.
RobotGeometry robotGeometry(const std::string& name_or_path);

Tool loadTool(const std::string& path);
/// \brief data/tools/NAME.yaml, or a path.
Tool tool(const std::string& name_or_path);

/// \brief The robot's bodies with the tool's appended (names must not clash).
RobotGeometry withTool(const RobotGeometry& robot, const Tool& tool);

}  // namespace multigoal::collision
