#include <algorithm>
#include <cctype>
#include <sstream>

#include "multigoal/core/atomic_file.h"
#include "multigoal/core/errors.h"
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
    case T::kMesh:
      throw InvalidArgument("task writer: a scene object is a mesh (scenes hold primitives)");
  }
  return "";
}

// A string as a YAML double-quoted scalar: backslash, quote and control characters escaped,
// so that no text (an object id from an imported scene, a file name) can end the string and
// become structure.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      static const char* const kHex = "0123456789abcdef";
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// A string as a plain scalar where YAML reads it back as the same string (letters, digits and
// _ . / - only, beginning with a letter, _, . or /, not a word YAML gives a meaning), else
// quoted: the generated tasks keep their plain names, anything else cannot inject.
std::string scalar(const std::string& text) {
  static const char* const kWords[] = {"true", "false", "yes", "no", "on", "off", "null", "y", "n"};
  bool plain = !text.empty() && (std::isalpha(static_cast<unsigned char>(text[0])) ||
                                 text[0] == '_' || text[0] == '.' || text[0] == '/');
  for (const char c : text) {
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' ||
                      c == '/' || c == '-');
  }
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* word : kWords) plain = plain && lower != word;
  return plain ? text : quoted(text);
}

}  // namespace

std::string formatTask(const Task& t) {
  std::ostringstream out;
  out << "# multigoal task file. Goal configurations are computed from the goal poses with the\n"
      << "# analytic IK (goalsets::computeGoalConfigurations), never stored.\n";
  out << "name: " << scalar(t.name) << "\nrobot: " << scalar(t.robot)
      << "\ntool: " << scalar(t.tool) << "\nprofile: " << scalar(t.profile) << "\n";
  if (!t.generator.empty()) out << "generator: " << quoted(t.generator) << "\n";
  out << "scenes:\n";
  for (const auto& scene : t.scenes) {
    // An empty list written out: "objects:" alone would read back as null.
    out << "  - name: " << scalar(scene.name)
        << "\n    objects:" << (scene.objects.empty() ? " []" : "") << "\n";
    for (const auto& o : scene.objects) {
      out << "      - {id: " << scalar(o.id) << ", " << shapeFields(o.shape) << ", "
          << poseFields(o.X_WS) << "}\n";
    }
  }
  out << "queries:\n";
  for (const auto& q : t.queries) {
    out << "  - id: " << quoted(q.id) << "\n    scene: " << q.scene << "\n    start: "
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
        out << "      - [" << scalar(body) << ", " << scalar(object) << "]\n";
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
