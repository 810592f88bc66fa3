#include "multigoal/collision/sphere_cover.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>

#include "multigoal/collision/distance_field.h"
#include "multigoal/core/errors.h"

#include <Eigen/Geometry>

namespace multigoal::collision {
namespace {

// A cell's two halves across its longest side: their half sizes, and the offset of their
// centres from the cell's (minus, plus).
struct Halves {
  Eigen::Vector3d half, offset;
};
Halves halves(const Eigen::Vector3d& half) {
  int axis = 0;
  half.maxCoeff(&axis);
  Halves out{half, Eigen::Vector3d::Zero()};
  out.half[axis] *= 0.5;
  out.offset[axis] = out.half[axis];
  return out;
}

void splitCells(const Shape& shape, const Eigen::Vector3d& centre, const Eigen::Vector3d& half,
                double protrusion, std::vector<Ball>& out) {
  const double radius = half.norm();
  const double d = signedDistance(shape, centre);
  if (d > radius) return;  // no point of the cell is in the shape
  if (radius + d <= protrusion) {
    out.push_back({centre, radius});
    return;
  }
  const Halves h = halves(half);
  splitCells(shape, centre - h.offset, h.half, protrusion, out);
  splitCells(shape, centre + h.offset, h.half, protrusion, out);
}

// The mesh's surface: cells of its bounding box split as splitCells does, with the unsigned
// distance to the nearest triangle. Each cell holds the triangles whose boxes meet its own box
// grown by its circumradius r: every triangle within r of its centre (the ball of radius r
// lies in that grown box), so its nearest distance is exact whenever it is at most r, which is
// all that its decisions need. A child's grown box lies inside its parent's (a smaller box,
// a smaller radius), so the parent's list holds the child's. A triangle's bounding ball spares
// the exact distance of most of them.
struct MeshCells {
  const TriangleMesh& mesh;
  std::vector<Eigen::AlignedBox3d> box;      // per triangle
  std::vector<Eigen::Vector3d> ball_centre;  // its vertices' centroid
  std::vector<double> ball_radius;           // and the farthest vertex from it
  double protrusion;
  std::vector<Ball>& out;

  void split(const Eigen::Vector3d& centre, const Eigen::Vector3d& half,
             const std::vector<std::size_t>& candidates) const {
    const double radius = half.norm();
    const Eigen::Vector3d reach = half + Eigen::Vector3d::Constant(radius);
    const Eigen::AlignedBox3d grown(centre - reach, centre + reach);
    double d = std::numeric_limits<double>::infinity();
    std::vector<std::size_t> mine;
    mine.reserve(candidates.size());
    for (std::size_t t : candidates) {
      if (!grown.intersects(box[t])) continue;
      mine.push_back(t);
      if ((ball_centre[t] - centre).norm() - ball_radius[t] >= d) continue;  // not nearer
      d = std::min(d, mesh.distance(t, centre));
    }
    if (d > radius) return;  // no triangle meets the cell
    if (radius + d <= protrusion) {
      if (out.size() >= kMaxMeshBalls) {
        throw InvalidArgument("sphere cover: mesh " + messageText(mesh.source) +
                              " needs more than " + std::to_string(kMaxMeshBalls) +
                              " balls at protrusion " + std::to_string(protrusion) + " m");
      }
      out.push_back({centre, radius});
      return;
    }
    const Halves h = halves(half);
    split(centre - h.offset, h.half, mine);
    split(centre + h.offset, h.half, mine);
  }
};

std::vector<Ball> splitMesh(const TriangleMesh& mesh, double protrusion) {
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  std::vector<std::size_t> all(mesh.triangles.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  // A flat mesh has a zero-thickness box: its cells get a hair of depth to split in.
  const Eigen::Vector3d half = (0.5 * box.sizes()).cwiseMax(1e-9);
  std::vector<Ball> out;
  MeshCells cells{mesh, {}, {}, {}, protrusion, out};
  for (const auto& t : mesh.triangles) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    Eigen::AlignedBox3d b;
    for (int i : t) {
      c += mesh.vertices[static_cast<std::size_t>(i)];
      b.extend(mesh.vertices[static_cast<std::size_t>(i)]);
    }
    c /= 3.0;
    cells.box.push_back(b);
    double r = 0.0;
    for (int i : t) r = std::max(r, (mesh.vertices[static_cast<std::size_t>(i)] - c).norm());
    cells.ball_centre.push_back(c);
    cells.ball_radius.push_back(r);
  }
  cells.split(box.center(), half, all);
  return out;
}

// A mesh's cover, computed once per mesh and protrusion (a world is built per query, and a
// tool's meshes hold tens of thousands of triangles); entries of meshes gone are dropped.
std::vector<Ball> coverMesh(const std::shared_ptr<const TriangleMesh>& mesh, double protrusion) {
  struct Entry {
    std::weak_ptr<const TriangleMesh> mesh;
    double protrusion;
    std::vector<Ball> balls;
  };
  static std::mutex mutex;
  static std::vector<Entry> covers;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (const Entry& e : covers) {
      if (e.protrusion == protrusion && e.mesh.lock() == mesh) return e.balls;
    }
  }
  std::vector<Ball> balls = splitMesh(*mesh, protrusion);
  const std::lock_guard<std::mutex> lock(mutex);
  covers.erase(
      std::remove_if(covers.begin(), covers.end(), [](const Entry& e) { return e.mesh.expired(); }),
      covers.end());
  covers.push_back({mesh, protrusion, balls});
  return balls;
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
    case Shape::Type::kMesh:
      if (!shape.mesh) throw InvalidArgument("sphere cover: a mesh shape without its mesh");
      out = coverMesh(shape.mesh, protrusion);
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
