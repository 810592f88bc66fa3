#pragma once
/// \file
/// \brief Balls that cover a collision primitive tightly: every point of the shape lies in a
/// ball, and no point of any ball lies farther than a stated `protrusion` from the shape. The
/// sphere checker's robot model (collision/sphere_checker.h) is made of them.

#include <vector>

#include "multigoal/collision/shape.h"

namespace multigoal::collision {

/// \brief A ball in some frame.
struct Ball {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// \brief The most balls a mesh's cover may have.
inline constexpr std::size_t kMaxMeshBalls = 1'000'000;

/// \brief Balls, in the shape's frame, whose union contains the shape and lies within
/// `protrusion` metres of it.
///
/// Spheres are their own cover. Capsules: balls of radius sqrt(r^2 + (s/2)^2) on axis points
/// s apart, with s the largest spacing that keeps sqrt(r^2 + (s/2)^2) - r <= protrusion; a
/// point of the capsule lies within r of an axis point, perpendicular to the axis (or at an
/// end point), and within s/2 of a ball centre along it. Boxes, cylinders and cones: the shape's
/// bounding box split in halves along its longest side, recursively; a cell that cannot meet
/// the shape (signed distance of its centre beyond its half-diagonal) is dropped, and a cell is
/// kept with its circumscribed ball once that ball's radius R and the signed distance d of its
/// centre satisfy R + d <= protrusion (the shape holds the ball of radius -d about the centre,
/// so no ball point is farther than R + d from the shape). The cells that remain tile the part
/// of the bounding box that meets the shape, so their balls cover it. Deep cells stay large:
/// the count grows with the surface area over protrusion^2.
///
/// Meshes are their surface (FCL checks them as triangles): the same split of their vertices'
/// bounding box, with the unsigned distance to the nearest triangle for d, so that each kept
/// ball holds a cell that the surface meets and reaches at most `protrusion` past it.
///
/// Capsules take `round_protrusion` instead when it is positive: their balls cost little (one
/// row along the axis), so they can be held much closer than boxes and cylinders.
///
/// Throws InvalidArgument for a protrusion that is not positive and finite, and for a mesh that
/// needs more than kMaxMeshBalls (a mesh metres across at millimetres).
std::vector<Ball> coverShape(const Shape& shape, double protrusion, double round_protrusion = 0.0);

}  // namespace multigoal::collision
