#include "multigoal/collision/sphere_checker.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "multigoal/collision/distance_field.h"
#include "multigoal/collision/sphere_cover.h"
#include "multigoal/core/errors.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "sphere_model.h"

namespace multigoal::collision {
namespace detail {

// The double-precision data of the scalar route, beside the kernel's floats.
struct ScalarModel {
  kinematics::UrModel robot;
  Scene scene;
  std::vector<int> ball_body = {};
  std::vector<Eigen::Vector3d> ball_centre = {};  // link frame
  std::vector<double> ball_radius = {};
  std::vector<SceneObject> objects = {};  // the scene's, then the static bodies'
  std::vector<int> static_body = {};      // per object: the static body it is, or -1
  std::vector<Eigen::Vector3d> capsule_from = {}, capsule_to = {};  // link frame
  std::vector<double> capsule_radius = {};
  std::size_t ballsOf(int body) const {
    return static_cast<std::size_t>(std::count(ball_body.begin(), ball_body.end(), body));
  }
};

}  // namespace detail

namespace {

constexpr std::size_t kAlign = 64;  // bytes: the widest vector

// A bounding ball of balls: centre of their box, radius reaching the farthest.
Ball enclose(const std::vector<Ball>& balls, std::size_t first, std::size_t count) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t i = first; i < first + count; ++i) {
    lo = lo.cwiseMin(balls[i].centre - Eigen::Vector3d::Constant(balls[i].radius));
    hi = hi.cwiseMax(balls[i].centre + Eigen::Vector3d::Constant(balls[i].radius));
  }
  Ball out{0.5 * (lo + hi), 0.0};
  for (std::size_t i = first; i < first + count; ++i) {
    out.radius = std::max(out.radius, (balls[i].centre - out.centre).norm() + balls[i].radius);
  }
  return out;
}

void push3(std::vector<float>& v, const Eigen::Vector3d& p) {
  for (int k = 0; k < 3; ++k) v.push_back(static_cast<float>(p[k]));
}

// Grows a float value so that the rounded number is no smaller than the exact one.
float up(double x) {
  return std::nextafter(static_cast<float>(x), std::numeric_limits<float>::infinity());
}

float* aligned(std::vector<float>& buffer, std::size_t floats) {
  buffer.resize(floats + kAlign / sizeof(float));
  auto address = reinterpret_cast<std::uintptr_t>(buffer.data());
  address = (address + kAlign - 1) / kAlign * kAlign;
  return reinterpret_cast<float*>(address);
}

// The sphere model of a robot in a scene: the kernel's floats and the scalar route's doubles,
// built once, a piece at a time; the checker only stores what this returns.
struct Built {
  detail::SphereModel kernel;
  detail::ScalarModel scalar;
};

// The DH constants of the kernel's single-precision forward kinematics.
void addJoints(const kinematics::UrModel& model, detail::SphereModel& m) {
  for (int i = 0; i < kinematics::kNumJoints; ++i) {
    m.d[i] = static_cast<float>(model.d(i + 1));
    m.a[i] = static_cast<float>(model.a(i + 1));
    const double alpha = kinematics::UrModel::alpha(i + 1);
    m.alpha_sign[i] = alpha > 1e-9 ? 1 : (alpha < -1e-9 ? -1 : 0);
  }
}

