#include "multigoal/collision/distance_field.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "multigoal/collision/collision_world.h"
#include "multigoal/collision/sphere_cover.h"
#include "multigoal/core/errors.h"

namespace multigoal::collision {
namespace {

/// Signed distance to the box [-h, h] (any dimension).
template <int N>
double boxDistance(const Eigen::Matrix<double, N, 1>& p, const Eigen::Matrix<double, N, 1>& h) {
  const Eigen::Matrix<double, N, 1> q = p.cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

/// Signed distance to the triangle (-r, -l/2), (r, -l/2), (0, l/2) in the (rho, z) plane: the
/// cross-section of FCL's cone (base at z = -l/2, apex at z = +l/2).
double coneDistance(const Eigen::Vector2d& p, double r, double l) {
  const Eigen::Vector2d v[3] = {{-r, -0.5 * l}, {r, -0.5 * l}, {0.0, 0.5 * l}};
  double d = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d a = v[i], b = v[(i + 1) % 3];
    const Eigen::Vector2d e = b - a, w = p - a;
    const double t = std::clamp(w.dot(e) / e.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (w - t * e).norm());
    // The vertices run counter-clockwise: inside is to the left of every edge.
    if (e.x() * w.y() - e.y() * w.x() < 0.0) inside = false;
  }
  return inside ? -d : d;
}

}  // namespace

double signedDistance(const Shape& shape, const Eigen::Vector3d& p) {
  switch (shape.type) {
    case Shape::Type::kSphere:
      return p.norm() - shape.radius;
    case Shape::Type::kBox:
      return boxDistance<3>(p, 0.5 * shape.size);
    case Shape::Type::kCapsule: {
      const double z = std::clamp(p.z(), -0.5 * shape.length, 0.5 * shape.length);
      return (p - Eigen::Vector3d(0.0, 0.0, z)).norm() - shape.radius;
    }
    case Shape::Type::kCylinder:
      return boxDistance<2>(Eigen::Vector2d(p.head<2>().norm(), p.z()),
                            Eigen::Vector2d(shape.radius, 0.5 * shape.length));
    case Shape::Type::kCone:
      return coneDistance(Eigen::Vector2d(p.head<2>().norm(), p.z()), shape.radius, shape.length);
    case Shape::Type::kMesh:
      // Its surface, as FCL checks it: never negative.
      if (!shape.mesh) throw InvalidArgument("signed distance: a mesh shape without its mesh");
      return shape.mesh->distance(p);
  }
  return std::numeric_limits<double>::infinity();
}

DistanceField::DistanceField(const Scene& scene, const std::vector<int>& objects,
                             const Eigen::AlignedBox3d& bounds, double resolution, double band)
    : h_(resolution), band_(band) {
  if (!(resolution > 0.0) || !(band > 0.0)) {
    throw InvalidArgument("distance field: resolution and band must be positive");
  }
  const std::vector<int>& chosen = objects;
  // Where each object's values are computed: its bounding box grown by the band.
  std::vector<Eigen::AlignedBox3d> reach;
  Eigen::AlignedBox3d all;  // empty
  for (int o : chosen) {
    const auto& object = scene.objects.at(static_cast<std::size_t>(o));
    // The shape's box in its own frame, turned into the world and grown by the band.
    const Shape& shape = object.shape;
    Eigen::Vector3d half = Eigen::Vector3d::Constant(shape.boundingRadius());
    switch (shape.type) {
      case Shape::Type::kBox:
        half = 0.5 * shape.size;
        break;
      case Shape::Type::kSphere:
        half.setConstant(shape.radius);
        break;
      case Shape::Type::kCapsule:
        half << shape.radius, shape.radius, 0.5 * shape.length + shape.radius;
        break;
      case Shape::Type::kCylinder:
      case Shape::Type::kCone:
        half << shape.radius, shape.radius, 0.5 * shape.length;
        break;
      case Shape::Type::kMesh:  // the bounding ball's cube
        break;
    }
    const Eigen::Vector3d extent = object.X_WS.linear().cwiseAbs() * half;
    const Eigen::Vector3d c = object.X_WS.translation();
    reach.emplace_back(c - extent - Eigen::Vector3d::Constant(band),
                       c + extent + Eigen::Vector3d::Constant(band));
    all.extend(reach.back());
  }
  const Eigen::AlignedBox3d box = all.intersection(bounds);
  if (box.isEmpty()) return;  // nothing near the robot: the field reads `band` everywhere
  origin_ = box.min();
  for (int a = 0; a < 3; ++a) {
    size_[a] = static_cast<int>(std::ceil(box.sizes()[a] / h_)) + 1;
  }
  values_.assign(static_cast<std::size_t>(size_.prod()), static_cast<float>(band_));
  for (std::size_t n = 0; n < chosen.size(); ++n) {
    const auto& object = scene.objects[static_cast<std::size_t>(chosen[n])];
    const Pose X_SW = object.X_WS.inverse();
    Eigen::Vector3i lo, hi;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max(0, static_cast<int>(std::floor((reach[n].min()[a] - origin_[a]) / h_)));
      hi[a] = std::min(size_[a] - 1,
                       static_cast<int>(std::ceil((reach[n].max()[a] - origin_[a]) / h_)));
    }
    for (int k = lo.z(); k <= hi.z(); ++k) {
      for (int j = lo.y(); j <= hi.y(); ++j) {
        for (int i = lo.x(); i <= hi.x(); ++i) {
          const Eigen::Vector3d p = origin_ + h_ * Eigen::Vector3d(i, j, k);
          const double d = signedDistance(object.shape, X_SW * p);
          float& v = values_[static_cast<std::size_t>((k * size_.y() + j) * size_.x() + i)];
          v = std::min(v, static_cast<float>(std::min(d, band_)));
        }
      }
    }
  }
}

