#include "multigoal/collision/collision_world.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "multigoal/collision/distance_field.h"
#include "multigoal/collision/sphere_cover.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/kinematics/forward_kinematics.h"

namespace multigoal::collision {
namespace {

// FCL's bounding-volume tree of a mesh, built once per mesh and shared by every world that
// holds it (worlds are built per query and copied per thread; a tree of 40,000 triangles takes
// milliseconds). Entries of meshes that no longer exist are dropped as new ones come.
// A tree shared by worlds on several threads: every CollisionObject's constructor recomputes
// its geometry's local box, which for a shared tree would be a write racing with the other
// threads' reads; here it is computed once, under the cache's lock, before the tree is shared.
class SharedTree : public fcl::BVHModel<fcl::OBBRSSd> {
 public:
  void computeLocalAABB() override {
    if (computed_) return;
    fcl::BVHModel<fcl::OBBRSSd>::computeLocalAABB();
    computed_ = true;
  }

 private:
  bool computed_ = false;
};

std::shared_ptr<fcl::CollisionGeometryd> meshGeometry(
    const std::shared_ptr<const TriangleMesh>& mesh) {
  using Tree = SharedTree;
  static std::mutex mutex;
  static std::map<const TriangleMesh*,
                  std::pair<std::weak_ptr<const TriangleMesh>, std::shared_ptr<Tree>>>
      trees;
  const std::lock_guard<std::mutex> lock(mutex);
  auto found = trees.find(mesh.get());
  if (found != trees.end() && found->second.first.lock() == mesh) return found->second.second;
  for (auto it = trees.begin(); it != trees.end();) {
    it = it->second.first.expired() ? trees.erase(it) : std::next(it);
  }
  auto tree = std::make_shared<Tree>();
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh->triangles.size());
  for (const auto& t : mesh->triangles) {
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                           static_cast<std::size_t>(t[2]));
  }
  tree->beginModel(static_cast<int>(triangles.size()), static_cast<int>(mesh->vertices.size()));
  tree->addSubModel(mesh->vertices, triangles);
  tree->endModel();
  tree->computeLocalAABB();
  trees[mesh.get()] = {mesh, tree};
  return tree;
}

// How far the balls that let FCL skip a mesh may reach past it (m): small enough that most
// objects a mesh does not touch are passed over, large enough for few balls.
// (The sphere checker's: one cover per mesh to compute.)
const double kMeshPrefilter = SphereCheckerOptions{}.mesh_protrusion;

// The shape grown by `padding` in every direction (for a cylinder or cone, the cylinder that
// holds the grown shape: its flat ends move out too). A mesh cannot be grown.
std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(Shape s, double padding = 0.0) {
  if (s.type == Shape::Type::kMesh) {
    if (padding > 0.0) throw InvalidArgument("a mesh body cannot be grown");
    if (!s.mesh) throw InvalidArgument("a mesh shape without its mesh");
    return meshGeometry(s.mesh);
  }
  s.radius += padding;
  s.size += Eigen::Vector3d::Constant(2.0 * padding);
  if (padding > 0.0 && (s.type == Shape::Type::kCylinder || s.type == Shape::Type::kCone)) {
    s.type = Shape::Type::kCylinder;
    s.length += 2.0 * padding;
  }
  switch (s.type) {
    case Shape::Type::kBox:
      return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    case Shape::Type::kSphere:
      return std::make_shared<fcl::Sphered>(s.radius);
    case Shape::Type::kCylinder:
      return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
    case Shape::Type::kCapsule:
      return std::make_shared<fcl::Capsuled>(s.radius, s.length);
    case Shape::Type::kCone:
      return std::make_shared<fcl::Coned>(s.radius, s.length);
    case Shape::Type::kMesh:
      break;
  }
  throw InvalidArgument("unknown shape type");
}

// What an FCL object's user data points at.
struct Tag {
  bool robot;
  int index;
};

}  // namespace

