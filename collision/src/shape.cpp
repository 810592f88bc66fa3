#include "multigoal/collision/shape.h"

#include <cmath>

#include "multigoal/core/errors.h"
#include "multigoal/core/yaml_reader.h"
#include "multigoal/kinematics/pose.h"

namespace multigoal::collision {

Shape Shape::box(double x, double y, double z) {
  Shape s;
  s.type = Type::kBox;
  s.size = Eigen::Vector3d(x, y, z);
  return s;
}

Shape Shape::sphere(double radius) {
  Shape s;
  s.type = Type::kSphere;
  s.radius = radius;
  return s;
}

Shape Shape::cylinder(double radius, double length) {
  Shape s;
  s.type = Type::kCylinder;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape Shape::capsule(double radius, double length) {
  Shape s;
  s.type = Type::kCapsule;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape Shape::triangles(std::shared_ptr<const TriangleMesh> mesh) {
  if (!mesh) throw InvalidArgument("mesh shape: no mesh");
  mesh->check();
  Shape s;
  s.type = Type::kMesh;
  s.radius = mesh->boundingRadius();
  s.mesh = std::move(mesh);
  return s;
}

double Shape::boundingRadius() const {
  switch (type) {
    case Type::kBox:
      return 0.5 * size.norm();
    case Type::kSphere:
      return radius;
    case Type::kCapsule:
      return 0.5 * length + radius;
    case Type::kCylinder:
    case Type::kCone:
      return std::hypot(0.5 * length, radius);
    case Type::kMesh:
      return radius;
  }
  return 0.0;
}

const char* toString(Shape::Type type) {
  switch (type) {
    case Shape::Type::kBox:
      return "box";
    case Shape::Type::kSphere:
      return "sphere";
    case Shape::Type::kCylinder:
      return "cylinder";
    case Shape::Type::kCapsule:
      return "capsule";
    case Shape::Type::kCone:
      return "cone";
    case Shape::Type::kMesh:
      return "mesh";
  }
  return "?";
}

namespace {

Eigen::Vector3d point(const YamlFile& file, const YamlNode& node, const std::string& where) {
  const Eigen::Vector3d p = file.vector(node, where, 3);
  if (!(p.cwiseAbs().maxCoeff() <= kMaxExtent)) {
    file.fail(node, where, "coordinates beyond 1000 m");
  }
  return p;
}

double positive(const YamlFile& file, const YamlNode& node, const std::string& where,
                const char* key) {
  const YamlNode value = file.required(node, where, key);
  const double v = file.number(value, where + "." + key);
  if (!(v > 0.0)) file.fail(value, where + "." + key, "must be positive, got " + value.scalar());
  if (!(v <= kMaxExtent)) file.fail(value, where + "." + key, "beyond 1000 m: " + value.scalar());
  return v;
}

}  // namespace

Pose readPose(const YamlFile& file, const YamlNode& node, const std::string& where) {
  Pose pose = Pose::Identity();
  if (!node.isMap()) file.fail(node, where, "expected a map with position and orientation");
  if (node["position"]) pose.translation() = point(file, node["position"], where + ".position");
  if (node["orientation"]) {
    Eigen::Vector4d q = file.vector(node["orientation"], where + ".orientation", 4);
    // Scaled by a power of two before the norm, so that components near the largest double do
    // not overflow it; a power of two changes no bit of the normalised result.
    const double scale = q.cwiseAbs().maxCoeff();
    if (!(scale > 0.0)) file.fail(node["orientation"], where + ".orientation", "zero quaternion");
    q = kinematics::powerOfTwoScaled(q);
    pose.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  }
  return pose;
}

PlacedShape readPlacedShape(const YamlFile& file, const YamlNode& node, const std::string& where) {
  PlacedShape out;
  const std::string type = file.text(file.required(node, where, "shape"), where + ".shape");
  const bool has_ends = node["from"] || node["to"];
  if (type == "box") {
    const YamlNode size = file.required(node, where, "size");
    const Eigen::VectorXd s = file.vector(size, where + ".size", 3);
    if (!(s.minCoeff() > 0.0)) file.fail(size, where + ".size", "box sizes must be positive");
    if (!(s.maxCoeff() <= kMaxExtent)) file.fail(size, where + ".size", "box sizes beyond 1000 m");
    out.shape = Shape::box(s[0], s[1], s[2]);
  } else if (type == "sphere") {
    out.shape = Shape::sphere(positive(file, node, where, "radius"));
  } else if (type == "cylinder" || type == "capsule" || type == "cone") {
    const double radius = positive(file, node, where, "radius");
    double length = 0.0;
    if (has_ends && type != "cone") {
      const Eigen::Vector3d a = point(file, file.required(node, where, "from"), where + ".from");
      const Eigen::Vector3d b = point(file, file.required(node, where, "to"), where + ".to");
      length = (b - a).norm();
      if (!(length > 0.0)) file.fail(node, where, "from and to are the same point");
      out.pose.translation() = 0.5 * (a + b);
      out.pose.linear() =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (b - a) / length)
              .toRotationMatrix();
    } else {
      length = positive(file, node, where, "length");
    }
    out.shape.type = type == "cylinder"  ? Shape::Type::kCylinder
                     : type == "capsule" ? Shape::Type::kCapsule
                                         : Shape::Type::kCone;
    out.shape.radius = radius;
    out.shape.length = length;
  } else {
    file.fail(node["shape"], where + ".shape",
              "unknown shape type '" + type + "' (known: box, sphere, cylinder, capsule, cone)");
  }
  if (!has_ends) out.pose = readPose(file, node, where);
  return out;
}

}  // namespace multigoal::collision
