#include "engine/geometry/triangle_mesh.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/formats/input_error.hpp"
#include "engine/formats/input_file.hpp"
#include "engine/formats/input_limits.hpp"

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

// The largest OBJ file read (a mesh of some ten million triangles); larger ones are refused
// rather than read into memory.
constexpr std::uintmax_t kMaxObjBytes = std::uintmax_t{512} << 20;

// A whole token as a finite double, or nothing ("nan", "inf", "1e999", "abc" and "1x" are not).
std::optional<double> finite_number(std::string_view token) {
  if (token.size() > 1 && token.front() == '+') token.remove_prefix(1);  // from_chars takes no '+'
  double value = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(value)) return {};
  return value;
}

// A face's vertex reference: i, i/j, i//k or i/j/k with non-zero integers (negative: relative).
bool vertex_reference(std::string_view token) {
  int field = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= token.size(); ++i) {
    if (i < token.size() && token[i] != '/') continue;
    const std::string_view part = token.substr(start, i - start);
    // Only the texture index may be empty (i//k); the position index never is.
    if (!(part.empty() && field == 1)) {
      long value = 0;
      const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
      if (ec != std::errc() || end != part.data() + part.size() || value == 0) return false;
    }
    ++field;
    start = i + 1;
  }
  return field >= 1 && field <= 3;
}

std::vector<std::string_view> tokens_of(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

// Checks the lines tinyobjloader would read leniently (it takes "nan" as 0, accepts "abc", a
// vertex with two coordinates and a face with two vertices): every `v` needs 3 finite
// coordinates (a 4th, w, is allowed), every `f` at least 3 well-formed vertex references.
// Material libraries are never read (gwsweep does not use materials), so `mtllib` is ignored.
void validate_obj_text(const std::filesystem::path& path, const std::string& text) {
  long line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::vector<std::string_view> t = tokens_of(line);
    if (t.empty() || t[0].front() == '#') continue;
    if (t[0] == "v") {
      if (t.size() != 4 && t.size() != 5)
        throw InputError(
            path.string(), static_cast<int>(line_number), "v",
            "a vertex needs 3 coordinates (x y z), got " + std::to_string(t.size() - 1));
      for (std::size_t k = 1; k < t.size(); ++k)
        if (!finite_number(t[k]))
          throw InputError(path.string(), static_cast<int>(line_number), "v",
                           "coordinate " + quoted_for_message(t[k]) + " is not a finite number");
    } else if (t[0] == "f") {
      if (t.size() < 4)
        throw InputError(path.string(), static_cast<int>(line_number), "f",
                         "a face needs at least 3 vertices, got " + std::to_string(t.size() - 1));
      for (std::size_t k = 1; k < t.size(); ++k)
        if (!vertex_reference(t[k]))
          throw InputError(path.string(), static_cast<int>(line_number), "f",
                           "vertex reference " + quoted_for_message(t[k]) +
                               " is not i, i/j, i//k or i/j/k with non-zero integers");
    }
  }
}

// First line of tinyobjloader's (possibly multi-line) message, so our error stays one line.
std::string first_line(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line.empty() ? std::string("unknown parse error") : line;
}

}  // namespace

TriangleMesh load_obj_mesh(const std::filesystem::path& path, double scale) {
  // Read and check the text ourselves: tinyobjloader's messages for a missing file are less clear,
  // it would block on a FIFO, and it accepts malformed numbers and faces silently.
  const std::string text = read_input_text(path, "mesh file", kMaxObjBytes);
  validate_obj_text(path, text);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  // From the text, with no material library: `mtllib` names are never opened.
  if (!reader.ParseFromString(text, std::string(), config))
    throw InputError(path.string(), "cannot parse OBJ: " + first_line(reader.Error()));

  const std::vector<tinyobj::real_t>& coords = reader.GetAttrib().vertices;
  const std::size_t n_positions = coords.size() / 3;

  // Weld bit-identical positions: OBJ exporters often repeat a position per face.
  TriangleMesh mesh;
  std::vector<int> welded_index(n_positions);
  std::map<Vec3, int, PositionLess> index_of;
  for (std::size_t i = 0; i < n_positions; ++i) {
    const Vec3 p = scale * Vec3(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]);
    // Bounded after scaling, so that squared distances and areas stay far from overflow.
    if (!(p.cwiseAbs().maxCoeff() <= input_limits::kMaxCoordinateMm))
      throw InputError(path.string(), "vertex " + std::to_string(i + 1) +
                                          " is beyond +-1e6 mm after scaling " +
                                          "(docs/input-limits.md)");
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