struct CollisionWorld::Fcl {
  std::vector<Tag> body_tags;
  std::vector<Tag> object_tags;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> bodies;
  // Per body, the padding its FCL geometry lacks: a mesh cannot be grown, so the other side
  // of each of its pairs grows instead: `grown_objects` are the scene's objects grown by it,
  // `grown_bodies` the primitive bodies grown by twice the padding (their own and the mesh's).
  // A grown box or cylinder holds the Minkowski sum with the ball, so a mesh is never let
  // nearer than its padding; it may be kept up to (sqrt 3 - 1) x padding farther at corners.
  // Empty when no body is an ungrown mesh.
  std::vector<double> ungrown;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> grown_objects;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> grown_bodies;
  // Per body, for meshes only: balls that hold its surface (sphere_cover.h), in its frame. An
  // object that no ball comes within the padding of is no contact, and FCL is not asked (its
  // mesh tests take milliseconds); the others are FCL's to decide.
  std::vector<std::vector<Ball>> mesh_balls;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  // Per query: link frames of the last configuration placed.
  kinematics::LinkFrames frames;
};

std::string ValidityReport::describe() const {
  if (valid) return "valid";
  std::string out;
  if (joint_outside_limits >= 0) {
    out = "joint " + std::to_string(joint_outside_limits + 1) + " outside limits";
  }
  for (const auto& c : contacts) {
    if (!out.empty()) out += "; ";
    out += c.body + " - " + c.other + (c.self ? " (self)" : "");
  }
  return out;
}

