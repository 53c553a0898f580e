// Deterministic Wavefront OBJ output (fixed-precision numbers, '\n' line ends).
#include <cstdio>
#include <fstream>

#include "bubbledem/error.hpp"
#include "geometry/mesh.hpp"

namespace bubbledem::geometry {
namespace {

std::string format_vertex(const Eigen::Vector3d& v, int decimals) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "v %.*f %.*f %.*f\n", decimals, v.x() == 0 ? 0.0 : v.x(),
                decimals, v.y() == 0 ? 0.0 : v.y(), decimals, v.z() == 0 ? 0.0 : v.z());
  return buf;
}

template <class Face>
std::string format_face(const Face& face) {
  std::string line = "f";
  for (int i : face) {
    line += ' ';
    line += std::to_string(i + 1);
  }
  line += '\n';
  return line;
}

}  // namespace

void write_obj(const std::string& path, const TriangleMesh& mesh,
               const std::vector<std::string>& header, int decimals) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError("cannot write mesh file '" + path + "'");
  for (const auto& line : header) out << "# " << line << "\n";
  for (const auto& v : mesh.vertices) out << format_vertex(v, decimals);
  if (!mesh.polygons.empty())
    for (const auto& p : mesh.polygons) out << format_face(p);
  else
    for (const auto& t : mesh.triangles) out << format_face(t);
  if (!out) throw InputError("failed writing mesh file '" + path + "'");
}

}  // namespace bubbledem::geometry