// Body `b`: its covering balls grown by padding and margin (each with the inner ball that lies
// inside its padded body), clustered for culling, and its capsule when it is one.
void addBody(const Body& body, std::size_t b, double padding, const SphereCheckerOptions& options,
             Built& built) {
  detail::SphereModel& m = built.kernel;
  detail::ScalarModel& scalar = built.scalar;
  const double grow = padding + options.margin;
  // A body that never moves (the base) is tested as the exact shape it is, like the scene.
  std::vector<Ball> balls;
  if (body.link > 0) {
    const bool mesh = body.shape.type == Shape::Type::kMesh;
    balls = coverShape(body.shape, mesh ? options.mesh_protrusion : options.protrusion,
                       options.capsule_protrusion);
  }
  std::vector<double> inner;  // radius of the ball about each centre inside the padded body
  for (Ball& ball : balls) {
    // A mesh's cover is its geometry here: a ball that touches is a contact, without asking
    // FCL, whose mesh tests take milliseconds. The planner so keeps a mesh up to `protrusion`
    // farther from objects than it must; the referee checks the mesh itself.
    inner.push_back(
        body.shape.type == Shape::Type::kMesh
            ? ball.radius + grow
            : std::max(0.0, -signedDistance(body.shape, ball.centre) + padding - options.margin));
    ball.centre = body.X_LS * ball.centre;
    ball.radius += grow;
    scalar.ball_body.push_back(static_cast<int>(b));
    scalar.ball_centre.push_back(ball.centre);
    scalar.ball_radius.push_back(ball.radius);
  }
  m.body_link.push_back(body.link);
  const Ball all = balls.empty() ? Ball{} : enclose(balls, 0, balls.size());
  push3(m.body_centre, all.centre);
  m.body_radius.push_back(up(all.radius));
  m.body_first_cluster.push_back(static_cast<int>(m.clusters()));
  const auto per = static_cast<std::size_t>(options.cluster);
  int clusters = 0;
  for (std::size_t first = 0; first < balls.size(); first += per, ++clusters) {
    const std::size_t count = std::min(per, balls.size() - first);
    const Ball c = enclose(balls, first, count);
    push3(m.cluster_centre, c.centre);
    m.cluster_radius.push_back(up(c.radius));
    m.cluster_first_ball.push_back(static_cast<int>(m.balls()));
    m.cluster_balls.push_back(static_cast<int>(count));
    for (std::size_t i = first; i < first + count; ++i) {
      push3(m.ball_centre, balls[i].centre);
      m.ball_radius.push_back(up(balls[i].radius));
      m.ball_inner_radius.push_back(static_cast<float>(inner[i]));
    }
  }
  m.body_clusters.push_back(clusters);
  if (body.shape.type == Shape::Type::kCapsule && body.shape.length > 0.0) {
    m.body_capsule.push_back(static_cast<int>(m.capsule_radius.size()));
    const Eigen::Vector3d half(0.0, 0.0, 0.5 * body.shape.length);
    push3(m.capsule_from, body.X_LS * (-half));
    push3(m.capsule_to, body.X_LS * half);
    scalar.capsule_from.push_back(body.X_LS * (-half));
    scalar.capsule_to.push_back(body.X_LS * half);
    scalar.capsule_radius.push_back(body.shape.radius + grow);
    m.capsule_radius.push_back(up(body.shape.radius + grow));
    m.capsule_inner_radius.push_back(
        static_cast<float>(body.shape.radius + padding - options.margin));
    m.capsule_inverse_length_sq.push_back(
        static_cast<float>(1.0 / (body.shape.length * body.shape.length)));
  } else {
    m.body_capsule.push_back(-1);
  }
}

// Pairs of moving bodies test balls against balls; a moving body against a static one tests
// its balls against the static body's shape, which joins the scene's objects (addStatic).
void addSelfPairs(const RobotGeometry& geometry, const std::vector<std::pair<int, int>>& self_pairs,
                  Built& built) {
  detail::SphereModel& m = built.kernel;
  for (const auto& [i, j] : self_pairs) {
    const int li = geometry.bodies[static_cast<std::size_t>(i)].link;
    const int lj = geometry.bodies[static_cast<std::size_t>(j)].link;
    if (li > 0 && lj > 0) {
      // The capsule keeps its shape; of two capsules, the one with more balls.
      const auto bi = static_cast<std::size_t>(i), bj = static_cast<std::size_t>(j);
      const bool i_capsule = m.body_capsule[bi] >= 0, j_capsule = m.body_capsule[bj] >= 0;
      bool swap = i_capsule && !j_capsule;
      if (i_capsule && j_capsule) swap = built.scalar.ballsOf(i) > built.scalar.ballsOf(j);
      m.pair_a.push_back(swap ? j : i);
      m.pair_b.push_back(swap ? i : j);
    }
  }
}

// The objects the balls are tested against: the scene's, then the static bodies'.
void addStatic(const RobotGeometry& geometry, const Scene& scene, Built& built) {
  built.scalar.objects = scene.objects;
  built.scalar.static_body.assign(scene.objects.size(), -1);
  for (std::size_t b = 0; b < geometry.bodies.size(); ++b) {
    if (geometry.bodies[b].link != 0) continue;
    built.scalar.objects.push_back(
        {geometry.bodies[b].name, geometry.bodies[b].shape, geometry.bodies[b].X_LS});
    built.scalar.static_body.push_back(static_cast<int>(b));
  }
}