CollisionWorld::CollisionWorld(kinematics::UrModel model, RobotGeometry geometry, Scene scene,
                               goalsets::JointLimits limits)
    : model_(std::move(model)),
      geometry_(std::move(geometry)),
      scene_(std::move(scene)),
      limits_(std::move(limits)) {
  // Pairs checked for self-collision: bodies on links two or more apart, less allowed pairs.
  for (std::size_t i = 0; i < geometry_.bodies.size(); ++i) {
    for (std::size_t j = i + 1; j < geometry_.bodies.size(); ++j) {
      const auto& a = geometry_.bodies[i];
      const auto& b = geometry_.bodies[j];
      if (std::abs(a.link - b.link) < 2) continue;
      const bool allowed = std::any_of(geometry_.allowed_pairs.begin(),
                                       geometry_.allowed_pairs.end(), [&](const auto& p) {
                                         return (p.first == a.name && p.second == b.name) ||
                                                (p.first == b.name && p.second == a.name);
                                       });
      if (!allowed) self_pairs_.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }
  computeSweepRadii();
  allowed_contact_.assign(geometry_.bodies.size() * scene_.objects.size(), 0);
  build();
  computeStaticContacts();
}

void CollisionWorld::computeStaticContacts() {
  // The base never moves: whether it touches an object is the scene's property, asked of FCL
  // once, with the base grown by kStaticContactTolerance so that a face laid exactly on another
  // (a table top at the base's foot) is a contact whatever rounding says, wherever it is centred.
  static_contacts_.clear();
  Fcl& f = *fcl_;
  for (std::size_t i = 0; i < geometry_.bodies.size(); ++i) {
    const Body& body = geometry_.bodies[i];
    if (body.link != 0) continue;
    // A mesh cannot be grown: its triangles are tested as they lie.
    const double grow = body.shape.type == Shape::Type::kMesh ? 0.0 : kStaticContactTolerance;
    fcl::CollisionObjectd grown(makeGeometry(body.shape, grow), body.X_LS);
    grown.computeAABB();
    grown.setUserData(&f.body_tags[i]);
    for (std::size_t o = 0; o < scene_.objects.size(); ++o) {
      if (allowed_contact_[i * scene_.objects.size() + o]) continue;
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      fcl::collide(&grown, f.objects[o].get(), request, result);
      if (result.isCollision())
        static_contacts_.push_back({body.name, scene_.objects[o].id, false});
    }
  }
}

void CollisionWorld::computeSweepRadii() {
  // The chain length from frame i-1 to the body's link plus the (padded) body's reach.
  for (int i = 0; i < kinematics::kNumJoints; ++i) {
    double r = 0.0;
    for (const auto& body : geometry_.bodies) {
      if (body.link < i + 1) continue;
      double chain = 0.0;
      for (int k = i + 1; k <= body.link; ++k) chain += std::hypot(model_.a(k), model_.d(k));
      r = std::max(r,
                   chain + body.X_LS.translation().norm() + body.shape.boundingRadius() + padding_);
    }
    sweep_radii_[i] = r;
  }
}

void CollisionWorld::build() {
  fcl_ = std::make_unique<Fcl>();
  fcl_->body_tags.resize(geometry_.bodies.size());
  fcl_->object_tags.resize(scene_.objects.size());
  for (std::size_t i = 0; i < geometry_.bodies.size(); ++i) {
    fcl_->body_tags[i] = {true, static_cast<int>(i)};
    // Only moving bodies are padded: a static one (the base) moves no point between checks.
    const double grow = geometry_.bodies[i].link > 0 ? padding_ : 0.0;
    const bool mesh = geometry_.bodies[i].shape.type == Shape::Type::kMesh;
    fcl_->ungrown.push_back(mesh ? grow : 0.0);
    fcl_->mesh_balls.push_back(mesh ? coverShape(geometry_.bodies[i].shape, kMeshPrefilter)
                                    : std::vector<Ball>());
    auto obj = std::make_unique<fcl::CollisionObjectd>(
        makeGeometry(geometry_.bodies[i].shape, mesh ? 0.0 : grow));
    obj->setUserData(&fcl_->body_tags[i]);
    fcl_->bodies.push_back(std::move(obj));
  }
  std::vector<fcl::CollisionObjectd*> raw;
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    fcl_->object_tags[i] = {false, static_cast<int>(i)};
    auto obj = std::make_unique<fcl::CollisionObjectd>(makeGeometry(scene_.objects[i].shape),
                                                       scene_.objects[i].X_WS);
    obj->computeAABB();
    obj->setUserData(&fcl_->object_tags[i]);
    raw.push_back(obj.get());
    fcl_->objects.push_back(std::move(obj));
  }
  fcl_->manager.registerObjects(raw);
  fcl_->manager.setup();
  if (std::any_of(fcl_->ungrown.begin(), fcl_->ungrown.end(), [](double g) { return g > 0.0; })) {
    for (const auto& object : scene_.objects) {
      fcl_->grown_objects.push_back(std::make_unique<fcl::CollisionObjectd>(
          makeGeometry(object.shape, padding_), object.X_WS));
      fcl_->grown_objects.back()->computeAABB();
    }
    for (const auto& body : geometry_.bodies) {
      const bool mesh = body.shape.type == Shape::Type::kMesh;
      fcl_->grown_bodies.push_back(mesh ? nullptr
                                        : std::make_unique<fcl::CollisionObjectd>(makeGeometry(
                                              body.shape, (body.link > 0 ? 2.0 : 1.0) * padding_)));
    }
  }
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

CollisionWorld::CollisionWorld(const CollisionWorld& other)
    : model_(other.model_),
      geometry_(other.geometry_),
      scene_(other.scene_),
      limits_(other.limits_),
      resolution_(other.resolution_),
      padding_(other.padding_),
      sweep_radii_(other.sweep_radii_),
      self_pairs_(other.self_pairs_),
      allowed_contact_(other.allowed_contact_),
      allowed_contact_names_(other.allowed_contact_names_),
      checker_(other.checker_),
      sphere_options_(other.sphere_options_) {
  build();
  if (other.spheres_) spheres_ = std::make_unique<SphereChecker>(*other.spheres_);
  static_contacts_ = other.static_contacts_;
}

CollisionWorld& CollisionWorld::operator=(const CollisionWorld& other) {
  if (this != &other) *this = CollisionWorld(other);
  return *this;
}

void CollisionWorld::setAllowedContacts(
    const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::fill(allowed_contact_.begin(), allowed_contact_.end(), 0);
  for (const auto& [body, object] : pairs) {
    const int b = geometry_.find(body);
    const int o = scene_.find(object);
    if (b < 0) throw InvalidArgument("allowed contact: unknown robot body '" + body + "'");
    if (o < 0) throw InvalidArgument("allowed contact: unknown scene object '" + object + "'");
    allowed_contact_[static_cast<std::size_t>(b) * scene_.objects.size() +
                     static_cast<std::size_t>(o)] = 1;
  }
  allowed_contact_names_ = pairs;
  computeStaticContacts();
  buildSpheres();
}

void CollisionWorld::setPadding(double metres) {
  if (!(metres >= 0.0) || !std::isfinite(metres)) {
    throw InvalidArgument("padding must be finite and >= 0");
  }
  padding_ = metres;
  computeSweepRadii();
  build();
  buildSpheres();
}

void CollisionWorld::setMotionResolution(double metres) {
  if (!(metres > 0.0)) throw InvalidArgument("motion resolution must be positive");
  resolution_ = metres;
}

namespace {

struct WorldQuery {
  const std::vector<char>* allowed;
  std::size_t objects;
  int body;
  bool found = false;
  int object = -1;
};

// The robot body and the scene object of a broadphase pair (FCL hands them in either order),
// and whether the query's body may touch that object.
struct ScenePair {
  fcl::CollisionObjectd* body;
  fcl::CollisionObjectd* object;
  int index;
  bool allowed;
};

ScenePair scenePair(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2,
                    const std::vector<char>& allowed, std::size_t objects, int body) {
  const bool first_is_robot = static_cast<const Tag*>(o1->getUserData())->robot;
  ScenePair p{first_is_robot ? o1 : o2, first_is_robot ? o2 : o1, 0, false};
  p.index = static_cast<const Tag*>(p.object->getUserData())->index;
  p.allowed =
      allowed[static_cast<std::size_t>(body) * objects + static_cast<std::size_t>(p.index)] != 0;
  return p;
}

// Whether two objects come closer than `gap` (touch, for gap 0): the padding of a body whose
// geometry could not be grown.
bool touches(const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b, double gap) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a, b, request, result);
  if (result.isCollision()) return true;
  if (!(gap > 0.0)) return false;
  fcl::DistanceRequestd dreq;
  fcl::DistanceResultd dres;
  fcl::distance(a, b, dreq, dres);
  return dres.min_distance < gap;
}

