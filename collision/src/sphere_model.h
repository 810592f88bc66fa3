#pragma once
// The sphere checker's model as flat single-precision arrays, shared by the model builder
// (sphere_checker.cpp) and the SIMD kernel (sphere_kernel.cpp). Internal to the library.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace multigoal::collision::detail {

enum ObjectType : int {
  kBoxObject = 0,
  kSphereObject = 1,
  kCapsuleObject = 2,
  kCylinderObject = 3
};

constexpr int kMaxBodies = 64;

struct SphereModel {
  // Standard DH: T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i), alpha_i = alpha_sign_i * pi/2.
  float d[6] = {};
  float a[6] = {};
  int alpha_sign[6] = {};

  // Bodies: link, bounding ball (link frame), clusters [first_cluster, + clusters).
  std::vector<int> body_link, body_first_cluster, body_clusters;
  std::vector<float> body_centre, body_radius;  // 3 per body; 1 per body
  // Clusters: bounding ball (link frame), balls [first_ball, + balls).
  std::vector<int> cluster_first_ball, cluster_balls;
  std::vector<float> cluster_centre, cluster_radius;
  // Balls (link frame, grown by padding and margin), and the radius of the ball about the same
  // centre that lies inside the padded body (its protrusion taken off, and the margin), or 0
  // where there is none: such a ball meeting an obstacle proves contact.
  std::vector<float> ball_centre, ball_radius, ball_inner_radius;
  // Capsule bodies keep their exact shape for self-collision: end points in the link frame
  // (3 each), radius grown like the balls, 1 / length^2; body_capsule[b] < 0 for the others.
  std::vector<int> body_capsule;
  std::vector<float> capsule_from, capsule_to, capsule_radius, capsule_inverse_length_sq;
  std::vector<float> capsule_inner_radius;  // the radius less twice the margin
  // Self-collision pairs of bodies; when pair_b is a capsule, pair_a's balls meet its shape.
  std::vector<int> pair_a, pair_b;
  // Scene objects: centre, axes (world directions of the shape's x, y, z), half extents (box)
  // or half length (z, capsule and cylinder), radius; world-aligned bounding box.
  std::vector<int> object_type;
  std::vector<float> object_centre, object_axes, object_half, object_radius;
  std::vector<float> object_min, object_max;
  // allowed[body * objects + object]: the pair may touch.
  std::vector<unsigned char> allowed;

  std::size_t bodies() const { return body_link.size(); }
  std::size_t objects() const { return object_type.size(); }
  std::size_t balls() const { return ball_radius.size(); }
  std::size_t clusters() const { return cluster_radius.size(); }
  /// Floats of scratch the kernel needs per batch of `lanes`.
  std::size_t scratchFloats(std::size_t lanes) const {
    return (7 * 12 + 3 * bodies() + 3 * clusters() + 3 * balls() + 6) * lanes;
  }
};

// A configuration's verdict: free (no ball meets anything), certain contact (a ball inside
// the padded body meets something), or uncertain (only balls reaching past the body do).
enum Verdict : unsigned char { kFreeVerdict = 0, kUncertainVerdict = 1, kContactVerdict = 2 };

// Kernel entry points (dispatched to the best instruction set at run time).
// `q`: 6 rows of `stride` floats (joint j of configuration i at q[j * stride + i]), stride a
// multiple of lanes(). Writes the verdicts of configurations 0..n-1 to `verdicts`, batch by
// batch; with `stop_at_contact`, stops after the batch holding the first certain contact and
// returns its index (verdicts after that batch unset), else returns -1.
std::int64_t checkConfigurations(const SphereModel& model, const float* q, std::size_t n,
                                 std::size_t stride, bool stop_at_contact, unsigned char* verdicts,
                                 float* scratch);
// World centres (x, y, z per ball) of every ball at one configuration, from the kernel's
// single-precision forward kinematics.
void placeBalls(const SphereModel& model, const float* q, float* centres, float* scratch);
std::size_t kernelLanes();
const char* kernelTarget();

}  // namespace multigoal::collision::detail