double DistanceField::distance(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  if (gradient != nullptr) gradient->setZero();
  if (values_.empty()) return band_;
  const Eigen::Vector3d u = (p - origin_) / h_;
  int c[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    if (!(u[a] >= 0.0) || u[a] > size_[a] - 1) return band_;  // beyond the grid: far away
    c[a] = std::min(static_cast<int>(u[a]), size_[a] - 2);
    f[a] = u[a] - c[a];
  }
  double v[2][2][2];
  for (int dk = 0; dk < 2; ++dk) {
    for (int dj = 0; dj < 2; ++dj) {
      for (int di = 0; di < 2; ++di) {
        v[dk][dj][di] = static_cast<double>(node(c[0] + di, c[1] + dj, c[2] + dk));
      }
    }
  }
  // Interpolate along x, then y, then z, keeping the partial derivatives.
  double vx[2][2], dx[2][2];
  for (int dk = 0; dk < 2; ++dk) {
    for (int dj = 0; dj < 2; ++dj) {
      vx[dk][dj] = v[dk][dj][0] + f[0] * (v[dk][dj][1] - v[dk][dj][0]);
      dx[dk][dj] = v[dk][dj][1] - v[dk][dj][0];
    }
  }
  double vy[2], dxy[2], dy[2];
  for (int dk = 0; dk < 2; ++dk) {
    vy[dk] = vx[dk][0] + f[1] * (vx[dk][1] - vx[dk][0]);
    dxy[dk] = dx[dk][0] + f[1] * (dx[dk][1] - dx[dk][0]);
    dy[dk] = vx[dk][1] - vx[dk][0];
  }
  const double value = vy[0] + f[2] * (vy[1] - vy[0]);
  if (gradient != nullptr) {
    *gradient = Eigen::Vector3d(dxy[0] + f[2] * (dxy[1] - dxy[0]), dy[0] + f[2] * (dy[1] - dy[0]),
                                vy[1] - vy[0]) /
                h_;
  }
  return value;
}

DistanceField distanceField(const CollisionWorld& world, const DistanceFieldOptions& options) {
  const Scene& scene = world.scene();
  std::vector<char> touched(scene.objects.size(), 0);
  for (const auto& [body, object] : world.allowedContacts()) {
    if (const int o = scene.find(object); o >= 0) touched[static_cast<std::size_t>(o)] = 1;
  }
  std::vector<int> objects;
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    if (!touched[o]) objects.push_back(static_cast<int>(o));
  }
  // The robot's reach from its base (the world origin): the DH lengths plus the farthest body
  // point from the flange.
  const auto& model = world.model();
  double reach = 0.0;
  for (int i = 1; i <= 6; ++i) reach += std::abs(model.a(i)) + std::abs(model.d(i));
  double tool = 0.0;
  for (const auto& body : world.geometry().bodies) {
    if (body.link == 6)
      tool = std::max(tool, body.X_LS.translation().norm() + body.shape.boundingRadius());
  }
  const double r = reach + tool + options.band;
  const Eigen::AlignedBox3d bounds(Eigen::Vector3d::Constant(-r), Eigen::Vector3d::Constant(r));
  return DistanceField(scene, objects, bounds, options.resolution, options.band);
}