bool collideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* q = static_cast<WorldQuery*>(data);
  const ScenePair pair = scenePair(o1, o2, *q->allowed, q->objects, q->body);
  if (pair.allowed) return false;
  fcl::CollisionObjectd* body = pair.body;
  fcl::CollisionObjectd* object = pair.object;
  const int index = pair.index;
  if (touches(body, object, 0.0)) {
    q->found = true;
    q->object = index;
    return true;  // stop: this body is in collision
  }
  return false;
}

// Signed distance between two FCL objects with witness points, a on o1 and b on o2, and the
// unit direction n in which moving o1 increases the distance. FCL's signed distance (GJK, and
// EPA in penetration) is accurate, but FCL 0.7's EPA aborts on an assertion for some
// penetrations of cylinders (seen with the vine's canes), and libccd's GJK distance between a
// triangle and a shape is -1 when they overlap; for pairs with a cylinder, cone or mesh,
// overlaps go through fcl::collide's contact (libccd's MPR, a coarser depth) instead.
struct SignedDistance {
  double distance;
  Eigen::Vector3d on_first, on_second, normal;
};

bool needsContactDepth(const fcl::CollisionObjectd* o) {
  const auto type = o->collisionGeometry()->getNodeType();
  return type == fcl::GEOM_CYLINDER || type == fcl::GEOM_CONE ||
         o->collisionGeometry()->getObjectType() == fcl::OT_BVH;
}

