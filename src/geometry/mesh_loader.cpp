// Mesh reading through assimp, with exact-position vertex merging.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <unordered_map>

#include "bubbledem/error.hpp"
#include "bubbledem/geometry/mesh.hpp"

namespace bubbledem::geometry {
namespace {

struct PositionHash {
  size_t operator()(const Eigen::Vector3d& p) const {
    size_t h = 1469598103934665603ull;
    for (int i = 0; i < 3; ++i) {
      double v = p[i] == 0.0 ? 0.0 : p[i];  // -0 and +0 are one position
      uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return h;
  }
};

void check_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError("mesh file '" + path + "' does not exist");
  if (!fs::is_regular_file(path, ec)) throw InputError("mesh path '" + path + "' is not a file");
  if (fs::file_size(path, ec) == 0) throw InputError("mesh file '" + path + "' is empty");
}

const aiScene* read_scene(Assimp::Importer& importer, const std::string& path) {
  // No JoinIdenticalVertices: it compares normals too (so never merges an STL's corners) and
  // is slow on big meshes; we merge by position below.
  const unsigned flags = aiProcess_Triangulate | aiProcess_PreTransformVertices;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (!scene)
    throw InputError("cannot read mesh file '" + path + "': " + importer.GetErrorString());
  if (scene->mNumMeshes == 0) throw InputError("mesh file '" + path + "' contains no mesh");
  return scene;
}

class MeshBuilder {
 public:
  explicit MeshBuilder(const std::string& path) : path_(path) {}

  void add(const aiMesh& m) {
    std::vector<int> index(m.mNumVertices);
    for (unsigned i = 0; i < m.mNumVertices; ++i) index[i] = vertex(m.mVertices[i]);
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines bound no volume
      mesh_.triangles.push_back({index[face.mIndices[0]], index[face.mIndices[1]],
                                 index[face.mIndices[2]]});
    }
  }

  TriangleMesh take() { return std::move(mesh_); }

 private:
  int vertex(const aiVector3D& a) {
    const Eigen::Vector3d p(a.x, a.y, a.z);
    if (!p.allFinite())
      throw InputError("mesh file '" + path_ + "' has a non-finite (NaN or infinite) coordinate");
    auto [it, inserted] = ids_.try_emplace(p, static_cast<int>(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.push_back(p);
    return it->second;
  }

  std::string path_;
  TriangleMesh mesh_;
  std::unordered_map<Eigen::Vector3d, int, PositionHash> ids_;
};

}  // namespace

TriangleMesh load_triangle_mesh(const std::string& path) {
  check_file(path);
  Assimp::Importer importer;
  const aiScene* scene = read_scene(importer, path);
  MeshBuilder builder(path);
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) builder.add(*scene->mMeshes[i]);
  TriangleMesh mesh = builder.take();
  if (mesh.vertices.empty()) throw InputError("mesh file '" + path + "' has no vertices");
  return mesh;
}

}  // namespace bubbledem::geometry