std::vector<BodySphere> coveringSpheres(const RobotGeometry& geometry, double spacing) {
  if (!(spacing > 0.0)) throw InvalidArgument("covering spheres: spacing must be positive");
  std::vector<BodySphere> out;
  for (std::size_t b = 0; b < geometry.bodies.size(); ++b) {
    const Body& body = geometry.bodies[b];
    if (body.link <= 0) continue;
    auto add = [&](const Eigen::Vector3d& c_S, double radius) {
      out.push_back({static_cast<int>(b), body.link, body.X_LS * c_S, radius});
    };
    // Cells of a box [-h, h] with at most `step` per side; each ball is a cell's circumball.
    auto cells =
        [&](const Eigen::Vector3d& h, double step,
            const std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&)>& keep) {
          Eigen::Vector3i n;
          Eigen::Vector3d cell;
          for (int a = 0; a < 3; ++a) {
            n[a] = std::max(1, static_cast<int>(std::ceil(2.0 * h[a] / step - 1e-9)));
            cell[a] = 2.0 * h[a] / n[a];
          }
          for (int k = 0; k < n.z(); ++k) {
            for (int j = 0; j < n.y(); ++j) {
              for (int i = 0; i < n.x(); ++i) {
                const Eigen::Vector3d c =
                    -h + cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
                if (keep(c, 0.5 * cell)) add(c, 0.5 * cell.norm());
              }
            }
          }
        };
    const Shape& s = body.shape;
    switch (s.type) {
      case Shape::Type::kSphere:
        add(Eigen::Vector3d::Zero(), s.radius);
        break;
      case Shape::Type::kCapsule: {
        // Balls of radius sqrt(r^2 + (delta/2)^2) on axis points delta apart cover the capsule.
        const double delta = std::min(spacing, s.radius);
        const int n = std::max(1, static_cast<int>(std::ceil(s.length / delta - 1e-9)));
        const double step = s.length / n;
        for (int i = 0; i <= n; ++i) {
          add(Eigen::Vector3d(0.0, 0.0, -0.5 * s.length + i * step),
              std::hypot(s.radius, 0.5 * step));
        }
        break;
      }
      case Shape::Type::kCylinder:
      case Shape::Type::kCone:
        if (s.length >= s.radius) {
          // Long: axial slabs, each covered by the ball about its centre.
          const double delta = std::min(spacing, s.radius);
          const int n = std::max(1, static_cast<int>(std::ceil(s.length / delta - 1e-9)));
          const double step = s.length / n;
          for (int i = 0; i < n; ++i) {
            add(Eigen::Vector3d(0.0, 0.0, -0.5 * s.length + (i + 0.5) * step),
                std::hypot(s.radius, 0.5 * step));
          }
        } else {
          // Flat (a disc): the cells of its bounding box that reach into the disc.
          cells(Eigen::Vector3d(s.radius, s.radius, 0.5 * s.length), spacing,
                [&](const Eigen::Vector3d& c, const Eigen::Vector3d& half) {
                  const Eigen::Vector2d nearest = c.head<2>().cwiseAbs() - half.head<2>();
                  return nearest.cwiseMax(0.0).norm() < s.radius;
                });
        }
        break;
      case Shape::Type::kBox: {
        const double step = std::min(std::max(s.size.minCoeff(), spacing), 2.0 * spacing);
        cells(0.5 * s.size, step,
              [](const Eigen::Vector3d&, const Eigen::Vector3d&) { return true; });
        break;
      }
      case Shape::Type::kMesh:
        // Its surface's cover, no ball reaching more than `spacing` past it.
        for (const Ball& ball : coverShape(s, spacing)) add(ball.centre, ball.radius);
        break;
    }
  }
  return out;
}

}  // namespace multigoal::collision
