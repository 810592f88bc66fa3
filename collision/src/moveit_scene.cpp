// MoveIt's .scene text format, as PlanningScene::saveGeometryToStream writes it:
//   scene name
//   * object id
//   x y z                 object pose (older files omit these two lines)
//   qx qy qz qw
//   shape count
//   then per shape: type, dimensions, x y z, qx qy qz qw, r g b a
//   subframe count (newer files), then per subframe: name, x y z, qx qy qz qw
//   ...
//   .
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "multigoal/collision/scene.h"
#include "multigoal/core/data_paths.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/kinematics/pose.h"

namespace multigoal::collision {
namespace {

class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path) {
    requireRegularFile(path);  // before the open, which blocks on a FIFO
    in_.open(path);
    if (!in_) throw DataError(path + ": cannot open file");
  }

  // The next non-empty line, split into words; fails at the end of the file.
  std::vector<std::string> words(const std::string& expected) {
    if (!pending_.empty()) return std::exchange(pending_, {});
    std::string line;
    while (std::getline(in_, line)) {
      ++line_number_;
      std::istringstream s(line);
      std::vector<std::string> out;
      for (std::string w; s >> w;) out.push_back(w);
      if (!out.empty()) return out;
    }
    fail("unexpected end of file, expected " + expected);
  }

  std::vector<double> numbers(std::size_t count, const std::string& what) {
    const auto w = words(what);
    return toNumbers(w, count, what);
  }

  std::vector<double> toNumbers(const std::vector<std::string>& w, std::size_t count,
                                const std::string& what) {
    if (w.size() != count) {
      fail("expected " + std::to_string(count) + " numbers (" + what + "), got " +
           std::to_string(w.size()));
    }
    std::vector<double> v;
    for (const auto& word : w) {
      const auto d = parseDouble(word);
      if (!d || !std::isfinite(*d)) fail("'" + word + "' is not a finite number (" + what + ")");
      v.push_back(*d);
    }
    return v;
  }

  long count(const std::vector<std::string>& w, const std::string& what) {
    const auto n = w.size() == 1 ? parseInteger(w[0]) : std::nullopt;
    if (!n || *n < 0) fail("expected a count (" + what + ")");
    return static_cast<long>(*n);
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw DataError(path_ + ":" + std::to_string(line_number_) + ": " + context_ + message);
  }

  void setContext(const std::string& context) { context_ = context; }

  /// \brief Makes the next words() return `w` again.
  void unread(std::vector<std::string> w) { pending_ = std::move(w); }

 private:
  std::string path_;
  std::ifstream in_;
  int line_number_ = 0;
  std::string context_;
  std::vector<std::string> pending_;
};

// A position as read, refused beyond 1000 m on its own line.
std::vector<double> position(LineReader& r, std::vector<double> xyz) {
  for (double c : xyz) {
    if (!(std::abs(c) <= kMaxExtent)) r.fail("coordinates beyond 1000 m");
  }
  return xyz;
}

Pose poseFrom(LineReader& r, const std::vector<double>& xyz, const std::vector<double>& xyzw) {
  // Scaled by a power of two before the norm, so that no norm overflows (as readPose).
  const double scale = std::max(std::max(std::abs(xyzw[0]), std::abs(xyzw[1])),
                                std::max(std::abs(xyzw[2]), std::abs(xyzw[3])));
  if (!(scale > 0.0)) r.fail("zero quaternion");
  const Eigen::VectorXd u =
      kinematics::powerOfTwoScaled(Eigen::Vector4d(xyzw[0], xyzw[1], xyzw[2], xyzw[3]));
  Eigen::Quaterniond q(u[3], u[0], u[1], u[2]);  // file order: x y z w
  Pose pose = Pose::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  return pose;
}

Shape readShape(LineReader& r, const std::string& type) {
  if (type == "box") {
    const auto d = r.numbers(3, "box sizes");
    if (!(d[0] > 0 && d[1] > 0 && d[2] > 0)) r.fail("box sizes must be positive");
    if (!(std::max({d[0], d[1], d[2]}) <= kMaxExtent)) r.fail("box sizes beyond 1000 m");
    return Shape::box(d[0], d[1], d[2]);
  }
  if (type == "sphere") {
    const auto d = r.numbers(1, "sphere radius");
    if (!(d[0] > 0)) r.fail("sphere radius must be positive");
    if (!(d[0] <= kMaxExtent)) r.fail("sphere radius beyond 1000 m");
    return Shape::sphere(d[0]);
  }
  if (type == "cylinder" || type == "cone") {
    const auto d = r.numbers(2, type + " radius and length");
    if (!(d[0] > 0 && d[1] > 0)) r.fail(type + " radius and length must be positive");
    if (!(std::max(d[0], d[1]) <= kMaxExtent)) r.fail(type + " radius or length beyond 1000 m");
    Shape s = Shape::cylinder(d[0], d[1]);
    if (type == "cone") s.type = Shape::Type::kCone;
    return s;
  }
  if (type == "mesh") r.fail("mesh shapes are not supported; use primitives");
  r.fail("unknown shape type '" + type + "' (known: box, sphere, cylinder, cone)");
}

}  // namespace

Scene loadMoveItScene(const std::string& path) {
  LineReader r(path);
  Scene scene;
  std::vector<std::string> w = r.words("the scene name");
  scene.name = w[0];
  for (std::size_t i = 1; i < w.size(); ++i) scene.name += " " + w[i];
  while (true) {
    w = r.words("'* object' or '.'");
    if (w.size() == 1 && w[0] == ".") break;
    if (w[0] != "*" || w.size() < 2) r.fail("expected '* object id' or '.'");
    std::string id = w[1];
    for (std::size_t i = 2; i < w.size(); ++i) id += " " + w[i];
    r.setContext("object '" + id + "': ");
    if (scene.find(id) >= 0) r.fail("duplicate id");

    // Object pose (newer files) or directly the shape count (older files).
    Pose X_WO = Pose::Identity();
    w = r.words("the object pose or shape count");
    if (w.size() == 3) {
      const auto xyz = position(r, r.toNumbers(w, 3, "object position"));
      const auto xyzw = r.numbers(4, "object orientation x y z w");
      X_WO = poseFrom(r, xyz, xyzw);
      w = r.words("the shape count");
    }
    const long shapes = r.count(w, "number of shapes");
    if (shapes == 0) r.fail("an object needs at least one shape");
    for (long s = 0; s < shapes; ++s) {
      const auto type_words = r.words("a shape type");
      if (type_words.size() != 1) r.fail("expected a shape type");
      SceneObject object;
      object.id = s == 0 ? id : id + "/" + std::to_string(s);
      object.moveit_id = id;
      object.shape = readShape(r, type_words[0]);
      const auto xyz = position(r, r.numbers(3, "shape position"));
      const auto xyzw = r.numbers(4, "shape orientation x y z w");
      object.X_WS = X_WO * poseFrom(r, xyz, xyzw);
      r.numbers(4, "colour r g b a");
      scene.objects.push_back(object);
    }
    // Subframes (newer files): a count, then a name and a pose per subframe. Older files go
    // straight on to the next object or the end.
    w = r.words("'* object', '.' or a subframe count");
    if (w.size() == 1 && w[0] != ".") {
      const long subframes = r.count(w, "number of subframes");
      for (long k = 0; k < subframes; ++k) {
        r.words("a subframe name");
        r.numbers(3, "subframe position");
        r.numbers(4, "subframe orientation");
      }
    } else {
      r.unread(std::move(w));
    }
    r.setContext("");
  }
  return scene;
}

}  // namespace multigoal::collision
