#include <sstream>

#include "multigoal/core/atomic_file.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/tasks/task.h"

namespace multigoal::tasks {
namespace {

std::string list(std::initializer_list<double> values) {
  std::string out = "[";
  bool first = true;
  for (double v : values) {
    out += (first ? "" : ", ") + formatDouble(v);
    first = false;
  }
  return out + "]";
}

std::string poseFields(const Pose& pose) {
  Eigen::Quaterniond q(pose.linear());
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  const Eigen::Vector3d p = pose.translation();
  return "position: " + list({quantise(p.x()), quantise(p.y()), quantise(p.z())}) +
         ", orientation: " +
         list({quantise(q.w()), quantise(q.x()), quantise(q.y()), quantise(q.z())});
}

std::string shapeFields(const collision::Shape& s) {
  using T = collision::Shape::Type;
  switch (s.type) {
    case T::kBox:
      return "shape: box, size: " + list({s.size.x(), s.size.y(), s.size.z()});
    case T::kSphere:
      return "shape: sphere, radius: " + formatDouble(s.radius);
    case T::kCylinder:
    case T::kCapsule:
    case T::kCone:
      return std::string("shape: ") + collision::toString(s.type) +
             ", radius: " + formatDouble(s.radius) + ", length: " + formatDouble(s.length);
  }
  return "";
}

}  // namespace

std::string formatTask(const Task& t) {
  std::ostringstream out;
  out << "# multigoal task file. Goal configurations are computed from the goal poses with the\n"
      << "# analytic IK (goalsets::computeGoalConfigurations), never stored.\n";
  out << "name: " << t.name << "\nrobot: " << t.robot << "\ntool: " << t.tool
      << "\nprofile: " << t.profile << "\n";
  if (!t.generator.empty()) out << "generator: \"" << t.generator << "\"\n";
  out << "scenes:\n";
  for (const auto& scene : t.scenes) {
    out << "  - name: " << scene.name << "\n    objects:\n";
    for (const auto& o : scene.objects) {
      out << "      - {id: " << o.id << ", " << shapeFields(o.shape) << ", " << poseFields(o.X_WS)
          << "}\n";
    }
  }
  out << "queries:\n";
  for (const auto& q : t.queries) {
    out << "  - id: \"" << q.id << "\"\n    scene: " << q.scene << "\n    start: "
        << list({q.start[0], q.start[1], q.start[2], q.start[3], q.start[4], q.start[5]})
        << "\n    goal:\n      poses:\n";
    for (const auto& gp : q.goal_poses) {
      out << "        - {" << poseFields(gp.X_WT);
      if (gp.branch >= 0) out << ", branch: " << gp.branch;
      out << "}\n";
    }
    if (q.has_region) {
      const auto& a = q.region.free_axis_W;
      out << "      region: {" << poseFields(q.region.nominal)
          << ", free_axis: " << list({quantise(a.x()), quantise(a.y()), quantise(a.z())}) << "}\n";
    }
    if (!q.allowed_contacts.empty()) {
      out << "    allowed_contacts:\n";
      for (const auto& [body, object] : q.allowed_contacts) {
        out << "      - [" << body << ", " << object << "]\n";
      }
    }
  }
  return out.str();
}

void writeTask(const Task& t, const std::string& path) {
  AtomicFile file(path);
  file.stream() << formatTask(t);
  file.commit();
}

}  // namespace multigoal::tasks