// One object in the kernel's form: its type, frame, half sizes and radius, and the
// world-aligned box that culls it.
void addObject(const SceneObject& object, detail::SphereModel& m) {
  const Shape& s = object.shape;
  const Eigen::Matrix3d R = object.X_WS.linear();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  double radius = 0.0;
  int type = detail::kBoxObject;
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();  // half size of the world-aligned box
  switch (s.type) {
    case Shape::Type::kBox:
      half = 0.5 * s.size;
      extent = R.cwiseAbs() * half;
      break;
    case Shape::Type::kSphere:
      type = detail::kSphereObject;
      radius = s.radius;
      extent.setConstant(radius);
      break;
    case Shape::Type::kCapsule:
      type = detail::kCapsuleObject;
      half.z() = 0.5 * s.length;
      radius = s.radius;
      extent = R.col(2).cwiseAbs() * half.z() + Eigen::Vector3d::Constant(radius);
      break;
    case Shape::Type::kCylinder:
    case Shape::Type::kCone:  // tested as the cylinder that holds it
      type = detail::kCylinderObject;
      half.z() = 0.5 * s.length;
      radius = s.radius;
      extent = R.col(2).cwiseAbs() * half.z() + Eigen::Vector3d::Constant(radius);
      break;
    case Shape::Type::kMesh:
      throw InvalidArgument("sphere checker: scene object '" + object.id +
                            "' is a mesh (scenes hold primitives)");
  }
  m.object_type.push_back(type);
  push3(m.object_centre, object.X_WS.translation());
  for (int k = 0; k < 3; ++k) push3(m.object_axes, R.col(k));
  for (int k = 0; k < 3; ++k) m.object_half.push_back(up(half[k]));
  m.object_radius.push_back(up(radius));
  // Grown by a millimetre: the box only culls, rounding must never drop a pair.
  push3(m.object_min, object.X_WS.translation() - extent - Eigen::Vector3d::Constant(1e-3));
  push3(m.object_max, object.X_WS.translation() + extent + Eigen::Vector3d::Constant(1e-3));
}

// Which body and object pairs are skipped: a scene object the caller allows the body to touch,
// a static body the body is not checked against.
void addAllowed(const Scene& scene, const std::vector<std::pair<int, int>>& self_pairs,
                const std::vector<char>& allowed_contact, Built& built) {
  detail::SphereModel& m = built.kernel;
  const std::size_t n = m.objects();
  m.allowed.assign(m.bodies() * n, 0);
  for (std::size_t b = 0; b < m.bodies(); ++b) {
    for (std::size_t o = 0; o < n; ++o) {
      const int sb = built.scalar.static_body[o];
      bool skip;
      if (sb < 0) {
        skip = allowed_contact[b * scene.objects.size() + o] != 0;
      } else {
        skip = std::find(self_pairs.begin(), self_pairs.end(),
                         std::make_pair(std::min(static_cast<int>(b), sb),
                                        std::max(static_cast<int>(b), sb))) == self_pairs.end();
      }
      m.allowed[b * n + o] = skip ? 1 : 0;
    }
  }
}

Built buildModels(const kinematics::UrModel& model, const RobotGeometry& geometry,
                  const Scene& scene, const std::vector<std::pair<int, int>>& self_pairs,
                  const std::vector<char>& allowed_contact, double padding,
                  const SphereCheckerOptions& options) {
  if (!(options.margin >= 0.0) || !(padding >= 0.0) || options.cluster < 1) {
    throw InvalidArgument("sphere checker: margin and padding must be >= 0, cluster >= 1");
  }
  if (geometry.bodies.size() > static_cast<std::size_t>(detail::kMaxBodies)) {
    throw InvalidArgument("sphere checker: more than " + std::to_string(detail::kMaxBodies) +
                          " bodies");
  }
  if (allowed_contact.size() != geometry.bodies.size() * scene.objects.size()) {
    throw InvalidArgument("sphere checker: allowed-contact table has the wrong size");
  }
  Built built{detail::SphereModel{}, detail::ScalarModel{model, scene}};
  addJoints(model, built.kernel);
  for (std::size_t b = 0; b < geometry.bodies.size(); ++b) {
    addBody(geometry.bodies[b], b, padding, options, built);
  }
  addStatic(geometry, scene, built);
  addSelfPairs(geometry, self_pairs, built);
  for (const SceneObject& object : built.scalar.objects) addObject(object, built.kernel);
  addAllowed(scene, self_pairs, allowed_contact, built);
  return built;
}

}  // namespace

