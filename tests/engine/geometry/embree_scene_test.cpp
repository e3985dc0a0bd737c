// Embree closest-point queries against a brute-force scan over every triangle, on random markers
// inside and outside two meshes; exact answers on a box; and concurrent queries.

#include "engine/geometry/embree_scene.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <thread>

#include "engine/geometry/closest_point_triangle.hpp"
#include "engine/geometry/mesh_mass_properties.hpp"
#include "tests/support/test_meshes.hpp"

namespace gwsweep {
namespace {

constexpr double kDistanceTol = 1e-9;  // Embree's answer must be the exact nearest triangle
constexpr double kExact = 1e-12;

struct BruteForce {
  double distance = std::numeric_limits<double>::infinity();
  int face = -1;
};

BruteForce brute_force(const TriangleMesh& mesh, const Vec3& p) {
  BruteForce best;
  for (int f = 0; f < static_cast<int>(mesh.triangles.size()); ++f) {
    const auto& t = mesh.triangles[f];
    const Vec3 x =
        closest_point_on_triangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    const double d = (p - x).norm();
    if (d < best.distance) best = {d, f};
  }
  return best;
}

// Random markers in the mesh's bounding box grown by `margin` on every side: inside and outside.
void expect_matches_brute_force(const TriangleMesh& mesh, double margin, int n, unsigned seed) {
  const EmbreeMeshScene scene{TriangleMesh(mesh)};
  Vec3 lo = mesh.vertices.front(), hi = lo;
  for (const Vec3& v : mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  lo.array() -= margin;
  hi.array() += margin;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const Vec3 m = lo + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(hi - lo);
    const SurfacePoint hit = scene.closest_point(m);
    const BruteForce ref = brute_force(mesh, m);
    ASSERT_NEAR(hit.distance, ref.distance, kDistanceTol) << "marker " << m.transpose();
    EXPECT_NEAR((m - hit.point).norm(), hit.distance, kExact * (1 + hit.distance));

    // The point lies on the reported face, and the normal is that face's inward normal.
    ASSERT_GE(hit.face, 0);
    const auto& t = mesh.triangles[hit.face];
    const Vec3 on_face = closest_point_on_triangle(hit.point, mesh.vertices[t[0]],
                                                   mesh.vertices[t[1]], mesh.vertices[t[2]]);
    EXPECT_LE((on_face - hit.point).norm(), kDistanceTol);
    EXPECT_NEAR(hit.inward_normal.norm(), 1.0, kExact);
    EXPECT_LE((hit.inward_normal + triangle_area_vector(mesh, hit.face).normalized()).norm(),
              kExact);
  }
}

TEST(EmbreeScene, MatchesBruteForceOnRoundedBox) {
  TriangleMesh mesh = load_obj_mesh(testing::source_path("examples/objects/rounded_box.obj"));
  orient_outward(mesh);
  expect_matches_brute_force(mesh, 15.0, 3000, 7);
}

TEST(EmbreeScene, MatchesBruteForceOnOffsetIcosphere) {
  expect_matches_brute_force(testing::make_icosphere(Vec3(120, -40, 75), 25.0, 3), 20.0, 3000, 11);
}

TEST(EmbreeScene, BoxFacesGiveExactPointsAndInwardNormals) {
  const EmbreeMeshScene scene(testing::make_box(Vec3(-30, -20, -15), Vec3(30, 20, 15)));
  struct Case {
    Vec3 marker, point, normal;
  };
  const Case cases[] = {
      {Vec3(35, 3, -2), Vec3(30, 3, -2), Vec3(-1, 0, 0)},   // outside +x
      {Vec3(-1, -24, 4), Vec3(-1, -20, 4), Vec3(0, 1, 0)},  // outside -y
      {Vec3(2, 1, 12), Vec3(2, 1, 15), Vec3(0, 0, -1)},     // inside, nearest +z
      {Vec3(29, 0, 0), Vec3(30, 0, 0), Vec3(-1, 0, 0)},     // inside, nearest +x
  };
  for (const Case& c : cases) {
    const SurfacePoint hit = scene.closest_point(c.marker);
    EXPECT_LE((hit.point - c.point).norm(), kExact) << c.marker.transpose();
    EXPECT_LE((hit.inward_normal - c.normal).norm(), kExact) << c.marker.transpose();
    EXPECT_NEAR(hit.distance, (c.marker - c.point).norm(), kExact);
  }
}

TEST(EmbreeScene, ConcurrentQueriesAgreeWithSequential) {
  const EmbreeMeshScene scene(testing::make_icosphere(Vec3(0, 0, 0), 40.0, 4));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-60.0, 60.0);
  std::vector<Vec3> markers(4000);
  for (Vec3& m : markers) m = Vec3(u(rng), u(rng), u(rng));
  std::vector<SurfacePoint> sequential(markers.size()), parallel(markers.size());
  for (std::size_t i = 0; i < markers.size(); ++i) sequential[i] = scene.closest_point(markers[i]);
  auto work = [&](std::size_t begin, std::size_t step) {
    for (std::size_t i = begin; i < markers.size(); i += step)
      parallel[i] = scene.closest_point(markers[i]);
  };
  std::thread a(work, 0, 2), b(work, 1, 2);
  a.join();
  b.join();
  for (std::size_t i = 0; i < markers.size(); ++i) {
    EXPECT_EQ(parallel[i].face, sequential[i].face);
    EXPECT_EQ(parallel[i].distance, sequential[i].distance);
  }
}

}  // namespace
}  // namespace gwsweep
