#include "multigoal/collision/triangle_mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>

#include "multigoal/collision/shape.h"
#include "multigoal/core/errors.h"

namespace multigoal::collision {

void TriangleMesh::check() const {
  const std::string where = source.empty() ? std::string("mesh") : messageText(source);
  if (triangles.empty()) throw InvalidArgument(where + ": no triangles");
  for (const auto& v : vertices) {
    if (!(v.cwiseAbs().maxCoeff() <= kMaxExtent)) {
      throw InvalidArgument(where + ": a vertex is not finite or beyond 1000 m");
    }
  }
  const int n = static_cast<int>(vertices.size());
  for (const auto& t : triangles) {
    for (int i : t) {
      if (i < 0 || i >= n) throw InvalidArgument(where + ": a triangle names a missing vertex");
    }
  }
}

double TriangleMesh::boundingRadius() const {
  double r = 0.0;
  for (const auto& v : vertices) r = std::max(r, v.norm());
  return r;
}

// The closest point of a triangle to p, by the Voronoi regions of its vertices, edges and face
// (Ericson, Real-Time Collision Detection, 2005, section 5.1.5).
double TriangleMesh::distance(std::size_t t, const Eigen::Vector3d& p) const {
  const auto& tri = triangles[t];
  const Eigen::Vector3d& a = vertices[static_cast<std::size_t>(tri[0])];
  const Eigen::Vector3d& b = vertices[static_cast<std::size_t>(tri[1])];
  const Eigen::Vector3d& c = vertices[static_cast<std::size_t>(tri[2])];
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return (ap - v * ab).norm();
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return (ap - w * ac).norm();
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (bp - w * (c - b)).norm();
  }
  const double sum = va + vb + vc;
  if (!(std::abs(sum) > 0.0)) {
    // A degenerate triangle (its corners on a line): the nearest of its three edges.
    auto segment = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& w) {
      const Eigen::Vector3d e = w - u;
      const double l2 = e.squaredNorm();
      const double s = l2 > 0.0 ? std::clamp((p - u).dot(e) / l2, 0.0, 1.0) : 0.0;
      return (p - u - s * e).norm();
    };
    return std::min({segment(a, b), segment(b, c), segment(c, a)});
  }
  const double v = vb / sum, w = vc / sum;
  return (ap - v * ab - w * ac).norm();
}

double TriangleMesh::distance(const Eigen::Vector3d& p) const {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < triangles.size(); ++t) d = std::min(d, distance(t, p));
  return d;
}

std::shared_ptr<const TriangleMesh> loadTriangleMesh(const std::string& path,
                                                     const Eigen::Vector3d& scale) {
  const std::string where = messageText(path);
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw DataError(where + ": no such mesh file");
  if (!(scale.cwiseAbs().minCoeff() > 0.0) || !(scale.cwiseAbs().maxCoeff() <= kMaxExtent)) {
    throw DataError(where + ": mesh scale must be non-zero and finite");
  }
  // The formats robot descriptions use; assimp reads dozens more, none of which a URDF needs.
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".stl" && extension != ".dae" && extension != ".obj" && extension != ".ply") {
    throw DataError(where + ": not a mesh format read here (STL, COLLADA .dae, OBJ, PLY)");
  }
  Assimp::Importer importer;
  // Points and lines are dropped: a collision mesh is its triangles.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // A URDF's mesh is in its link's frame as written: a COLLADA file's up axis is not turned.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                  aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw DataError(where + ": cannot read the mesh (" + messageText(importer.GetErrorString()) +
                    ")");
  }
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = path;
  // Every node's meshes, placed by the node's transform relative to the root (COLLADA files
  // put their geometry under transformed nodes; STL has one mesh at the root).
  struct Item {
    const aiNode* node;
    aiMatrix4x4 X;
  };
  std::vector<Item> todo{{scene->mRootNode, scene->mRootNode->mTransformation}};
  while (!todo.empty()) {
    const Item item = todo.back();
    todo.pop_back();
    for (unsigned k = 0; k < item.node->mNumMeshes; ++k) {
      if (item.node->mMeshes[k] >= scene->mNumMeshes)
        throw DataError(where + ": a node names a missing mesh");
      const aiMesh* m = scene->mMeshes[item.node->mMeshes[k]];
      if (mesh->triangles.size() + m->mNumFaces > kMaxTriangles) {
        throw DataError(where + ": more than " + std::to_string(kMaxTriangles) + " triangles");
      }
      const int first = static_cast<int>(mesh->vertices.size());
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const aiVector3D p = item.X * m->mVertices[v];
        mesh->vertices.emplace_back(scale.x() * static_cast<double>(p.x),
                                    scale.y() * static_cast<double>(p.y),
                                    scale.z() * static_cast<double>(p.z));
      }
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        const aiFace& face = m->mFaces[f];
        if (face.mNumIndices != 3) continue;
        mesh->triangles.push_back({first + static_cast<int>(face.mIndices[0]),
                                   first + static_cast<int>(face.mIndices[1]),
                                   first + static_cast<int>(face.mIndices[2])});
      }
    }
    for (unsigned c = 0; c < item.node->mNumChildren; ++c) {
      const aiNode* child = item.node->mChildren[c];
      todo.push_back({child, item.X * child->mTransformation});
    }
  }
  if (mesh->triangles.empty()) throw DataError(where + ": the mesh has no triangles");
  try {
    mesh->check();
  } catch (const InvalidArgument& e) {
    throw DataError(e.what());
  }
  return mesh;
}

}  // namespace multigoal::collision