SphereChecker::SphereChecker(const kinematics::UrModel& model, const RobotGeometry& geometry,
                             const Scene& scene, const std::vector<std::pair<int, int>>& self_pairs,
                             const std::vector<char>& allowed_contact, double padding,
                             const SphereCheckerOptions& options) {
  Built built = buildModels(model, geometry, scene, self_pairs, allowed_contact, padding, options);
  model_ = std::make_unique<detail::SphereModel>(std::move(built.kernel));
  scalar_ = std::make_unique<detail::ScalarModel>(std::move(built.scalar));
}

SphereChecker::~SphereChecker() = default;

SphereChecker::SphereChecker(const SphereChecker& other)
    : model_(std::make_unique<detail::SphereModel>(*other.model_)),
      scalar_(std::make_unique<detail::ScalarModel>(*other.scalar_)) {}

std::int64_t SphereChecker::run(const Configuration* qs, std::size_t n, bool stop_at_contact,
                                Verdict* verdicts) const {
  const std::size_t lanes = detail::kernelLanes();
  const std::size_t padded = (n + lanes - 1) / lanes * lanes;
  float* q = aligned(soa_, 6 * padded);
  for (std::size_t i = 0; i < padded; ++i) {
    const Configuration& c = qs[std::min(i, n - 1)];  // pad with the last configuration
    for (std::size_t j = 0; j < 6; ++j) {
      q[j * padded + i] = static_cast<float>(c[static_cast<Eigen::Index>(j)]);
    }
  }
  float* scratch = aligned(scratch_, model_->scratchFloats(lanes));
  static_assert(sizeof(Verdict) == 1 &&
                static_cast<int>(Verdict::kContact) == static_cast<int>(detail::kContactVerdict));
  return detail::checkConfigurations(*model_, q, n, padded, stop_at_contact,
                                     reinterpret_cast<unsigned char*>(verdicts), scratch);
}

std::vector<Eigen::Vector3f> SphereChecker::ballCentres(const Configuration& q) const {
  const std::size_t lanes = detail::kernelLanes();
  float* scratch = aligned(scratch_, model_->scratchFloats(lanes));
  float qf[6];
  for (int j = 0; j < 6; ++j) qf[j] = static_cast<float>(q[j]);
  std::vector<float> flat(3 * model_->balls());
  detail::placeBalls(*model_, qf, flat.data(), scratch);
  std::vector<Eigen::Vector3f> out(model_->balls());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = Eigen::Vector3f(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  }
  return out;
}

std::vector<int> SphereChecker::ballBodies() const { return scalar_->ball_body; }

std::vector<Eigen::Vector3d> SphereChecker::ballCentresDouble(const Configuration& q) const {
  const kinematics::LinkFrames frames = kinematics::forwardKinematics(scalar_->robot, q);
  std::vector<Eigen::Vector3d> out(scalar_->ball_centre.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const int link = model_->body_link[static_cast<std::size_t>(scalar_->ball_body[i])];
    out[i] = frames[static_cast<std::size_t>(link)] * scalar_->ball_centre[i];
  }
  return out;
}

SphereChecker::Verdict SphereChecker::classify(const Configuration& q) const {
  Verdict v = Verdict::kFree;
  run(&q, 1, false, &v);
  return v;
}

void SphereChecker::classify(const Configuration* qs, std::size_t n, Verdict* verdicts) const {
  if (n > 0) run(qs, n, false, verdicts);
}

long SphereChecker::firstContact(const Configuration* qs, std::size_t n, Verdict* verdicts) const {
  if (n == 0) return -1;
  return static_cast<long>(run(qs, n, true, verdicts));
}

