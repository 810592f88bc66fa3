#pragma once
/// \file
/// \brief One collision world for both planner families: configuration and motion validity for
/// sampling planners, signed distances with joint-space gradients for trajectory optimisers.
/// Validity and motion checks go to FCL (exact primitives, a dynamic AABB tree over the scene)
/// or to the SIMD sphere checker (sphere_checker.h: conservative, one to two orders of
/// magnitude faster); signed distances always come from FCL.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "multigoal/collision/robot_geometry.h"
#include "multigoal/collision/scene.h"
#include "multigoal/collision/sphere_checker.h"
#include "multigoal/goalsets/joint_limits.h"
#include "multigoal/kinematics/ur_model.h"

namespace multigoal::collision {

using kinematics::Configuration;
using kinematics::Path;

/// \brief Two things in contact: a robot body and a scene object or another robot body.
struct Contact {
  std::string body;
  std::string other;
  bool self = false;  ///< other is a robot body
};

/// \brief Why a configuration is invalid.
struct ValidityReport {
  bool valid = true;
  int joint_outside_limits = -1;  ///< 0-based joint index, or -1
  std::vector<Contact> contacts;
  /// \brief "valid", or what is wrong: "joint 3 outside limits", "forearm - shelf_top", ...
  std::string describe() const;
};

/// \brief Signed distance from one robot body to the nearest scene object.
struct BodyDistance {
  int body = -1;
  int object = -1;  ///< Scene object index; -1 when the scene is empty (distance is +inf).
  double distance = std::numeric_limits<double>::infinity();  ///< Negative: penetration depth.
  Eigen::Vector3d point_on_body_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_on_object_W = Eigen::Vector3d::Zero();
  /// \brief Unit direction, world frame, in which moving the body's point increases distance.
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();
  /// \brief d(distance)/dq: normal_W^T times the point Jacobian of point_on_body_W.
  Configuration gradient = Configuration::Zero();
};

/// \brief Signed distance between two robot bodies of a checked pair.
struct PairDistance {
  int body_a = -1;
  int body_b = -1;
  double distance = std::numeric_limits<double>::infinity();
  /// \brief d(distance)/dq: n^T (J_a(p_a) - J_b(p_b)), n the unit direction from b to a.
  Configuration gradient = Configuration::Zero();
};

/// \brief The robot (kinematics + bodies, tool included), a scene and the joint-limit profile.
/// Queries reuse internal FCL objects, so one instance must not be used from two threads at
/// once; copies are independent (each thread takes its own copy).
class CollisionWorld {
 public:
  CollisionWorld(kinematics::UrModel model, RobotGeometry geometry, Scene scene,
                 goalsets::JointLimits limits);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld& other);
  CollisionWorld& operator=(const CollisionWorld& other);
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  /// \brief Who answers isValid, check and isMotionValid: FCL's exact shapes (the default) or
  /// the sphere checker first (sphere_checker.h): its "free" holds for the padded bodies, its
  /// certain contacts are contacts, and what it cannot decide near contact goes to FCL, so the
  /// answers are FCL's (up to FCL growing a padded box as a box, which only adds contacts).
  enum class Checker { kFcl, kSpheres };
  void setChecker(Checker checker, const SphereCheckerOptions& options = {});
  Checker checker() const { return checker_; }
  /// \brief The sphere checker, built for the current padding and allowed contacts (nullptr
  /// under FCL).
  const SphereChecker* sphereChecker() const { return spheres_.get(); }
  /// \brief Sphere-checker verdicts taken so far, and how many of them FCL had to decide.
  struct SphereCounts {
    std::uint64_t checks = 0;
    std::uint64_t uncertain = 0;
  };
  SphereCounts sphereCounts() const { return sphere_counts_; }
  const SphereCheckerOptions& sphereOptions() const { return sphere_options_; }

  /// \brief Robot body / scene object pairs that may touch (the cutter and the cane it cuts).
  /// Throws InvalidArgument for an unknown name.
  void setAllowedContacts(const std::vector<std::pair<std::string, std::string>>& pairs);
  const std::vector<std::pair<std::string, std::string>>& allowedContacts() const {
    return allowed_contact_names_;
  }

  /// \brief The base's contacts with scene objects (less allowed ones): a property of the scene,
  /// not of a configuration, found once when the world is built (or its allowed contacts set),
  /// with the base grown by kStaticContactTolerance so that two faces laid on each other are a
  /// contact however rounding falls. While any is left, no configuration is valid (each report
  /// lists them); tasks::collisionWorld refuses such a world, naming them.
  const std::vector<Contact>& staticContacts() const { return static_contacts_; }
  static constexpr double kStaticContactTolerance = 1e-6;  ///< m

  /// \brief Inside the limits, no self-collision between checked pairs, no contact with the
  /// scene except allowed ones.
  bool isValid(const Configuration& q) const;

  /// \brief The same test, saying why; `all_contacts` lists every contact, not just the first.
  ValidityReport check(const Configuration& q, bool all_contacts = true) const;

