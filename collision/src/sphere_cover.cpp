#include "multigoal/collision/sphere_cover.h"

#include <cmath>

#include "multigoal/collision/distance_field.h"
#include "multigoal/core/errors.h"

namespace multigoal::collision {
namespace {

void splitCells(const Shape& shape, const Eigen::Vector3d& centre, const Eigen::Vector3d& half,
                double protrusion, std::vector<Ball>& out) {
  const double radius = half.norm();
  const double d = signedDistance(shape, centre);
  if (d > radius) return;  // no point of the cell is in the shape
  if (radius + d <= protrusion) {
    out.push_back({centre, radius});
    return;
  }
  int axis = 0;
  half.maxCoeff(&axis);
  Eigen::Vector3d h = half;
  h[axis] *= 0.5;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  offset[axis] = h[axis];
  splitCells(shape, centre - offset, h, protrusion, out);
  splitCells(shape, centre + offset, h, protrusion, out);
}

}  // namespace

std::vector<Ball> coverShape(const Shape& shape, double protrusion, double round_protrusion) {
  if (round_protrusion <= 0.0) round_protrusion = protrusion;
  if (!(protrusion > 0.0) || !std::isfinite(protrusion) || !std::isfinite(round_protrusion)) {
    throw InvalidArgument("sphere cover: protrusion must be positive and finite");
  }
  std::vector<Ball> out;
  switch (shape.type) {
    case Shape::Type::kSphere:
      out.push_back({Eigen::Vector3d::Zero(), shape.radius});
      break;
    case Shape::Type::kCapsule: {
      const double r = shape.radius;
      const double e = round_protrusion;
      const double spacing = 2.0 * std::sqrt((r + e) * (r + e) - r * r);
      const int n = std::max(1, static_cast<int>(std::ceil(shape.length / spacing - 1e-9)));
      const double step = shape.length / n;
      for (int i = 0; i <= n; ++i) {
        out.push_back(
            {Eigen::Vector3d(0.0, 0.0, -0.5 * shape.length + i * step), std::hypot(r, 0.5 * step)});
      }
      break;
    }
    case Shape::Type::kBox:
      splitCells(shape, Eigen::Vector3d::Zero(), 0.5 * shape.size, protrusion, out);
      break;
    case Shape::Type::kCone:
      splitCells(shape, Eigen::Vector3d::Zero(),
                 Eigen::Vector3d(shape.radius, shape.radius, 0.5 * shape.length), protrusion, out);
      break;
    case Shape::Type::kCylinder: {
      // Long cylinders: a row of axis balls of radius rho = sqrt(r^2 + (s/2)^2) through the
      // middle, each covering its slab of thickness s, kept at least rho - protrusion from the
      // flat ends; the cells of the split cover the two end slabs that remain.
      const double r = shape.radius, half = 0.5 * shape.length;
      const double spacing = 2.0 * std::sqrt((r + protrusion) * (r + protrusion) - r * r);
      const double rho = std::hypot(r, 0.5 * spacing);
      const double reach = half - (rho - protrusion) + 0.5 * spacing;  // |z| the row covers
      const int n = static_cast<int>(std::floor(2.0 * reach / spacing));
      if (n >= 4) {
        const double covered = 0.5 * n * spacing;  // the row covers |z| <= covered <= reach
        for (int i = 0; i < n; ++i) {
          out.push_back({Eigen::Vector3d(0.0, 0.0, -covered + (i + 0.5) * spacing), rho});
        }
        const double end = 0.5 * (half - covered);  // half thickness of an end slab
        for (double sign : {-1.0, 1.0}) {
          splitCells(shape, Eigen::Vector3d(0.0, 0.0, sign * (half - end)),
                     Eigen::Vector3d(r, r, end), protrusion, out);
        }
      } else {
        splitCells(shape, Eigen::Vector3d::Zero(), Eigen::Vector3d(r, r, half), protrusion, out);
      }
      break;
    }
  }
  return out;
}

}  // namespace multigoal::collision