SignedDistance signedDistance(const fcl::CollisionObjectd* o1, const fcl::CollisionObjectd* o2) {
  SignedDistance out;
  const bool avoid_epa = needsContactDepth(o1) || needsContactDepth(o2);
  if (avoid_epa) {
    fcl::CollisionRequestd creq(1, true);
    creq.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::CollisionResultd cres;
    fcl::collide(o1, o2, creq, cres);
    if (cres.isCollision() && cres.numContacts() > 0) {
      const auto& c = cres.getContact(0);
      out.distance = -c.penetration_depth;
      out.normal = -c.normal.normalized();  // FCL's contact normal points from o1 into o2
      out.on_first = c.pos;
      out.on_second = c.pos;
      return out;
    }
  }
  fcl::DistanceRequestd dreq;
  dreq.enable_nearest_points = true;
  dreq.enable_signed_distance = !avoid_epa;
  dreq.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd dres;
  fcl::distance(o1, o2, dreq, dres);
  out.distance = avoid_epa ? std::max(dres.min_distance, 0.0) : dres.min_distance;
  out.on_first = dres.nearest_points[0];
  out.on_second = dres.nearest_points[1];
  Eigen::Vector3d dir = out.on_first - out.on_second;
  if (out.distance < 0.0) dir = -dir;  // in penetration EPA's witness points swap sides
  if (dir.norm() < 1e-12) dir = o1->getTranslation() - o2->getTranslation();
  out.normal = dir.norm() > 0.0 ? Eigen::Vector3d(dir.normalized()) : Eigen::Vector3d::UnitZ();
  return out;
}

struct DistanceQuery {
  const std::vector<char>* allowed;
  std::size_t objects;
  int body;
  BodyDistance best;
};

bool distanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data,
                      double& dist) {
  auto* q = static_cast<DistanceQuery*>(data);
  const ScenePair pair = scenePair(o1, o2, *q->allowed, q->objects, q->body);
  if (pair.allowed) return false;
  fcl::CollisionObjectd* body = pair.body;
  fcl::CollisionObjectd* object = pair.object;
  const int index = pair.index;
  const SignedDistance d = signedDistance(body, object);
  if (d.distance < q->best.distance) {
    q->best.distance = d.distance;
    q->best.object = index;
    q->best.point_on_body_W = d.on_first;
    q->best.point_on_object_W = d.on_second;
    q->best.normal_W = d.normal;
  }
  // Prune boxes farther than the best so far, but keep visiting overlapping ones so that the
  // deepest penetration is found.
  dist = std::max(q->best.distance, 0.0);
  return false;
}

}  // namespace

void CollisionWorld::setChecker(Checker checker, const SphereCheckerOptions& options) {
  checker_ = checker;
  sphere_options_ = options;
  buildSpheres();
}

void CollisionWorld::buildSpheres() {
  spheres_.reset();
  if (checker_ != Checker::kSpheres) return;
  spheres_ = std::make_unique<SphereChecker>(model_, geometry_, scene_, self_pairs_,
                                             allowed_contact_, padding_, sphere_options_);
}

bool CollisionWorld::isValid(const Configuration& q) const {
  if (!spheres_) return checkFcl(q, false).valid;
  if (!static_contacts_.empty() || !q.allFinite() || limits_.firstViolation(q) >= 0) return false;
  return decide(q, spheres_->classify(q));
}

bool CollisionWorld::decide(const Configuration& q, SphereChecker::Verdict verdict) const {
  ++sphere_counts_.checks;
  if (verdict == SphereChecker::Verdict::kFree) return true;
  if (verdict == SphereChecker::Verdict::kContact) return false;
  ++sphere_counts_.uncertain;
  return checkFcl(q, false).valid;
}

std::size_t CollisionWorld::areValid(const std::vector<Configuration>& qs,
                                     std::vector<unsigned char>& valid) const {
  valid.assign(qs.size(), 0);
  std::vector<SphereChecker::Verdict> verdicts;
  if (spheres_) {
    verdicts.resize(qs.size());
    spheres_->classify(qs.data(), qs.size(), verdicts.data());
  }
  std::size_t count = 0;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    if (!spheres_) {
      valid[i] = checkFcl(qs[i], false).valid ? 1 : 0;
    } else if (static_contacts_.empty() && qs[i].allFinite() && limits_.firstViolation(qs[i]) < 0) {
      valid[i] = decide(qs[i], verdicts[i]) ? 1 : 0;
    }
    count += valid[i];
  }
  return count;
}

