#pragma once
// An indexed triangle mesh in the object frame (mm), and its loader from Wavefront OBJ.

#include <Eigen/Geometry>  // cross products
#include <array>
#include <filesystem>
#include <vector>

#include "kernels/wrench.hpp"

namespace gwsweep {

/// Vertices (mm) and triangles as vertex-index triples. Convention: triangles are
/// counter-clockwise seen from outside, so (b - a) x (c - a) points out of the object.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// Loads an OBJ file (polygons are triangulated), multiplies every vertex by `scale` (> 0), and
/// welds vertices with bit-identical positions so that faces exported with split vertices still
/// share edges. Triangles that use one vertex twice (zero area) are dropped, and so are vertices
/// that no triangle uses. Vertex numbering therefore need not match the file.
/// Throws InputError (engine/formats/input_error.hpp) naming the file when it cannot be read, cannot be
/// parsed, has a face index out of range, a non-finite coordinate, or no triangle.
TriangleMesh load_obj_mesh(const std::filesystem::path& path, double scale = 1.0);

/// Unnormalised area vector (b - a) x (c - a) of triangle `face` (twice the area, outward for a
/// counter-clockwise triangle).
Vec3 triangle_area_vector(const TriangleMesh& mesh, int face);

/// Reverses every triangle's winding, turning an inward-facing mesh outward (or back).
void flip_orientation(TriangleMesh& mesh);

/// Largest distance from `point` to any vertex; 0 for a mesh without vertices.
double max_vertex_distance(const TriangleMesh& mesh, const Vec3& point);

}  // namespace gwsweep
