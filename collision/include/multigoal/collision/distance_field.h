#pragma once
/// \file
/// \brief A signed distance field of a scene on a regular grid, and the robot's bodies as
/// covering spheres: CHOMP's obstacle representation (Zucker et al. 2013), which makes the
/// distance of a body point a trilinear lookup (tens of nanoseconds) instead of an FCL
/// broadphase query (tens of microseconds on the vine scenes).
///
/// Grid values are the exact signed distances of the scene's primitives at the grid nodes
/// (box, sphere, cylinder, capsule and cone in closed form, the minimum over the objects),
/// inside a band around each object; beyond the band the field reads `band`, with zero
/// gradient. Between nodes the field is the trilinear interpolant: for a distance function
/// (1-Lipschitz, curvature 1/rho at distance rho from a convex object) its error is at most
/// about h^2 / (8 rho) away from the objects, and at most h/2 anywhere.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "multigoal/collision/robot_geometry.h"
#include "multigoal/collision/scene.h"

namespace multigoal::collision {

class CollisionWorld;

/// \brief Signed distance (m, negative inside) from a point in the shape's frame to the shape.
double signedDistance(const Shape& shape, const Eigen::Vector3d& p_S);

class DistanceField {
 public:
  /// \brief The field of `objects` of `scene` (indices) on a grid of spacing `resolution` over
  /// `bounds` (clipped to the objects' bounding boxes grown by `band`). With no objects, or
  /// none near `bounds`, it reads `band` everywhere.
  DistanceField(const Scene& scene, const std::vector<int>& objects,
                const Eigen::AlignedBox3d& bounds, double resolution, double band);

  /// \brief Interpolated signed distance at p (world frame) and, when given, its gradient.
  double distance(const Eigen::Vector3d& p_W, Eigen::Vector3d* gradient = nullptr) const;

  double resolution() const { return h_; }
  double band() const { return band_; }
  /// \brief Grid nodes per axis (0 for an empty field).
  Eigen::Vector3i size() const { return size_; }
  const Eigen::Vector3d& origin() const { return origin_; }

 private:
  float node(int i, int j, int k) const {
    return values_[static_cast<std::size_t>((k * size_.y() + j) * size_.x() + i)];
  }

  double h_;
  double band_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i size_ = Eigen::Vector3i::Zero();
  std::vector<float> values_;
};

/// \brief Options of distanceField().
struct DistanceFieldOptions {
  double resolution = 0.015;  ///< Grid spacing (m).
  double band = 0.15;         ///< Exact values up to this clearance (m).
};

/// \brief The field of a collision world's scene over the robot's reach. Objects that some
/// robot body may touch (allowed contacts: the cane being cut) are left out, for every body:
/// the field is one for all bodies, so a result must still pass the world's exact checks.
DistanceField distanceField(const CollisionWorld& world, const DistanceFieldOptions& options = {});

/// \brief A ball that moves with a robot link. The balls of a body cover it (every point of the
/// body lies in one of them), so a body clears an obstacle by at least the smallest clearance
/// of its balls.
struct BodySphere {
  int body = 0;  ///< Index into RobotGeometry::bodies.
  int link = 0;
  Eigen::Vector3d centre_L = Eigen::Vector3d::Zero();  ///< In the link frame.
  double radius = 0.0;
};

/// \brief Covering balls for every moving body (link > 0), centres at most `spacing` apart
/// along a body's long directions: a capsule's axis, a cylinder's axis and, for flat
/// cylinders (discs), a grid over the disc; a box's cells.
std::vector<BodySphere> coveringSpheres(const RobotGeometry& geometry, double spacing = 0.02);

}  // namespace multigoal::collision
