#pragma once
// Test helpers: meshes with known geometry (boxes, icospheres) built in memory, and scratch
// files for loader tests. Header-only; not a test itself.

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "engine/geometry/triangle_mesh.hpp"

namespace gwsweep::testing {

/// Axis-aligned box [lo, hi] as 12 outward (counter-clockwise) triangles.
inline TriangleMesh make_box(const Vec3& lo, const Vec3& hi) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                               i & 4 ? hi.z() : lo.z());
  // Each face as a quad (corner bits), counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6},   // -z, +z
                           {0, 1, 5, 4}, {2, 6, 7, 3},   // -y, +y
                           {0, 4, 6, 2}, {1, 3, 7, 5}};  // -x, +x
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

/// Icosphere: the regular icosahedron, each triangle split in four `subdivisions` times, every
/// vertex on the sphere of `radius` about `center`. Outward, counter-clockwise triangles.
inline TriangleMesh make_icosphere(const Vec3& center, double radius, int subdivisions) {
  // Icosahedron vertices (0, +-1, +-phi) and cyclic permutations: edge length 2.
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> unit;
  for (double a : {-1.0, 1.0})
    for (double b : {-phi, phi}) {
      unit.emplace_back(0.0, a, b);
      unit.emplace_back(a, b, 0.0);
      unit.emplace_back(b, 0.0, a);
    }
  // Its faces are exactly the vertex triples at mutual distance 2; orient each outward.
  std::vector<std::array<int, 3>> faces;
  auto is_edge = [&](int i, int j) { return std::abs((unit[i] - unit[j]).norm() - 2.0) < 1e-9; };
  for (int i = 0; i < 12; ++i)
    for (int j = i + 1; j < 12; ++j)
      for (int k = j + 1; k < 12; ++k)
        if (is_edge(i, j) && is_edge(j, k) && is_edge(i, k)) {
          const Vec3 n = (unit[j] - unit[i]).cross(unit[k] - unit[i]);
          faces.push_back(n.dot(unit[i] + unit[j] + unit[k]) > 0 ? std::array{i, j, k}
                                                                 : std::array{i, k, j});
        }
  for (Vec3& v : unit) v.normalize();

  // Split each triangle into four; midpoints shared between neighbours, pushed to the sphere.
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      if (auto it = midpoint.find(key); it != midpoint.end()) return it->second;
      unit.push_back((unit[a] + unit[b]).normalized());
      return midpoint[key] = static_cast<int>(unit.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& [a, b, c] : faces) {
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      finer.push_back({a, ab, ca});
      finer.push_back({b, bc, ab});
      finer.push_back({c, ca, bc});
      finer.push_back({ab, bc, ca});
    }
    faces = std::move(finer);
  }
  TriangleMesh mesh;
  for (const Vec3& u : unit) mesh.vertices.push_back(center + radius * u);
  mesh.triangles = std::move(faces);
  return mesh;
}

/// Removes the scratch directories when the test program exits normally.
struct ScratchCleanup {
  std::vector<std::filesystem::path> dirs;
  ~ScratchCleanup() {
    std::error_code ignored;
    for (const auto& d : dirs) std::filesystem::remove_all(d, ignored);
  }
};
inline ScratchCleanup& scratch_cleanup() {
  static ScratchCleanup cleanup;
  return cleanup;
}

/// A fresh, empty directory for one test's scratch files, named by test and process so that
/// concurrent runs do not share it; removed at exit.
inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = "gwsweep_objtest_" + std::string(info->test_suite_name()) + "_" +
                           info->name() + "_" + std::to_string(::getpid());
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  scratch_cleanup().dirs.push_back(dir);
  return dir;
}

/// Writes `text` to dir/name and returns the path.
inline std::filesystem::path write_file(const std::filesystem::path& dir, const std::string& name,
                                        const std::string& text) {
  const std::filesystem::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// The mesh as OBJ text (1-based indices).
inline std::string obj_text(const TriangleMesh& mesh) {
  std::string out;
  char line[128];
  for (const Vec3& v : mesh.vertices) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
    out += line;
  }
  for (const auto& t : mesh.triangles) {
    std::snprintf(line, sizeof line, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
    out += line;
  }
  return out;
}

/// Path of a file in the source tree.
inline std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(GWSWEEP_SOURCE_DIR) / relative;
}

}  // namespace gwsweep::testing