ValidityReport CollisionWorld::check(const Configuration& q, bool all_contacts) const {
  // The sphere checker answers "free" when it can; every other answer, with its contacts,
  // is FCL's.
  if (spheres_ && static_contacts_.empty() && q.allFinite() && limits_.firstViolation(q) < 0 &&
      spheres_->classify(q) == SphereChecker::Verdict::kFree) {
    return ValidityReport{};
  }
  return checkFcl(q, all_contacts);
}

ValidityReport CollisionWorld::checkFcl(const Configuration& q, bool all_contacts) const {
  ValidityReport report;
  report.joint_outside_limits = limits_.firstViolation(q);
  if (report.joint_outside_limits >= 0) {
    report.valid = false;
    if (!all_contacts) return report;
  }
  if (!q.allFinite()) {
    report.valid = false;
    return report;
  }
  // The base's contacts are the same at every configuration (computeStaticContacts).
  for (const Contact& c : static_contacts_) {
    report.valid = false;
    report.contacts.push_back(c);
    if (!all_contacts) return report;
  }
  Fcl& f = *fcl_;
  placeBodies(q);
  const std::size_t n = geometry_.bodies.size();
  // Self-collision, with a bounding-sphere test before FCL's narrow phase.
  for (const auto& [i, j] : self_pairs_) {
    const auto ui = static_cast<std::size_t>(i);
    const auto uj = static_cast<std::size_t>(j);
    const double gap = f.ungrown[ui] + f.ungrown[uj];
    // Each body as FCL tests it: grown by the padding (a moving primitive's geometry, or the
    // gap that stands for a mesh's), so the bounding balls grow by it too.
    const double grown = (geometry_.bodies[ui].link > 0 ? padding_ : 0.0) +
                         (geometry_.bodies[uj].link > 0 ? padding_ : 0.0);
    const double reach = geometry_.bodies[ui].shape.boundingRadius() +
                         geometry_.bodies[uj].shape.boundingRadius() + grown;
    if ((f.bodies[ui]->getTranslation() - f.bodies[uj]->getTranslation()).squaredNorm() >
        reach * reach) {
      continue;
    }
    // A mesh against a primitive: the primitive grown for both; two meshes: their distance.
    const fcl::CollisionObjectd* a = f.bodies[ui].get();
    const fcl::CollisionObjectd* b = f.bodies[uj].get();
    double left = gap;
    if (gap > 0.0 && f.ungrown[ui] > 0.0 && f.grown_bodies[uj]) {
      b = f.grown_bodies[uj].get();
      left = 0.0;
    } else if (gap > 0.0 && f.ungrown[uj] > 0.0 && f.grown_bodies[ui]) {
      a = f.grown_bodies[ui].get();
      left = 0.0;
    }
    if (touches(a, b, left)) {
      report.valid = false;
      report.contacts.push_back({geometry_.bodies[ui].name, geometry_.bodies[uj].name, true});
      if (!all_contacts) return report;
    }
  }
  if (scene_.objects.empty()) return report;
  for (std::size_t i = 0; i < n; ++i) {
    if (geometry_.bodies[i].link == 0) continue;  // the base: decided once, above
    WorldQuery query{&allowed_contact_, scene_.objects.size(), static_cast<int>(i)};
    if (!f.mesh_balls[i].empty()) {
      // A mesh: each object in turn (its box would miss objects within its padding), past its
      // balls first. A ball whose centre lies at least its radius plus the padding from the
      // object holds no point nearer than the padding (signed distance changes no faster than
      // the point moves); the balls hold the surface.
      const double gap = f.ungrown[i];
      const double r = geometry_.bodies[i].shape.boundingRadius() + gap;
      const Pose X_WB(f.bodies[i]->getTransform());
      for (std::size_t o = 0; o < scene_.objects.size() && !query.found; ++o) {
        if (allowed_contact_[i * scene_.objects.size() + o]) continue;
        const SceneObject& object = scene_.objects[o];
        const double reach = r + object.shape.boundingRadius();
        if ((X_WB.translation() - object.X_WS.translation()).squaredNorm() > reach * reach) {
          continue;
        }
        const Pose X_SB = object.X_WS.inverse() * X_WB;
        const bool near =
            std::any_of(f.mesh_balls[i].begin(), f.mesh_balls[i].end(), [&](const Ball& ball) {
              // (a hair of slack for rounding: FCL decides the rest)
              return signedDistance(object.shape, X_SB * ball.centre) < ball.radius + gap + 1e-9;
            });
        if (!near) continue;
        const fcl::CollisionObjectd* other =
            gap > 0.0 ? f.grown_objects[o].get() : f.objects[o].get();
        if (touches(f.bodies[i].get(), other, 0.0)) {
          query.found = true;
          query.object = static_cast<int>(o);
        }
      }
    } else {
      f.manager.collide(f.bodies[i].get(), &query, collideCallback);
    }
    if (query.found) {
      report.valid = false;
      report.contacts.push_back({geometry_.bodies[i].name,
                                 scene_.objects[static_cast<std::size_t>(query.object)].id, false});
      if (!all_contacts) return report;
    }
  }
  return report;
}

