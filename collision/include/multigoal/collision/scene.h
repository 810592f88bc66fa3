#pragma once
/// \file
/// \brief Scenes: named collision primitives with poses in the world (= DH base) frame. Loaded
/// from multigoal's YAML scenes or from MoveIt's .scene text format.

#include <string>
#include <utility>
#include <vector>

#include "multigoal/collision/shape.h"

namespace multigoal::collision {

struct SceneObject {
  SceneObject() = default;
  SceneObject(std::string id_, Shape shape_, const Pose& X_WS_ = Pose::Identity(),
              std::string moveit_id_ = "")
      : id(std::move(id_)), shape(shape_), X_WS(X_WS_), moveit_id(std::move(moveit_id_)) {}

  std::string id;
  Shape shape;
  Pose X_WS = Pose::Identity();  ///< The shape's frame in the world.
  /// \brief The MoveIt collision object this is a primitive of, where the scene is MoveIt's
  /// (its primitives become objects "ID", "ID/1", ...): the name its allowed collision matrix
  /// gives it. "" elsewhere: the id is the name.
  std::string moveit_id;
};

struct Scene {
  std::string name;
  std::vector<SceneObject> objects;

  /// \brief Index of the object with this id, or -1.
  int find(const std::string& id) const;
};

/// \brief A YAML scene file:
///   name: NAME
///   objects:
///     - {id: ID, shape: box, size: [x, y, z], position: [...], orientation: [w, x, y, z]}
/// Throws DataError naming the file, line, object and problem; ids must be unique.
Scene loadSceneYaml(const std::string& path);

/// \brief The `objects` list of a YAML node (a scene file or the scene section of a task).
Scene readScene(const YamlFile& file, const YamlNode& node, const std::string& where);

/// \brief MoveIt's .scene text format (PlanningScene::saveGeometryToStream). An object with
/// several shapes becomes objects "ID", "ID/1", "ID/2", ...; meshes are rejected.
Scene loadMoveItScene(const std::string& path);

/// \brief MoveIt's planning scene as YAML (moveit_msgs/PlanningScene as `rostopic echo`,
/// `ros2 topic echo` and MotionBenchMaker write it): world.collision_objects[] with their
/// primitives (box, sphere, cylinder, cone, by number or name; dimensions in
/// shape_msgs/SolidPrimitive's order: box [x, y, z], sphere [r], cylinder and cone [height,
/// r]), primitive_poses and, where present, the object's pose; positions {x, y, z} or lists,
/// orientations {x, y, z, w} or lists in that order (all zero: the identity, as MoveIt reads
/// it); the operation ADD (0, or the character "\0" that ros2 topic echo writes for the byte).
/// An object with several primitives becomes
/// objects "ID", "ID/1", ...; meshes and planes are rejected. Throws DataError "FILE:LINE:
/// object 'ID'.key: problem".
Scene readMoveItPlanningScene(const YamlFile& file, const YamlNode& root);

/// \brief A planning scene's allowed_collision_matrix (moveit_msgs/AllowedCollisionMatrix). Its
/// names are the robot's link names and the objects' ids; what they stand for is the caller's.
struct AllowedCollisionMatrix {
  std::vector<std::string> names;          ///< entry_names
  std::vector<std::vector<char>> enabled;  ///< entry_values: names.size() rows, symmetric
  std::vector<std::pair<std::string, bool>> defaults;  ///< default_entry_names and values

  /// \brief MoveIt's rule (collision_detection::AllowedCollisionMatrix::getAllowedCollision):
  /// the entry of `a` and `b` where both are entry names; else their default entries, a false
  /// one winning; else false (checked).
  bool allows(const std::string& a, const std::string& b) const;
  /// \brief Whether the matrix allows anything at all.
  bool empty() const;
};

/// \brief The `allowed_collision_matrix` of a MoveIt planning scene's YAML `root` (empty
/// without one): entry_names[] with entry_values[] as N rows of N booleans, each row a list
/// or, as ros2 topic echo prints AllowedCollisionEntry, a map {enabled: [...]};
/// default_entry_names[] with default_entry_values[]. Throws DataError "FILE:LINE:
/// allowed_collision_matrix.KEY: problem" for a repeated name, a row of another length (before
/// it is stored: memory follows the file), a value that is not true or false, an entry that
/// differs from its mirror across the diagonal, values without names.
AllowedCollisionMatrix readAllowedCollisionMatrix(const YamlFile& file, const YamlNode& root);

/// \brief The allowed_collision_matrix of the scene file `path` when loadScene reads it as a
/// MoveIt planning scene in YAML; empty for any other scene.
AllowedCollisionMatrix loadAllowedCollisionMatrix(const std::string& path);

/// \brief A geometry_msgs/Pose in YAML as MoveIt's messages hold it: `position` {x, y, z} or a
/// list, `orientation` {x, y, z, w} or a list in that order (all zero: the identity), either
/// optional; coordinates beyond kMaxExtent rejected. Throws DataError "FILE:LINE: WHERE...".
Pose readRosPose(const YamlFile& file, const YamlNode& node, const std::string& where);

/// \brief By content: ".scene" files are MoveIt's text format; a YAML file whose top level has
/// `world` is a MoveIt planning scene; any other YAML file is loadSceneYaml's format.
Scene loadScene(const std::string& path);

/// \brief Whether loadScene reads `path` as one of MoveIt's formats (whose frame is MoveIt's
/// planning frame, the URDF's, not the DH base); throws as loadScene for a file it cannot read.
bool isMoveItScene(const std::string& path);

}  // namespace multigoal::collision
