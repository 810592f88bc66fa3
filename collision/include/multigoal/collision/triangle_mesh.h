#pragma once
/// \file
/// \brief A triangle mesh as a collision body: the surface of a link's mesh (an STL, a COLLADA
/// file, anything assimp reads), in the frame of the shape that holds it. FCL checks it as the
/// triangle soup it is; the sphere checker covers its surface with balls (sphere_cover.h).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace multigoal::collision {

/// \brief Vertices (m) and triangles (three vertex indices each). Constructed whole by
/// loadTriangleMesh or from arrays; the invariant (at least one triangle, every index in range,
/// every coordinate finite and within kMaxExtent) is checked by `check`.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::string source;  ///< The file it was read from ("" if built in memory), for messages.

  /// \brief Throws InvalidArgument naming `source` when the invariant does not hold.
  void check() const;
  /// \brief Largest distance of a vertex from the origin (the frame of the shape).
  double boundingRadius() const;
  /// \brief Unsigned distance from `p` to the nearest point of triangle `t`.
  double distance(std::size_t t, const Eigen::Vector3d& p) const;
  /// \brief Unsigned distance from `p` to the surface (every triangle; linear in their number).
  double distance(const Eigen::Vector3d& p) const;
};

/// \brief The most triangles a mesh file may hold (a fine gripper mesh has 40,000).
inline constexpr std::size_t kMaxTriangles = 2'000'000;

/// \brief Reads a mesh file with assimp (triangulated, identical vertices joined), every vertex
/// scaled per axis by `scale` (URDF's `<mesh scale>`). Throws DataError "FILE: ..." when the
/// file is missing, not STL, COLLADA, OBJ or PLY, cannot be read, has no triangles or more
/// than kMaxTriangles.
std::shared_ptr<const TriangleMesh> loadTriangleMesh(
    const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace multigoal::collision