int CollisionWorld::motionSteps(const Configuration& a, const Configuration& b) const {
  const double sweep = sweep_radii_.dot((b - a).cwiseAbs());
  return std::max(1, static_cast<int>(std::ceil(sweep / resolution_)));
}

namespace {

// Indices 1..steps in a coarse-to-fine order: steps (the end) first, then the multiples of
// the largest power of two below steps, then of half of it, and so on, so that every batch of
// checks is spread along the whole motion and a collision shows up early.
void coarseToFine(int steps, std::vector<int>& order) {
  order.clear();
  order.push_back(steps);
  int top = 1;
  while (top * 2 < steps) top *= 2;
  // Every k in 1..steps-1 is an odd multiple of exactly one power of two.
  for (int stride = top; stride >= 1; stride /= 2) {
    for (int k = stride; k < steps; k += 2 * stride) order.push_back(k);
  }
}

}  // namespace

bool CollisionWorld::isMotionValid(const Configuration& a, const Configuration& b) const {
  if (!a.allFinite() || !b.allFinite()) return false;
  const int steps = motionSteps(a, b);
  if (spheres_) {
    if (limits_.firstViolation(b) >= 0 || !static_contacts_.empty()) return false;
    static thread_local std::vector<int> order;
    static thread_local std::vector<SphereChecker::Verdict> verdicts;
    coarseToFine(steps, order);
    motion_states_.resize(order.size());
    verdicts.resize(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      const double t = static_cast<double>(order[i]) / static_cast<double>(steps);
      motion_states_[i] = a + t * (b - a);
    }
    if (spheres_->firstContact(motion_states_.data(), motion_states_.size(), verdicts.data()) >=
        0) {
      return false;
    }
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (!decide(motion_states_[i], verdicts[i])) return false;
    }
    return true;
  }
  if (!isValid(b)) return false;
  for (int k = 1; k < steps; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(steps);
    if (!isValid(a + t * (b - a))) return false;
  }
  return true;
}

void CollisionWorld::placeBodies(const Configuration& q) const {
  Fcl& f = *fcl_;
  f.frames = kinematics::forwardKinematics(model_, q);
  for (std::size_t i = 0; i < geometry_.bodies.size(); ++i) {
    const Body& body = geometry_.bodies[i];
    const Pose X_WS = f.frames[static_cast<std::size_t>(body.link)] * body.X_LS;
    f.bodies[i]->setTransform(X_WS);
    f.bodies[i]->computeAABB();
    if (!f.grown_bodies.empty() && f.grown_bodies[i]) {
      f.grown_bodies[i]->setTransform(X_WS);
      f.grown_bodies[i]->computeAABB();
    }
  }
}

