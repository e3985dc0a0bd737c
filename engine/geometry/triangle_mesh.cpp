#include "engine/geometry/triangle_mesh.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "engine/formats/input_error.hpp"

namespace gwsweep {

namespace {

// Bit-exact key for welding: positions compare equal only when all three doubles are equal.
struct PositionLess {
  bool operator()(const Vec3& a, const Vec3& b) const {
    if (a.x() != b.x()) return a.x() < b.x();
    if (a.y() != b.y()) return a.y() < b.y();
    return a.z() < b.z();
  }
};

// First line of tinyobjloader's (possibly multi-line) message, so our error stays one line.
std::string first_line(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line.empty() ? std::string("unknown parse error") : line;
}

}  // namespace

TriangleMesh load_obj_mesh(const std::filesystem::path& path, double scale) {
  // Check readability ourselves: tinyobjloader's message for a missing file is less clear.
  {
    std::ifstream probe(path);
    if (!probe) throw InputError(path.string(), "cannot open mesh file");
  }
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = path.parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path.string(), config))
    throw InputError(path.string(), "cannot parse OBJ: " + first_line(reader.Error()));

  const std::vector<tinyobj::real_t>& coords = reader.GetAttrib().vertices;
  const std::size_t n_positions = coords.size() / 3;

  // Weld bit-identical positions: OBJ exporters often repeat a position per face.
  TriangleMesh mesh;
  std::vector<int> welded_index(n_positions);
  std::map<Vec3, int, PositionLess> index_of;
  for (std::size_t i = 0; i < n_positions; ++i) {
    const Vec3 p = scale * Vec3(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]);
    if (!p.allFinite())
      throw InputError(path.string(), "vertex " + std::to_string(i + 1) + " is not finite");
    auto [it, inserted] = index_of.emplace(p, static_cast<int>(mesh.vertices.size()));
    if (inserted) mesh.vertices.push_back(p);
    welded_index[i] = it->second;
  }

  // Collect triangles of every shape; triangulation made every face a triangle.
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& indices = shape.mesh.indices;
    for (std::size_t k = 0; k + 2 < indices.size(); k += 3) {
      std::array<int, 3> tri{};
      for (int j = 0; j < 3; ++j) {
        const int v = indices[k + j].vertex_index;
        if (v < 0 || static_cast<std::size_t>(v) >= n_positions)
          throw InputError(path.string(),
                           "shape '" + shape.name + "' has a face index out of range");
        tri[j] = welded_index[v];
      }
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
      mesh.triangles.push_back(tri);
    }
  }
  if (mesh.triangles.empty()) throw InputError(path.string(), "mesh has no triangle");

  // Drop vertices no triangle uses: they are not surface, and would inflate the torque scale.
  std::vector<int> compact_index(mesh.vertices.size(), -1);
  std::vector<Vec3> used;
  for (auto& t : mesh.triangles)
    for (int& v : t) {
      if (compact_index[v] < 0) {
        compact_index[v] = static_cast<int>(used.size());
        used.push_back(mesh.vertices[v]);
      }
      v = compact_index[v];
    }
  mesh.vertices = std::move(used);
  return mesh;
}

Vec3 triangle_area_vector(const TriangleMesh& mesh, int face) {
  const auto& t = mesh.triangles[face];
  const Vec3& a = mesh.vertices[t[0]];
  return (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
}

void flip_orientation(TriangleMesh& mesh) {
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

double max_vertex_distance(const TriangleMesh& mesh, const Vec3& point) {
  double best = 0.0;
  for (const Vec3& v : mesh.vertices) best = std::max(best, (v - point).norm());
  return best;
}

}  // namespace gwsweep