  /// \brief Whether the straight joint-space segment from a to b is valid: b and intermediate
  /// configurations are checked so that no point of any body moves more than
  /// motionResolution() metres between two checks (a is assumed valid).
  bool isMotionValid(const Configuration& a, const Configuration& b) const;

  /// \brief Validity of many configurations at once (the sphere checker's batches; one by one
  /// under FCL): valid[i] for qs[i]. Returns how many are valid.
  std::size_t areValid(const std::vector<Configuration>& qs,
                       std::vector<unsigned char>& valid) const;

  /// \brief How many checks isMotionValid makes from a to b (at least 1).
  int motionSteps(const Configuration& a, const Configuration& b) const;

  /// \brief The largest workspace step between motion checks; default 0.01 m.
  double motionResolution() const { return resolution_; }
  void setMotionResolution(double metres);

  /// \brief Robot bodies are checked grown by this much (default 0.005 m, half the motion
  /// resolution). Signed distance changes no faster than the bodies move, so a motion whose
  /// checks, at most `resolution` apart, all pass with bodies grown by resolution / 2 is free
  /// of contact everywhere between them, not only at the checks (also between two robot
  /// bodies, which both grow). Distances are reported for the bodies as they are.
  double padding() const { return padding_; }
  void setPadding(double metres);

  /// \brief Upper bounds r_i (m) on the distance of any body point from joint i's axis: a joint
  /// step dq moves no body point more than sum_i r_i |dq_i|.
  const Configuration& sweepRadii() const { return sweep_radii_; }

  /// \brief For every robot body, the signed distance to the nearest scene object that it may
  /// not touch, with closest points, normal and gradient.
  std::vector<BodyDistance> bodyDistances(const Configuration& q) const;

  /// \brief Signed distances of the self-collision pairs whose bounding spheres come within
  /// `range` of each other (the others are farther apart than `range`), for the bodies as they
  /// are (no padding).
  std::vector<PairDistance> selfDistances(const Configuration& q, double range) const;

  /// \brief The body pairs checked for self-collision (indices into geometry().bodies).
  const std::vector<std::pair<int, int>>& selfPairs() const { return self_pairs_; }

  const kinematics::UrModel& model() const { return model_; }
  const RobotGeometry& geometry() const { return geometry_; }
  const Scene& scene() const { return scene_; }
  const goalsets::JointLimits& limits() const { return limits_; }

 private:
  struct Fcl;
  void build();
  void buildSpheres();
  void computeStaticContacts();
  void computeSweepRadii();
  ValidityReport checkFcl(const Configuration& q, bool all_contacts) const;
  /// \brief Forward kinematics at q into the FCL frames, and every body placed at its link's
  /// frame (FCL objects and their AABBs): the one placement the checks and distances share.
  void placeBodies(const Configuration& q) const;
  bool decide(const Configuration& q, SphereChecker::Verdict verdict) const;

  kinematics::UrModel model_;
  RobotGeometry geometry_;
  Scene scene_;
  goalsets::JointLimits limits_;
  double resolution_ = 0.01;
  double padding_ = 0.005;
  Configuration sweep_radii_ = Configuration::Zero();
  std::vector<std::pair<int, int>> self_pairs_;
  std::vector<char> allowed_contact_;  ///< body * objects + object
  std::vector<std::pair<std::string, std::string>> allowed_contact_names_;
  std::unique_ptr<Fcl> fcl_;
  Checker checker_ = Checker::kFcl;
  SphereCheckerOptions sphere_options_;
  std::unique_ptr<SphereChecker> spheres_;
  std::vector<Contact> static_contacts_;              // static bodies against the scene (FCL, once)
  mutable std::vector<Configuration> motion_states_;  // isMotionValid's batch
  mutable SphereCounts sphere_counts_;
};

/// \brief Why a planner checking with `world` refuses `q`, "" when it does not: FCL's verdict
/// (ValidityReport::describe), or, where FCL finds `q` free and the sphere checker does not,
/// that a mesh's ball cover, which may reach up to mesh_protrusion past its surface, touches
/// something (the sphere checker's one conservative case: see sphere_checker.h).
/// `all_contacts` as for CollisionWorld::check.
std::string refusal(const CollisionWorld& world, const Configuration& q, bool all_contacts = true);

/// \brief The one rule for a planning start, kept here for the planners, the optimiser, the
/// task loader and the commands: "" when `world` finds `start` valid, else "start
/// configuration is invalid: WHY" (refusal), for the caller to raise with its own context (a
/// query, a task file) and error type.
std::string startProblem(const CollisionWorld& world, const Configuration& start);

/// \brief "spheres" (the sphere checker, every planning run's default: `plan`, `compare`,
/// Python) or "fcl" (exact; the default of a CollisionWorld made directly); nothing otherwise.
std::optional<CollisionWorld::Checker> parseChecker(const std::string& text);
/// \brief "spheres" or "fcl".
const char* toString(CollisionWorld::Checker checker);

}  // namespace multigoal::collision
