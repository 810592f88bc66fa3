#pragma once
/// \file
/// \brief Collision primitives. Each is centred on its own frame, with the axis of cylinders,
/// capsules and cones along the frame's z (FCL's convention). A mesh is its triangles' surface,
/// in the shape's frame (robot and tool bodies only: scenes hold primitives).

#include <memory>
#include <string>

#include "multigoal/collision/triangle_mesh.h"
#include "multigoal/kinematics/types.h"

namespace multigoal {
class YamlFile;
class YamlNode;
}  // namespace multigoal

namespace multigoal::collision {

using kinematics::Pose;

struct Shape {
  enum class Type { kBox, kSphere, kCylinder, kCapsule, kCone, kMesh };
  Type type = Type::kSphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< Box edge lengths (m).
  double radius = 0.0;  ///< Sphere, cylinder, capsule, cone; mesh: the farthest vertex's distance.
  double length = 0.0;  ///< Cylinder, cone: height; capsule: length of the axis segment.
  std::shared_ptr<const TriangleMesh> mesh;  ///< Mesh: its surface (shared, never changed).

  static Shape box(double x, double y, double z);
  static Shape sphere(double radius);
  static Shape cylinder(double radius, double length);
  static Shape capsule(double radius, double length);
  /// \brief Throws InvalidArgument for a null mesh or one whose invariant does not hold.
  static Shape triangles(std::shared_ptr<const TriangleMesh> mesh);

  /// \brief Radius of a sphere about the shape's origin that contains it.
  double boundingRadius() const;
};

const char* toString(Shape::Type type);

/// \brief The largest length or coordinate a scene, robot or tool may hold (m): beyond a
/// kilometre a number is a mistake, and FCL's tree and the checkers' arithmetic lose their
/// meaning (1e155 crashed FCL). Every reader refuses more.
inline constexpr double kMaxExtent = 1000.0;

/// \brief A shape and its pose in a parent frame, read from YAML:
///   shape: box | sphere | cylinder | capsule | cone
///   size: [x, y, z] (box) / radius: R (others) / length: L (cylinder, capsule, cone)
///   position: [x, y, z] and orientation: [w, x, y, z] (both optional), or, for cylinders and
///   capsules, from: [x, y, z] and to: [x, y, z], the axis end points, instead of length and pose.
/// Throws DataError naming the file, line, `where` and the problem (unknown type, a missing,
/// negative or zero dimension, a zero quaternion).
struct PlacedShape {
  Shape shape;
  Pose pose = Pose::Identity();
};
PlacedShape readPlacedShape(const YamlFile& file, const YamlNode& node, const std::string& where);

/// \brief A pose from YAML keys position and orientation (w x y z), both optional.
Pose readPose(const YamlFile& file, const YamlNode& node, const std::string& where);

}  // namespace multigoal::collision
