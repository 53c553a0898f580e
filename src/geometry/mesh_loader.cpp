// Mesh reading through assimp, with exact-position vertex merging.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <vector>

#include "bubbledem/error.hpp"
#include "geometry/mesh.hpp"
#include "geometry/ply_check.hpp"

namespace bubbledem::geometry {
namespace {

uint64_t position_hash(const Eigen::Vector3d& p) {
  uint64_t h = 1469598103934665603ull;
  for (int i = 0; i < 3; ++i) {
    double v = p[i] == 0.0 ? 0.0 : p[i];  // -0 and +0 are one position
    uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  }
  return h ^ (h >> 29);  // the multiply leaves the low bits weak; the table masks them
}

void check_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)  // e.g. a name over 255 characters
    throw InputError("mesh file '" + path + "' cannot be opened: " + ec.message());
  if (!exists) throw InputError("mesh file '" + path + "' does not exist");
  if (!fs::is_regular_file(path, ec)) throw InputError("mesh path '" + path + "' is not a file");
  if (fs::file_size(path, ec) == 0) throw InputError("mesh file '" + path + "' is empty");
  check_ply(path);
}

// True when aiProcess_PreTransformVertices would return the scene unchanged: one mesh, drawn
// once, every node's transform the identity (an STL, a one-object OBJ). That step copies
// every vertex (seconds for a million triangles), so it is skipped then.
bool needs_pretransform(const aiScene& scene) {
  if (scene.mNumMeshes != 1) return true;
  unsigned references = 0;
  std::vector<const aiNode*> stack{scene.mRootNode};
  while (!stack.empty()) {
    const aiNode* node = stack.back();
    stack.pop_back();
    if (!node->mTransformation.IsIdentity()) return true;
    references += node->mNumMeshes;
    for (unsigned i = 0; i < node->mNumChildren; ++i) stack.push_back(node->mChildren[i]);
  }
  return references != 1;
}

void check_faces(const aiScene& scene, const std::string& path) {
  for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
    const aiMesh& m = *scene.mMeshes[i];
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      bool ok = face.mNumIndices > 0 && face.mIndices;
      for (unsigned k = 0; ok && k < face.mNumIndices; ++k) ok = face.mIndices[k] < m.mNumVertices;
      if (!ok) throw InputError("mesh file '" + path + "' has a face with no or out-of-range vertices");
    }
  }
}

const aiScene* read_scene(Assimp::Importer& importer, const std::string& path) {
  // No JoinIdenticalVertices: it compares normals too (so never merges an STL's corners) and
  // is slow on big meshes; we merge by position below.
  // Faces checked before any post-processing: assimp's steps abort the process on a face a
  // reader left empty or out of range (a PLY face list cut short: found by the mesh fuzz target).
  const aiScene* scene = importer.ReadFile(path, 0);
  if (scene) check_faces(*scene, path);
  if (scene) scene = importer.ApplyPostProcessing(aiProcess_Triangulate);
  if (scene && scene->mRootNode && needs_pretransform(*scene))
    scene = importer.ApplyPostProcessing(aiProcess_PreTransformVertices);
  if (!scene)
    throw InputError("cannot read mesh file '" + path + "': " + importer.GetErrorString());
  if (scene->mNumMeshes == 0) throw InputError("mesh file '" + path + "' contains no mesh");
  return scene;
}

// Merges vertices with equal positions (operator==, so -0 == +0), numbered in the order of
// their first appearance: an open-addressing table of vertex ids, linear probing.
class MeshBuilder {
 public:
  MeshBuilder(const std::string& path, size_t max_vertices) : path_(path) {
    size_t n = 16;
    while (n < 2 * max_vertices) n *= 2;
    slots_.assign(n, -1);
    mesh_.vertices.reserve(max_vertices);
  }

  void add(const aiMesh& m) {
    std::vector<int> index(m.mNumVertices);
    for (unsigned i = 0; i < m.mNumVertices; ++i) index[i] = vertex(m.mVertices[i]);
    mesh_.triangles.reserve(mesh_.triangles.size() + m.mNumFaces);
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines bound no volume
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= m.mNumVertices)
          throw InputError("mesh file '" + path_ + "' has a face with a vertex index out of range");
      mesh_.triangles.push_back({index[face.mIndices[0]], index[face.mIndices[1]],
                                 index[face.mIndices[2]]});
    }
  }

  TriangleMesh take() {
    mesh_.vertices.shrink_to_fit();
    return std::move(mesh_);
  }

 private:
  int vertex(const aiVector3D& a) {
    const Eigen::Vector3d p(a.x, a.y, a.z);
    if (!p.allFinite())
      throw InputError("mesh file '" + path_ + "' has a non-finite (NaN or infinite) coordinate");
    const size_t mask = slots_.size() - 1;
    for (size_t s = position_hash(p) & mask;; s = (s + 1) & mask) {
      if (slots_[s] < 0) {
        slots_[s] = static_cast<int>(mesh_.vertices.size());
        mesh_.vertices.push_back(p);
        return slots_[s];
      }
      if (mesh_.vertices[size_t(slots_[s])] == p) return slots_[s];
    }
  }

  std::string path_;
  TriangleMesh mesh_;
  std::vector<int> slots_;
};

}  // namespace

TriangleMesh load_triangle_mesh(const std::string& path) {
  check_file(path);
  Assimp::Importer importer;
  const aiScene* scene = read_scene(importer, path);
  size_t vertices = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) vertices += scene->mMeshes[i]->mNumVertices;
  MeshBuilder builder(path, vertices);
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) builder.add(*scene->mMeshes[i]);
  TriangleMesh mesh = builder.take();
  if (mesh.vertices.empty()) throw InputError("mesh file '" + path + "' has no vertices");
  if (mesh.triangles.empty())
    throw InputError("mesh file '" + path + "' has no faces (only points or lines): a solid "
                     "needs a surface of triangles or polygons");
  return mesh;
}

}  // namespace bubbledem::geometry
