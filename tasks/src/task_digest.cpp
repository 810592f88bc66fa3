#include "multigoal/tasks/task_digest.h"

#include <openssl/evp.h>

#include <array>
#include <cstdio>
#include <stdexcept>

namespace multigoal::tasks {
namespace {

// Writes values one to a line: "key value..." with exact numbers and length-prefixed strings,
// so that no value can run into the next.
class Canonical {
 public:
  Canonical& key(const char* k) {
    text_ += '\n';
    text_ += k;
    return *this;
  }
  Canonical& number(double v) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, " %a", v);
    text_ += buffer;
    return *this;
  }
  Canonical& integer(long long v) {
    text_ += ' ' + std::to_string(v);
    return *this;
  }
  Canonical& text(const std::string& s) {
    text_ += ' ' + std::to_string(s.size()) + ':' + s;
    return *this;
  }
  template <typename Vector>
  Canonical& vector(const Vector& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) number(v[i]);
    return *this;
  }
  Canonical& pose(const kinematics::Pose& X) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) number(X.matrix()(r, c));
    }
    return *this;
  }
  Canonical& shape(const collision::Shape& s) {
    integer(static_cast<int>(s.type)).vector(s.size).number(s.radius).number(s.length);
    if (s.mesh) {
      // Every vertex and triangle: a task is bound to its meshes' content, not their names.
      integer(static_cast<long long>(s.mesh->vertices.size()));
      for (const auto& v : s.mesh->vertices) vector(v);
      integer(static_cast<long long>(s.mesh->triangles.size()));
      for (const auto& t : s.mesh->triangles) integer(t[0]).integer(t[1]).integer(t[2]);
    }
    return *this;
  }
  Canonical& pairs(const std::vector<std::pair<std::string, std::string>>& pairs) {
    integer(static_cast<long long>(pairs.size()));
    for (const auto& [a, b] : pairs) text(a).text(b);
    return *this;
  }
  const std::string& str() const { return text_; }

 private:
  std::string text_ = "multigoal task 1";
};

}  // namespace

std::string taskCanonicalText(const Task& task, const TaskContext& context) {
  Canonical c;
  const kinematics::UrModel& m = context.model;
  c.key("dh")
      .number(m.dh.d1)
      .number(m.dh.a2)
      .number(m.dh.a3)
      .number(m.dh.d4)
      .number(m.dh.d5)
      .number(m.dh.d6);
  c.key("hardware").vector(m.lower_limit).vector(m.upper_limit);
  c.key("velocity").vector(m.max_velocity);
  c.key("acceleration").vector(m.max_acceleration);
  c.key("profile").vector(context.limits.lower).vector(context.limits.upper);
  c.key("bodies").integer(static_cast<long long>(context.geometry.bodies.size()));
  for (const auto& b : context.geometry.bodies) {
    c.key("body").text(b.name).integer(b.link).shape(b.shape).pose(b.X_LS);
  }
  c.key("allowed_pairs").pairs(context.geometry.allowed_pairs);
  c.key("tool")
      .pose(context.tool.X_FT)
      .vector(context.tool.approach_axis_T)
      .number(context.tool.approach_distance);
  c.key("scenes").integer(static_cast<long long>(task.scenes.size()));
  for (const auto& scene : task.scenes) {
    c.key("scene").integer(static_cast<long long>(scene.objects.size()));
    for (const auto& o : scene.objects) c.key("object").text(o.id).shape(o.shape).pose(o.X_WS);
  }
  c.key("queries").integer(static_cast<long long>(task.queries.size()));
  for (const auto& q : task.queries) {
    c.key("query").text(q.id).integer(q.scene).vector(q.start);
    c.key("goal_poses").integer(static_cast<long long>(q.goal_poses.size()));
    for (const auto& g : q.goal_poses) c.key("goal_pose").pose(g.X_WT).integer(g.branch);
    c.key("region").integer(q.has_region ? 1 : 0);
    if (q.has_region) c.pose(q.region.nominal).vector(q.region.free_axis_W);
    c.key("allowed_contacts").pairs(q.allowed_contacts);
  }
  return c.str() + '\n';
}

std::string taskDigest(const Task& task, const TaskContext& context) {
  const std::string text = taskCanonicalText(task, context);
  std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
  unsigned int size = 0;
  if (EVP_Digest(text.data(), text.size(), md.data(), &size, EVP_sha256(), nullptr) != 1 ||
      size < 8) {
    throw std::runtime_error("SHA-256 failed (OpenSSL)");
  }
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < 8; ++i) {
    out += kHex[md[i] >> 4];
    out += kHex[md[i] & 15];
  }
  return out;
}

}  // namespace multigoal::tasks
