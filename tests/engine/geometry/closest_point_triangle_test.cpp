// Closest point on a triangle: exact answers in each Voronoi region, degenerate triangles, and
// on random input the optimality condition of projection onto a convex set.

#include "engine/geometry/closest_point_triangle.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gwsweep {
namespace {

constexpr double kExact = 1e-12;  // answers computable without rounding beyond a few ulps

const Vec3 kA(0, 0, 0), kB(4, 0, 0), kC(0, 3, 0);

void expect_near(const Vec3& got, const Vec3& want, double tol) {
  EXPECT_LE((got - want).norm(), tol) << "got " << got.transpose() << " want " << want.transpose();
}

TEST(ClosestPointTriangle, InteriorProjectsOntoPlane) {
  expect_near(closest_point_on_triangle(Vec3(1, 1, 5), kA, kB, kC), Vec3(1, 1, 0), kExact);
  expect_near(closest_point_on_triangle(Vec3(1, 1, -2), kA, kB, kC), Vec3(1, 1, 0), kExact);
}

TEST(ClosestPointTriangle, VertexRegions) {
  expect_near(closest_point_on_triangle(Vec3(-1, -1, 1), kA, kB, kC), kA, kExact);
  expect_near(closest_point_on_triangle(Vec3(6, -1, 0), kA, kB, kC), kB, kExact);
  expect_near(closest_point_on_triangle(Vec3(-1, 5, 2), kA, kB, kC), kC, kExact);
}

TEST(ClosestPointTriangle, EdgeRegions) {
  expect_near(closest_point_on_triangle(Vec3(2, -3, 1), kA, kB, kC), Vec3(2, 0, 0), kExact);
  expect_near(closest_point_on_triangle(Vec3(-2, 1.5, 0), kA, kB, kC), Vec3(0, 1.5, 0), kExact);
  // Hypotenuse from (4,0) to (0,3): the foot of (4,3) is (4,0) + 9/25 (-4,3) = (2.56, 1.08).
  expect_near(closest_point_on_triangle(Vec3(4, 3, 0), kA, kB, kC), Vec3(2.56, 1.08, 0), kExact);
}

TEST(ClosestPointTriangle, ObtuseTriangleShortEdge) {
  // Outside the short edge a-c of an obtuse triangle, where vertex c and edge c-b are farther.
  const Vec3 a(0, 0, 0), b(10, 0, 0), c(1, 1, 0);
  expect_near(closest_point_on_triangle(Vec3(-1, 2, 0), a, b, c), Vec3(0.5, 0.5, 0), kExact);
}

TEST(ClosestPointTriangle, DegenerateTriangleIsItsEdges) {
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(4, 0, 0);  // collinear
  expect_near(closest_point_on_triangle(Vec3(3, 1, 0), a, b, c), Vec3(3, 0, 0), kExact);
  expect_near(closest_point_on_triangle(Vec3(-1, 0, 0), a, a, a), a, kExact);
}

TEST(ClosestPointTriangle, RandomPointsSatisfyConvexProjectionOptimality) {
  // x is the projection of p onto the convex triangle iff x is in it and (p - x).(y - x) <= 0
  // for its three vertices y (hence for every point of it).
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const Vec3 p(2 * u(rng), 2 * u(rng), 2 * u(rng));
    const Vec3 n = (b - a).cross(c - a);
    const double n2 = n.squaredNorm();
    if (n2 < 1.0) continue;  // sliver: barycentric coordinates below are ill-conditioned
    const Vec3 x = closest_point_on_triangle(p, a, b, c);
    const double scale = 100.0;  // |p - x| * |y - x| is at most ~ 20 * 20
    for (const Vec3& y : {a, b, c}) EXPECT_LE((p - x).dot(y - x), 1e-12 * scale);

    // In the triangle: non-negative barycentric coordinates, on its plane.
    EXPECT_NEAR((x - a).dot(n) / std::sqrt(n2), 0.0, 1e-10);
    EXPECT_GE((b - x).cross(c - x).dot(n) / n2, -1e-10);
    EXPECT_GE((c - x).cross(a - x).dot(n) / n2, -1e-10);
    EXPECT_GE((a - x).cross(b - x).dot(n) / n2, -1e-10);
  }
}

}  // namespace
}  // namespace gwsweep