std::vector<BodyDistance> CollisionWorld::bodyDistances(const Configuration& q) const {
  Fcl& f = *fcl_;
  placeBodies(q);
  std::vector<BodyDistance> out;
  out.reserve(geometry_.bodies.size());
  for (std::size_t i = 0; i < geometry_.bodies.size(); ++i) {
    const Body& body = geometry_.bodies[i];
    DistanceQuery query{&allowed_contact_, scene_.objects.size(), static_cast<int>(i), {}};
    query.best.body = static_cast<int>(i);
    if (!scene_.objects.empty()) {
      f.manager.distance(f.bodies[i].get(), &query, distanceCallback);
    }
    BodyDistance& d = query.best;
    if (d.object >= 0) {
      // Report the distance of the body as it is (a mesh is, already).
      if (body.link > 0) d.distance += padding_ - f.ungrown[i];
      if (body.link > 0) {
        d.gradient =
            (kinematics::pointJacobian(f.frames, body.link, d.point_on_body_W).transpose() *
             d.normal_W);
      }
    }
    out.push_back(d);
  }
  return out;
}

std::vector<PairDistance> CollisionWorld::selfDistances(const Configuration& q,
                                                        double range) const {
  Fcl& f = *fcl_;
  placeBodies(q);
  std::vector<PairDistance> out;
  for (const auto& [i, j] : self_pairs_) {
    const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
    const double reach = geometry_.bodies[ui].shape.boundingRadius() +
                         geometry_.bodies[uj].shape.boundingRadius() + 2.0 * padding_;
    const double gap =
        (f.bodies[ui]->getTranslation() - f.bodies[uj]->getTranslation()).norm() - reach;
    if (gap > range) continue;
    const SignedDistance sd = signedDistance(f.bodies[ui].get(), f.bodies[uj].get());
    PairDistance d;
    d.body_a = i;
    d.body_b = j;
    d.distance = sd.distance + 2.0 * padding_ - f.ungrown[ui] - f.ungrown[uj];
    const Eigen::Vector3d& n = sd.normal;
    const int la = geometry_.bodies[ui].link, lb = geometry_.bodies[uj].link;
    Eigen::Matrix<double, 3, kinematics::kNumJoints> ja = Eigen::Matrix<double, 3, 6>::Zero();
    Eigen::Matrix<double, 3, kinematics::kNumJoints> jb = ja;
    if (la > 0) ja = kinematics::pointJacobian(f.frames, la, sd.on_first);
    if (lb > 0) jb = kinematics::pointJacobian(f.frames, lb, sd.on_second);
    d.gradient = (ja - jb).transpose() * n;
    out.push_back(d);
  }
  return out;
}

std::optional<CollisionWorld::Checker> parseChecker(const std::string& text) {
  if (text == "spheres") return CollisionWorld::Checker::kSpheres;
  if (text == "fcl") return CollisionWorld::Checker::kFcl;
  return std::nullopt;
}

const char* toString(CollisionWorld::Checker checker) {
  return checker == CollisionWorld::Checker::kSpheres ? "spheres" : "fcl";
}

std::string refusal(const CollisionWorld& world, const Configuration& q, bool all_contacts) {
  const ValidityReport report = world.check(q, all_contacts);
  if (!report.valid) return report.describe();
  const SphereChecker* spheres = world.sphereChecker();
  if (!spheres || spheres->classify(q) != SphereChecker::Verdict::kContact) return "";
  return "free by FCL, but a mesh's sphere cover, which reaches up to " +
         formatDouble(world.sphereOptions().mesh_protrusion) +
         " m past it, touches an object or body (keep meshes that far clear, or check with "
         "--checker fcl)";
}

std::string startProblem(const CollisionWorld& world, const Configuration& start) {
  const std::string why = refusal(world, start);
  return why.empty() ? "" : "start configuration is invalid: " + why;
}

}  // namespace multigoal::collision
