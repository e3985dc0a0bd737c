#include "engine/geometry/mesh_mass_properties.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>
#include <vector>

namespace gwsweep {

MeshMassProperties mass_properties(const TriangleMesh& mesh) {
  // Apex at the vertex mean: small coordinates keep the triple products free of cancellation
  // for meshes far from the origin.
  Vec3 apex = Vec3::Zero();
  for (const Vec3& v : mesh.vertices) apex += v;
  if (!mesh.vertices.empty()) apex /= static_cast<double>(mesh.vertices.size());

  // Each triangle spans a tetrahedron with the apex: signed volume a.(b x c)/6, centroid at the
  // mean of its four corners. Summing them is the divergence theorem for volume and moment.
  double six_volume = 0.0;
  Vec3 moment = Vec3::Zero();  // sum of 6 v_t (a + b + c), relative to the apex
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - apex;
    const Vec3 b = mesh.vertices[t[1]] - apex;
    const Vec3 c = mesh.vertices[t[2]] - apex;
    const double six_vt = a.dot(b.cross(c));
    six_volume += six_vt;
    moment += six_vt * (a + b + c);
  }
  MeshMassProperties out;
  out.volume = six_volume / 6.0;
  out.centroid = apex + moment / (4.0 * six_volume);
  return out;
}

namespace {

// Every directed edge of every triangle, sorted, so that equal edges are neighbours.
std::vector<std::pair<int, int>> sorted_directed_edges(const TriangleMesh& mesh) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (int j = 0; j < 3; ++j) edges.emplace_back(t[j], t[(j + 1) % 3]);
  std::sort(edges.begin(), edges.end());
  return edges;
}

std::string describe_edge(const TriangleMesh& mesh, std::pair<int, int> e, const char* problem) {
  const Vec3& a = mesh.vertices[e.first];
  const Vec3& b = mesh.vertices[e.second];
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "edge (%g, %g, %g)-(%g, %g, %g) %s", a.x(), a.y(), a.z(),
                b.x(), b.y(), b.z(), problem);
  return buffer;
}

constexpr const char* kSameDirection =
    "is traversed twice in the same direction (inconsistent orientation or more than two "
    "triangles on one edge)";

}  // namespace

std::optional<std::string> orientation_defect(const TriangleMesh& mesh) {
  const auto edges = sorted_directed_edges(mesh);
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i - 1] == edges[i]) return describe_edge(mesh, edges[i], kSameDirection);
  return std::nullopt;
}

std::optional<std::string> closure_defect(const TriangleMesh& mesh) {
  // Same-direction duplicates first: a flipped triangle also leaves reverses missing, and the
  // duplicate is the more telling report.
  const auto edges = sorted_directed_edges(mesh);
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i - 1] == edges[i]) return describe_edge(mesh, edges[i], kSameDirection);
  // With no duplicates, each edge closes when its reverse occurs (then exactly once).
  for (const auto& e : edges)
    if (!std::binary_search(edges.begin(), edges.end(), std::pair(e.second, e.first)))
      return describe_edge(mesh, e, "belongs to only one triangle (a hole or boundary)");
  return std::nullopt;
}

MeshMassProperties orient_outward(TriangleMesh& mesh) {
  MeshMassProperties props = mass_properties(mesh);
  if (props.volume < 0.0) {
    flip_orientation(mesh);
    props.volume = -props.volume;  // the centroid is unchanged by flipping
  }
  return props;
}

}  // namespace gwsweep
