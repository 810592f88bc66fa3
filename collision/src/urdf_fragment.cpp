#include "multigoal/collision/urdf_fragment.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <set>

#include "multigoal/collision/shape.h"
#include "multigoal/core/errors.h"

namespace multigoal::collision {
namespace {

namespace fs = std::filesystem;

// urdfdom reports why it failed only through console_bridge: this keeps the first error (for
// the message) and prints nothing.
class FirstError : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first.empty()) first = text;
  }
  std::string first;
};

urdf::ModelInterfaceSharedPtr parse(const std::string& path, const std::string& where) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw DataError(where + ": no such file");
  static std::mutex mutex;  // console_bridge's handler is global
  const std::lock_guard<std::mutex> lock(mutex);
  FirstError errors;
  console_bridge::useOutputHandler(&errors);
  struct Restore {  // also when the parser throws
    ~Restore() { console_bridge::restorePreviousOutputHandler(); }
  } restore;
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  if (!model) {
    throw DataError(where + ": not a URDF urdfdom can read" +
                    (errors.first.empty() ? "" : " (" + messageText(errors.first) + ")"));
  }
  return model;
}

// Throws DataError "WHERE: WHAT: ..." for a pose a URDF may not hold: a coordinate or a
// quaternion component that is not finite, a translation beyond kMaxExtent, a zero quaternion.
Pose toPose(const urdf::Pose& p, const std::string& where, const std::string& what) {
  const Eigen::Vector3d t(p.position.x, p.position.y, p.position.z);
  const Eigen::Vector4d q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  if (!(t.cwiseAbs().maxCoeff() <= kMaxExtent) || !q.allFinite() || !(q.norm() > 0.0)) {
    throw DataError(where + ": " + messageText(what) +
                    ": origin not finite, beyond 1000 m, or a zero rotation");
  }
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

class Reader {
 public:
  Reader(const UrdfFragmentSource& source)
      : source_(source), where_(messageText(source.urdf)), model_(parse(source.urdf, where_)) {
    for (const auto& [name, value] : source.joints) {
      const auto joint = model_->getJoint(name);
      if (!joint) fail("joint '" + name + "': no such joint");
      if (!std::isfinite(value)) fail("joint '" + name + "': position is not finite");
    }
  }

  UrdfFragment read() {
    const auto flange = link(source_.flange, "flange");
    const auto root = link(source_.root, "root");
    // The flange-to-root path: up from each to their first common ancestor, fixed joints only.
    const Pose X_A_F = rigidFromAncestor(flange, root);
    const Pose X_A_R = rigidFromAncestor(root, flange);
    UrdfFragment out;
    addLink(root, X_A_F.inverse() * X_A_R, out);
    out.X_F_link.emplace(flange->name, Pose::Identity());  // (the root itself, when it is)
    if (out.bodies.empty())
      fail("link '" + root->name + "' and those below it have no collision geometry");
    for (const auto& [name, value] : source_.joints) {
      if (!used_.count(name))
        fail("joint '" + name + "' is not in the fragment below '" + root->name + "'");
    }
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw DataError(where_ + ": " + messageText(problem));
  }

  urdf::LinkConstSharedPtr link(const std::string& name, const char* role) const {
    if (name.empty()) fail(std::string("no ") + role + " link named");
    const auto l = model_->getLink(name);
    if (!l) fail(std::string(role) + " link '" + name + "': no such link");
    return l;
  }

  // The pose of `from` in the first ancestor it shares with `other`; every joint on the way
  // must be fixed.
  Pose rigidFromAncestor(const urdf::LinkConstSharedPtr& from,
                         const urdf::LinkConstSharedPtr& other) const {
    std::set<std::string> above_other;
    for (auto l = other; l; l = l->getParent()) above_other.insert(l->name);
    Pose X = Pose::Identity();
    std::set<std::string> seen;
    for (auto l = from; l && !above_other.count(l->name); l = l->getParent()) {
      if (!seen.insert(l->name).second) fail("link '" + l->name + "' is its own ancestor");
      const auto& joint = l->parent_joint;
      if (!joint)
        fail("links '" + source_.flange + "' and '" + source_.root + "' are not connected");
      if (joint->type != urdf::Joint::FIXED) {
        fail("joint '" + joint->name + "' between flange '" + source_.flange + "' and root '" +
             source_.root + "' moves: the tool must be rigid on the flange");
      }
      X = toPose(joint->parent_to_joint_origin_transform, where_, "joint '" + joint->name + "'") *
          X;
    }
    return X;
  }

  double position(const urdf::Joint& joint) {
    if (joint.mimic && source_.joints.count(joint.name)) {
      fail("joint '" + joint.name + "' mimics '" + joint.mimic->joint_name +
           "': give that joint's position");
    }
    if (joint.mimic) {
      if (!std::isfinite(joint.mimic->multiplier) || !std::isfinite(joint.mimic->offset)) {
        fail("joint '" + joint.name + "': mimic multiplier and offset must be finite");
      }
      const auto master = model_->getJoint(joint.mimic->joint_name);
      if (!master)
        fail("joint '" + joint.name + "' mimics '" + joint.mimic->joint_name + "', no such joint");
      const auto given = source_.joints.find(master->name);
      const double q = given == source_.joints.end() ? 0.0 : given->second;
      if (given != source_.joints.end()) used_.insert(master->name);
      return joint.mimic->multiplier * q + joint.mimic->offset;
    }
    const auto given = source_.joints.find(joint.name);
    if (given == source_.joints.end()) return 0.0;
    used_.insert(joint.name);
    return given->second;
  }

  Pose motion(const urdf::Joint& joint) {
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    Pose M = Pose::Identity();
    switch (joint.type) {
      case urdf::Joint::FIXED:
        if (source_.joints.count(joint.name))
          fail("joint '" + joint.name + "' is fixed: it has no position");
        return M;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC: {
        const double q = position(joint);
        if (!std::isfinite(q) || std::abs(q) > kMaxExtent) {
          fail("joint '" + joint.name + "': position not finite or beyond 1000");
        }
        if (joint.type != urdf::Joint::CONTINUOUS && joint.limits &&
            (q < joint.limits->lower - 1e-12 || q > joint.limits->upper + 1e-12)) {
          fail("joint '" + joint.name + "': position " + std::to_string(q) +
               " outside its limits [" + std::to_string(joint.limits->lower) + ", " +
               std::to_string(joint.limits->upper) + "]");
        }
        if (!(axis.norm() > 0.0)) fail("joint '" + joint.name + "': zero axis");
        if (joint.type == urdf::Joint::PRISMATIC) {
          M.translation() = q * axis.normalized();
        } else {
          M.linear() = Eigen::AngleAxisd(q, axis.normalized()).toRotationMatrix();
        }
        return M;
      }
      default:
        fail("joint '" + joint.name + "': a planar or floating joint is not supported in a tool");
    }
  }

  std::string meshPath(const std::string& name, const std::string& link) const {
    const fs::path dir = fs::path(source_.urdf).parent_path();
    const std::string package = "package://", file = "file://";
    if (name.rfind(package, 0) == 0) {
      const fs::path base =
          (source_.package_directory.empty() ? dir : fs::path(source_.package_directory))
              .lexically_normal();
      const fs::path path = (base / name.substr(package.size())).lexically_normal();
      // package://P/R names a file of package P: never outside the packages' directory.
      const fs::path back = path.lexically_relative(base);
      if (back.empty() || *back.begin() == "..") {
        fail("link '" + link + "': mesh '" + name + "' leaves the package directory");
      }
      return path.string();
    }
    if (name.rfind(file, 0) == 0) return name.substr(file.size());
    if (name.find("://") != std::string::npos)
      fail("link '" + link + "': mesh '" + name + "': unknown URI scheme");
    return fs::path(name).is_absolute() ? name : (dir / name).string();
  }

  // A size of a primitive: positive and at most kMaxExtent, as in the YAML files.
  double size(double v, const std::string& link, const char* what) const {
    if (!(v > 0.0) || !(v <= kMaxExtent)) {
      fail("link '" + link + "': " + what + " must be positive and at most 1000 m");
    }
    return v;
  }

  Shape shape(const urdf::Geometry& g, const std::string& link) {
    switch (g.type) {
      case urdf::Geometry::SPHERE:
        return Shape::sphere(
            size(static_cast<const urdf::Sphere&>(g).radius, link, "sphere radius"));
      case urdf::Geometry::BOX: {
        const auto& d = static_cast<const urdf::Box&>(g).dim;
        return Shape::box(size(d.x, link, "box size"), size(d.y, link, "box size"),
                          size(d.z, link, "box size"));
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        return Shape::cylinder(size(c.radius, link, "cylinder radius"),
                               size(c.length, link, "cylinder length"));
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        const std::string path = meshPath(m.filename, link);
        const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
        const std::string key = path + "|" + std::to_string(scale.x()) + "," +
                                std::to_string(scale.y()) + "," + std::to_string(scale.z());
        auto& mesh = meshes_[key];
        if (!mesh) {
          try {
            mesh = loadTriangleMesh(path, scale);
          } catch (const DataError& e) {
            fail("link '" + link + "': mesh " + e.what());
          }
        }
        return Shape::triangles(mesh);
      }
    }
    fail("link '" + link + "': unknown geometry");
  }

  void addLink(const urdf::LinkConstSharedPtr& l, const Pose& X_F_L, UrdfFragment& out) {
    if (out.X_F_link.count(l->name)) fail("link '" + l->name + "' is reached twice (a cycle)");
    out.X_F_link[l->name] = X_F_L;
    int count = 0;
    for (const auto& c : l->collision_array) {
      if (!c || !c->geometry) continue;
      Body body;
      body.name = count == 0 ? l->name : l->name + "/" + std::to_string(count + 1);
      body.link = 6;
      body.shape = shape(*c->geometry, l->name);
      body.X_LS = X_F_L * toPose(c->origin, where_, "link '" + l->name + "' collision");
      out.bodies.push_back(std::move(body));
      ++count;
    }
    for (const auto& child : l->child_links) {
      const auto& joint = child->parent_joint;
      addLink(child,
              X_F_L *
                  toPose(joint->parent_to_joint_origin_transform, where_,
                         "joint '" + joint->name + "'") *
                  motion(*joint),
              out);
    }
  }

  const UrdfFragmentSource& source_;
  std::string where_;
  urdf::ModelInterfaceSharedPtr model_;
  std::set<std::string> used_;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes_;
};

}  // namespace

UrdfFragment readUrdfFragment(const UrdfFragmentSource& source) { return Reader(source).read(); }

}  // namespace multigoal::collision
