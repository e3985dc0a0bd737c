// compute_affine_basis (kernels/affine_basis.hpp): the affine dimension it reports on point sets
// of known dimension 0..6 (in 3-D and 6-D), the orthonormal basis and the simplex it returns, and
// its degenerate cases: no points, one point, duplicates, spreads below eps, and reuse of the
// scratch and the output.
#include "kernels/affine_basis.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

namespace gwsweep {
namespace {

template <int D>
using Point = Eigen::Matrix<double, D, 1>;

// `n` random points of affine dimension exactly `k` (for n > k): an offset plus random
// combinations of k random directions.
template <int D>
std::vector<Point<D>> points_of_dimension(int k, int n, std::mt19937_64& random) {
  std::normal_distribution<double> g;
  Point<D> offset;
  for (int i = 0; i < D; ++i) offset[i] = 10.0 * g(random);
  std::vector<Point<D>> dirs(static_cast<std::size_t>(k));
  for (auto& d : dirs)
    for (int i = 0; i < D; ++i) d[i] = g(random);
  std::vector<Point<D>> points;
  for (int p = 0; p < n; ++p) {
    Point<D> x = offset;
    for (const auto& d : dirs) x += g(random) * d;
    points.push_back(x);
  }
  return points;
}

template <int D>
AffineBasis<D> basis_of(const std::vector<Point<D>>& points, double eps) {
  std::vector<Point<D>> residual;
  AffineBasis<D> out;
  compute_affine_basis<D>(std::span<const Point<D>>(points), eps, residual, out);
  return out;
}

// The basis is orthonormal, the simplex distinct valid indices, and every point within
// sqrt(D) * eps of the span (the header's promise).
template <int D>
void expect_valid_basis(const std::vector<Point<D>>& points, const AffineBasis<D>& b, double eps) {
  ASSERT_GE(b.dim, 0);
  ASSERT_LE(b.dim, D);
  std::set<int> indices;
  for (int i = 0; i <= b.dim; ++i) {
    EXPECT_GE(b.simplex[i], 0);
    EXPECT_LT(b.simplex[i], static_cast<int>(points.size()));
    indices.insert(b.simplex[i]);
  }
  EXPECT_EQ(indices.size(), static_cast<std::size_t>(b.dim + 1)) << "simplex repeats a point";
  for (int i = 0; i < b.dim; ++i) {
    EXPECT_NEAR(b.direction[i].norm(), 1.0, 1e-12);
    for (int j = 0; j < i; ++j) EXPECT_NEAR(b.direction[i].dot(b.direction[j]), 0.0, 1e-12);
  }
  const Point<D>& origin = points[static_cast<std::size_t>(b.simplex[0])];
  for (int i = 1; i <= b.dim; ++i) {
    // Each simplex point beyond the first adds a new direction: it is not within eps of the span
    // of the earlier ones.
    Point<D> r = points[static_cast<std::size_t>(b.simplex[i])] - origin;
    for (int j = 0; j < i - 1; ++j) r -= b.direction[j].dot(r) * b.direction[j];
    EXPECT_GT(r.norm(), eps);
  }
  for (const Point<D>& p : points) {
    Point<D> r = p - origin;
    for (int j = 0; j < b.dim; ++j) r -= b.direction[j].dot(r) * b.direction[j];
    EXPECT_LE(r.norm(),
              std::sqrt(static_cast<double>(D)) * eps + 1e-9 * (1.0 + (p - origin).norm()));
  }
}

TEST(AffineBasis, ReportsTheDimensionOfPointsOfKnownDimensionIn6D) {
  std::mt19937_64 random(1);
  for (int k = 0; k <= 6; ++k) {
    for (int n : {k + 1, k + 5, 50}) {
      SCOPED_TRACE("k = " + std::to_string(k) + ", n = " + std::to_string(n));
      const auto points = points_of_dimension<6>(k, n, random);
      const AffineBasis<6> b = basis_of<6>(points, 1e-9);
      EXPECT_EQ(b.dim, k);
      expect_valid_basis<6>(points, b, 1e-9);
    }
  }
}

TEST(AffineBasis, ReportsTheDimensionOfPointsOfKnownDimensionIn3D) {
  std::mt19937_64 random(2);
  for (int k = 0; k <= 3; ++k) {
    const auto points = points_of_dimension<3>(k, 30, random);
    const AffineBasis<3> b = basis_of<3>(points, 1e-9);
    EXPECT_EQ(b.dim, k);
    expect_valid_basis<3>(points, b, 1e-9);
  }
}

TEST(AffineBasis, EmptySetHasDimensionMinusOne) {
  const AffineBasis<6> b = basis_of<6>({}, 1e-9);
  EXPECT_EQ(b.dim, -1);
}

TEST(AffineBasis, OnePointAndDuplicatesHaveDimensionZero) {
  const Point<3> p(1.0, -2.0, 3.0);
  EXPECT_EQ(basis_of<3>({p}, 1e-9).dim, 0);
  const AffineBasis<3> dup = basis_of<3>({p, p, p, p}, 1e-9);
  EXPECT_EQ(dup.dim, 0);
  EXPECT_GE(dup.simplex[0], 0);
  EXPECT_LT(dup.simplex[0], 4);
}

TEST(AffineBasis, SpreadsBelowEpsDoNotCount) {
  // A unit square with one corner lifted by 1e-7: a plane at eps = 1e-6, a solid at eps = 1e-9.
  const std::vector<Point<3>> points = {Point<3>(0, 0, 0), Point<3>(1, 0, 0), Point<3>(0, 1, 0),
                                        Point<3>(1, 1, 1e-7)};
  EXPECT_EQ(basis_of<3>(points, 1e-6).dim, 2);
  EXPECT_EQ(basis_of<3>(points, 1e-9).dim, 3);
  expect_valid_basis<3>(points, basis_of<3>(points, 1e-6), 1e-6);
  // Points all within eps of one another: one point.
  const std::vector<Point<3>> cluster = {Point<3>(5, 5, 5), Point<3>(5 + 1e-8, 5, 5),
                                         Point<3>(5, 5 - 1e-8, 5 + 1e-8)};
  EXPECT_EQ(basis_of<3>(cluster, 1e-6).dim, 0);
}

TEST(AffineBasis, CollinearAndCoplanarPointsWithDuplicates) {
  std::vector<Point<6>> line;
  for (int i = 0; i < 10; ++i) {
    Point<6> p;
    p << i, 2.0 * i, -i, 0.5, 0.0, 3.0 * i;
    line.push_back(p);
    line.push_back(p);  // every point twice
  }
  const AffineBasis<6> b = basis_of<6>(line, 1e-9);
  EXPECT_EQ(b.dim, 1);
  expect_valid_basis<6>(line, b, 1e-9);
  // The direction of the line, up to sign.
  Point<6> d;
  d << 1.0, 2.0, -1.0, 0.0, 0.0, 3.0;
  EXPECT_NEAR(std::abs(b.direction[0].dot(d.normalized())), 1.0, 1e-12);
}

TEST(AffineBasis, FirstPointIsTheMinimumAlongTheWidestAxis) {
  // Widest along y (extent 10): the first simplex point is the one with the smallest y.
  const std::vector<Point<3>> points = {Point<3>(0, 0, 0), Point<3>(1, -6, 0), Point<3>(2, 4, 1),
                                        Point<3>(-1, 0, 2)};
  const AffineBasis<3> b = basis_of<3>(points, 1e-9);
  EXPECT_EQ(b.simplex[0], 1);
  EXPECT_EQ(b.dim, 3);
  // The second is the point farthest from it.
  EXPECT_EQ(b.simplex[1], 2);
}

TEST(AffineBasis, ReusedScratchAndOutputGiveTheSameAnswer) {
  std::mt19937_64 random(9);
  std::vector<Point<6>> residual;
  AffineBasis<6> out;
  for (int k : {6, 2, 0, 4}) {
    const auto points = points_of_dimension<6>(k, 20, random);
    compute_affine_basis<6>(std::span<const Point<6>>(points), 1e-9, residual, out);
    EXPECT_EQ(out.dim, k);
    EXPECT_EQ(residual.size(), points.size());
    const AffineBasis<6> fresh = basis_of<6>(points, 1e-9);
    EXPECT_EQ(out.dim, fresh.dim);
    for (int i = 0; i <= out.dim; ++i) EXPECT_EQ(out.simplex[i], fresh.simplex[i]);
  }
  compute_affine_basis<6>(std::span<const Point<6>>(), 1e-9, residual, out);
  EXPECT_EQ(out.dim, -1);
}

}  // namespace
}  // namespace gwsweep
