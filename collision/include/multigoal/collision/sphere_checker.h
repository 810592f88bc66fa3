#pragma once
/// \file
/// \brief Collision checking at SIMD speed: the robot's bodies as balls that cover them, the
/// scene as primitives tested in closed form, many configurations at once, one per vector lane
/// (single precision). The idea of VAMP (Thomason, Kingston, Kavraki, "Motions in
/// microseconds via vectorized sampling-based planning", ICRA 2024), built so that its answer
/// "free" is never wrong: CollisionWorld uses it for validity and motion checks when
/// CollisionWorld::Checker::kSpheres is chosen, and FCL stays the exact referee.
///
/// Why "free" can be trusted. Each body is covered by balls that contain it (sphere_cover.h,
/// within `protrusion` of it); each ball is grown by the world's padding (half the motion
/// resolution, so that a motion valid at its checks is valid between them: see
/// CollisionWorld::setPadding) and by `margin` (0.1 mm) for single-precision rounding: forward
/// kinematics in float differs from double by less than 2e-5 m over the joint range
/// (tests/collision/test_sphere_checker.cpp measures it), and the scene's numbers and the
/// squared distances round by less than 1e-6 m. A grown ball that clears every primitive, and
/// every ball of every other body of a checked self-collision pair, therefore proves that the
/// padded body does. The tests against the primitives are exact: box (distance of the centre
/// to the box in its frame), sphere, capsule (distance to its axis segment), cylinder (radial
/// and axial excess); cones are tested as the cylinder that holds them (conservative).
///
/// Each ball also knows the ball about its centre that lies inside its padded body (the
/// distance from the centre to the body's surface, plus the padding, less the margin). When
/// such an inner ball meets an obstacle the contact is certain; when only the covering balls
/// do, the answer is "uncertain" (a ball may reach past its body by up to `protrusion`), and
/// CollisionWorld asks FCL. So the sphere checker answers as FCL would, fast wherever the
/// answer is clear, and configurations near contact (a cutter at its cut) are decided exactly.
///
/// Meshes are the exception: a mesh body's balls (within `mesh_protrusion` of its surface) are
/// contacts as soon as they touch, because FCL's answer for a mesh costs milliseconds (asking
/// it made planning with the Robotiq gripper's meshes 100 times slower). With this checker a
/// mesh must so keep up to `mesh_protrusion` plus the padding clear of objects: a start or goal
/// nearer than that, valid by `CollisionWorld::check` (FCL), is invalid to the planner.
///
/// Speed: per batch of lanes, forward kinematics once (vector sine and cosine), then one
/// bounding ball per body against the primitives whose boxes meet the batch's box, then the
/// body's clusters of balls, then its balls; self-collision pairs likewise. Highway dispatches
/// at run time to the widest instruction set the CPU has (AVX-512: 16 lanes, AVX2: 8).

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "multigoal/collision/robot_geometry.h"
#include "multigoal/collision/scene.h"
#include "multigoal/kinematics/ur_model.h"

namespace multigoal::collision {

using kinematics::Configuration;

struct SphereCheckerOptions {
  /// \brief How far a ball may reach beyond its body (m). Smaller: fewer false "in collision"
  /// answers and more balls.
  double protrusion = 0.004;
  /// \brief The same for capsules (m), whose balls sit in one row on the axis.
  double capsule_protrusion = 0.0002;
  /// \brief The same for meshes (m). A mesh's balls are contacts as they touch (its surface
  /// has no inside to hold inner balls), so this is also how much farther than it must the
  /// planner keeps a mesh from objects; their count grows with the mesh's area over its square.
  /// 1 cm by measurement on MotionBenchMaker's UR5 box and cage problems with the Robotiq
  /// 2F-85 (docs/benchmarks.md): 4 mm gave 15,000 balls to the tool and a quarter of the
  /// iterations, and more problems unsolved within 1 s.
  double mesh_protrusion = 0.01;
  /// \brief Growth for single-precision rounding (m).
  double margin = 2e-5;
  /// \brief Balls per cluster (one bounding ball each) inside a body.
  int cluster = 8;
};

namespace detail {
struct SphereModel;
struct ScalarModel;
}  // namespace detail

class SphereChecker {
 public:
  /// \brief The model of a robot (bodies per DH link, tool included) in a scene. `self_pairs`
  /// are the body pairs checked against each other, `allowed_contact[body * objects + object]`
  /// marks a body and an object that may touch, `padding` grows every ball (m).
  SphereChecker(const kinematics::UrModel& model, const RobotGeometry& geometry, const Scene& scene,
                const std::vector<std::pair<int, int>>& self_pairs,
                const std::vector<char>& allowed_contact, double padding,
                const SphereCheckerOptions& options = {});
  ~SphereChecker();
  SphereChecker(const SphereChecker& other);
  SphereChecker& operator=(const SphereChecker&) = delete;

  /// \brief Free, certainly in contact, or uncertain (joint limits are not checked here).
  enum class Verdict : unsigned char { kFree = 0, kUncertain = 1, kContact = 2 };
  Verdict classify(const Configuration& q) const;

  /// \brief Verdicts of qs[0..n) into verdicts[0..n).
  void classify(const Configuration* qs, std::size_t n, Verdict* verdicts) const;

  /// \brief Checks qs[0..n) in batches, in the order given (put the likeliest collisions
  /// first), and stops at the batch with the first certain contact: returns its index, or -1
  /// when there is none; verdicts[i] is set for every configuration checked.
  long firstContact(const Configuration* qs, std::size_t n, Verdict* verdicts) const;

  /// \brief The bodies in contact at q, as (body, scene object) and (body, body) index pairs,
  /// from a double-precision scalar pass over the same balls (for reports and as a second
  /// route in the tests).
  struct Contacts {
    std::vector<std::pair<int, int>> scene;
    std::vector<std::pair<int, int>> self;
  };
  Contacts contacts(const Configuration& q) const;

  /// \brief World centres of all balls at q (bodies in order, as ballBodies() lists them),
  /// by the kernel's single-precision forward kinematics; and the same in double precision.
  std::vector<Eigen::Vector3f> ballCentres(const Configuration& q) const;
  std::vector<Eigen::Vector3d> ballCentresDouble(const Configuration& q) const;
  /// \brief The body of each ball.
  std::vector<int> ballBodies() const;

  /// \brief The balls of body `b` in its link frame, grown (padding + margin).
  std::vector<std::pair<Eigen::Vector3d, double>> balls(int body) const;
  std::size_t ballCount() const;
  /// \brief Vector lanes per batch on this CPU and the instruction set Highway chose.
  std::size_t lanes() const;
  std::string target() const;
  /// \brief Bytes held for one query (model and scratch).
  std::size_t bytes() const;

 private:
  std::int64_t run(const Configuration* qs, std::size_t n, bool stop_at_contact,
                   Verdict* verdicts) const;

  std::unique_ptr<detail::SphereModel> model_;
  std::unique_ptr<detail::ScalarModel> scalar_;
  mutable std::vector<float> scratch_;
  mutable std::vector<float> soa_;
};

}  // namespace multigoal::collision
