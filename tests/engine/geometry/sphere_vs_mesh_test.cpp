// The analytic sphere against the same sphere as icosphere meshes of increasing refinement:
// projected points and normals converge, within bounds proven from the mesh's sagitta.
// Also the closed-form sphere projection on its own.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "engine/geometry/embree_scene.hpp"
#include "engine/geometry/sphere_surface.hpp"
#include "tests/support/test_meshes.hpp"

namespace gwsweep {
namespace {

constexpr double kExact = 1e-12;
constexpr double kBoundSlack = 1e-9;  // rounding headroom on the proven bounds, relative to r

TEST(SphereProjection, ClosedForm) {
  const SphereSurface s{Vec3(1, 2, 3), 40.0};
  const auto out = project_onto_sphere(s, Vec3(1, 2, 3) + Vec3(0, 45, 0));
  ASSERT_TRUE(out.has_value());
  EXPECT_LE((out->point - Vec3(1, 42, 3)).norm(), kExact);
  EXPECT_LE((out->inward_normal - Vec3(0, -1, 0)).norm(), kExact);
  EXPECT_NEAR(out->distance, 5.0, kExact);
  EXPECT_EQ(out->face, kNoFace);

  const auto inside = project_onto_sphere(s, Vec3(1, 2, 3) + Vec3(-30, 0, 0));
  ASSERT_TRUE(inside.has_value());
  EXPECT_LE((inside->point - Vec3(-39, 2, 3)).norm(), kExact);
  EXPECT_LE((inside->inward_normal - Vec3(1, 0, 0)).norm(), kExact);
  EXPECT_NEAR(inside->distance, 10.0, kExact);
}

TEST(SphereProjection, MarkerAtCentreHasNoProjection) {
  const SphereSurface s{Vec3(1, 2, 3), 40.0};
  EXPECT_FALSE(project_onto_sphere(s, s.center).has_value());
  EXPECT_FALSE(project_onto_sphere(s, s.center + Vec3(0, 0, 0.5 * kMarkerAtCentreRelTol * 40.0))
                   .has_value());
  EXPECT_TRUE(project_onto_sphere(s, s.center + Vec3(0, 0, 1e-3)).has_value());
}

// Radial gap h of the mesh: r minus the smallest distance from the centre to a face plane. Every
// mesh point has radius in [r - h, r] (faces are chords of the sphere), and the mesh is
// star-shaped about the centre.
double radial_gap(const TriangleMesh& mesh, const Vec3& center, double r) {
  double min_plane = r;
  for (int f = 0; f < static_cast<int>(mesh.triangles.size()); ++f) {
    const Vec3 n = triangle_area_vector(mesh, f).normalized();
    min_plane = std::min(min_plane, (mesh.vertices[mesh.triangles[f][0]] - center).dot(n));
  }
  return r - min_plane;
}

// The brief's sagitta r (1 - cos(beta)) of the largest edge angle beta: never below the gap.
double edge_sagitta(const TriangleMesh& mesh, const Vec3& center, double r) {
  double max_angle = 0.0;
  for (const auto& t : mesh.triangles)
    for (int j = 0; j < 3; ++j) {
      const Vec3 a = (mesh.vertices[t[j]] - center).normalized();
      const Vec3 b = (mesh.vertices[t[(j + 1) % 3]] - center).normalized();
      max_angle = std::max(max_angle, std::acos(std::clamp(a.dot(b), -1.0, 1.0)));
    }
  return r * (1.0 - std::cos(max_angle));
}

// Proven bound on |p_sphere - p_mesh| for a marker at signed offset delta from the surface
// (radius r + delta). Along the marker's ray the mesh has a point q with radius in [r - h, r],
// so |m - p_mesh| <= |m - q|; combining that with radius(p_mesh) in [r - h, r] and maximising
// |p_sphere - p| over the feasible set (convex in the radius deficit, so at an end) gives:
//   outside (delta >= 0): max(h^2, r h (2 delta + h) / (r + delta))
//   inside  (0 < delta' = -delta < r - h): h^2 + r h (2 delta' - h) / (r - delta')   (delta' >= h)
double point_error_bound(double r, double h, double delta) {
  if (delta >= 0) return std::sqrt(std::max(h * h, r * h * (2 * delta + h) / (r + delta)));
  const double d = -delta;
  return std::sqrt(h * h + r * h * std::max(0.0, 2 * d - h) / (r - d));
}

TEST(SphereVersusIcosphere, ProjectionsAndNormalsConverge) {
  const Vec3 center(5, -3, 8);
  const double r = 40.0;
  const SphereSurface sphere{center, r};
  const double offsets[] = {0.0, 5.0, -5.0};

  std::mt19937_64 rng(2024);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Vec3> directions(1500);
  for (Vec3& d : directions) d = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();

  double previous_point_error = INFINITY, previous_normal_error = INFINITY;
  for (int level = 1; level <= 5; ++level) {
    const TriangleMesh mesh = testing::make_icosphere(center, r, level);
    const double h = radial_gap(mesh, center, r);
    EXPECT_LE(h, edge_sagitta(mesh, center, r)) << "level " << level;
    const EmbreeMeshScene scene{TriangleMesh(mesh)};

    double max_point_error = 0.0, max_normal_error = 0.0;
    for (double delta : offsets) {
      const double point_bound = point_error_bound(r, h, delta) + kBoundSlack * r;
      // The face normal is within acos((r - h)/r) of the radius through any point of the face,
      // and that radius within asin(point error / (r - h)) of the sphere's.
      const double normal_bound =
          std::acos((r - h) / r) + std::asin(std::min(1.0, point_bound / (r - h))) + kBoundSlack;
      for (const Vec3& d : directions) {
        const Vec3 m = center + (r + delta) * d;
        const SurfacePoint ps = *project_onto_sphere(sphere, m);
        const SurfacePoint pm = scene.closest_point(m);
        const double point_error = (ps.point - pm.point).norm();
        const double normal_error =
            std::acos(std::clamp(ps.inward_normal.dot(pm.inward_normal), -1.0, 1.0));
        ASSERT_LE(point_error, point_bound) << "level " << level << " delta " << delta;
        ASSERT_LE(normal_error, normal_bound) << "level " << level << " delta " << delta;
        max_point_error = std::max(max_point_error, point_error);
        max_normal_error = std::max(max_normal_error, normal_error);
      }
    }
    std::printf("level %d: h %.4g mm, max point error %.4g mm, max normal error %.4g rad\n", level,
                h, max_point_error, max_normal_error);
    // Each refinement roughly halves the edges: errors must drop strictly.
    EXPECT_LT(max_point_error, previous_point_error) << "level " << level;
    EXPECT_LT(max_normal_error, previous_normal_error) << "level " << level;
    previous_point_error = max_point_error;
    previous_normal_error = max_normal_error;
  }
  // Level 5 (20480 faces, edges about 2 degrees): a fraction of a millimetre, under 2 degrees.
  EXPECT_LT(previous_point_error, 0.2);
  EXPECT_LT(previous_normal_error, 0.035);
}

}  // namespace
}  // namespace gwsweep