SphereChecker::Contacts SphereChecker::contacts(const Configuration& q) const {
  const detail::SphereModel& m = *model_;
  const detail::ScalarModel& s = *scalar_;
  const kinematics::LinkFrames frames = kinematics::forwardKinematics(s.robot, q);
  std::vector<Eigen::Vector3d> world(s.ball_centre.size());
  for (std::size_t i = 0; i < world.size(); ++i) {
    world[i] =
        frames[static_cast<std::size_t>(m.body_link[static_cast<std::size_t>(s.ball_body[i])])] *
        s.ball_centre[i];
  }
  Contacts out;
  for (std::size_t p = 0; p < m.pair_a.size(); ++p) {
    bool touch = false;
    const auto b = static_cast<std::size_t>(m.pair_b[p]);
    const int capsule = m.body_capsule[b];
    for (std::size_t i = 0; i < world.size() && !touch; ++i) {
      if (s.ball_body[i] != m.pair_a[p]) continue;
      if (capsule >= 0) {
        // Distance to the capsule's axis segment in its own frame, its radius grown.
        const Pose X_W = frames[static_cast<std::size_t>(m.body_link[b])];
        const auto uc = static_cast<std::size_t>(capsule);
        const Eigen::Vector3d a = X_W * s.capsule_from[uc], u = X_W * s.capsule_to[uc] - a;
        const double t = std::clamp((world[i] - a).dot(u) / u.squaredNorm(), 0.0, 1.0);
        touch = (world[i] - a - t * u).norm() < s.ball_radius[i] + s.capsule_radius[uc];
        continue;
      }
      for (std::size_t j = 0; j < world.size() && !touch; ++j) {
        if (s.ball_body[j] != m.pair_b[p]) continue;
        touch = (world[i] - world[j]).norm() < s.ball_radius[i] + s.ball_radius[j];
      }
    }
    if (touch) out.self.emplace_back(m.pair_a[p], m.pair_b[p]);
  }
  const std::size_t objects = s.objects.size();
  for (std::size_t b = 0; b < m.bodies(); ++b) {
    if (m.body_link[b] == 0) continue;
    for (std::size_t o = 0; o < objects; ++o) {
      if (m.allowed[b * objects + o]) continue;
      const SceneObject& object = s.objects[o];
      Shape shape = object.shape;
      if (shape.type == Shape::Type::kCone) shape.type = Shape::Type::kCylinder;
      const Pose X_SW = object.X_WS.inverse();
      for (std::size_t i = 0; i < world.size(); ++i) {
        if (s.ball_body[i] != static_cast<int>(b)) continue;
        if (signedDistance(shape, X_SW * world[i]) < s.ball_radius[i]) {
          if (s.static_body[o] < 0) {
            out.scene.emplace_back(static_cast<int>(b), static_cast<int>(o));
          } else {
            out.self.emplace_back(std::min(static_cast<int>(b), s.static_body[o]),
                                  std::max(static_cast<int>(b), s.static_body[o]));
          }
          break;
        }
      }
    }
  }
  return out;
}

std::vector<std::pair<Eigen::Vector3d, double>> SphereChecker::balls(int body) const {
  std::vector<std::pair<Eigen::Vector3d, double>> out;
  for (std::size_t i = 0; i < scalar_->ball_body.size(); ++i) {
    if (scalar_->ball_body[i] == body) {
      out.emplace_back(scalar_->ball_centre[i], scalar_->ball_radius[i]);
    }
  }
  return out;
}

std::size_t SphereChecker::ballCount() const { return model_->balls(); }

std::size_t SphereChecker::lanes() const { return detail::kernelLanes(); }

std::string SphereChecker::target() const { return detail::kernelTarget(); }

std::size_t SphereChecker::bytes() const {
  const detail::SphereModel& m = *model_;
  const std::size_t floats = m.body_centre.size() + m.body_radius.size() + m.cluster_centre.size() +
                             m.cluster_radius.size() + m.ball_centre.size() + m.ball_radius.size() +
                             m.object_centre.size() + m.object_axes.size() + m.object_half.size() +
                             m.object_radius.size() + m.object_min.size() + m.object_max.size();
  const std::size_t ints = m.body_link.size() * 3 + m.cluster_balls.size() * 2 +
                           m.pair_a.size() * 2 + m.object_type.size();
  return floats * sizeof(float) + ints * sizeof(int) + m.allowed.size() +
         model_->scratchFloats(detail::kernelLanes()) * sizeof(float) +
         scalar_->ball_centre.size() * (sizeof(Eigen::Vector3d) + sizeof(double) + sizeof(int));
}

}  // namespace multigoal::collision
