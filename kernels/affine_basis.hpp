#pragma once
// The affine span of a point set: its dimension, an orthonormal basis of its directions and
// dim + 1 well-spread affinely independent points (the quickhull's initial simplex).

#include <array>
#include <cmath>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "kernels/simd_abi_check.hpp"

namespace gwsweep {

template <int D>
struct AffineBasis {
  using Point = Eigen::Matrix<double, D, 1>;
  int dim = -1;                      ///< affine dimension; -1 for an empty set
  std::array<int, D + 1> simplex{};  ///< simplex[0..dim] index affinely independent points
  std::array<Point, D> direction{};  ///< orthonormal basis of the span's directions [0, dim)
};

/// Greedy farthest-point construction: start from the extreme point of the axis with the largest
/// extent, then repeatedly add the point farthest from the affine span found so far (modified
/// Gram-Schmidt on residuals kept for every point). Stops when no point is farther than `eps`:
/// every input point then lies within about sqrt(D) * eps of the returned span.
/// `residual` is caller-owned scratch (resized to points.size(), reused).
template <int D>
void compute_affine_basis(std::span<const Eigen::Matrix<double, D, 1>> points, double eps,
                          std::vector<Eigen::Matrix<double, D, 1>>& residual, AffineBasis<D>& out) {
  using Point = Eigen::Matrix<double, D, 1>;
  const int n = static_cast<int>(points.size());
  out.dim = -1;
  if (n == 0) return;

  // The first point: the minimum along the axis of largest extent (a hull vertex).
  int first = 0;
  double best_extent = -1.0;
  for (int axis = 0; axis < D; ++axis) {
    int lo = 0;
    double lo_v = points[0][axis], hi_v = lo_v;
    for (int i = 1; i < n; ++i) {
      const double v = points[i][axis];
      if (v < lo_v) {
        lo_v = v;
        lo = i;
      }
      if (v > hi_v) hi_v = v;
    }
    if (hi_v - lo_v > best_extent) {
      best_extent = hi_v - lo_v;
      first = lo;
    }
  }
  out.dim = 0;
  out.simplex[0] = first;

  residual.resize(n);
  for (int i = 0; i < n; ++i) residual[i] = points[i] - points[first];

  // The farthest residual for the next direction is found in the same pass that updates the
  // residuals (one pass over the points per direction).
  int best = -1;
  double best_norm2 = eps * eps;
  for (int i = 0; i < n; ++i) {
    const double r2 = residual[i].squaredNorm();
    if (r2 > best_norm2) {
      best_norm2 = r2;
      best = i;
    }
  }
  for (int k = 0; k < D; ++k) {
    if (best < 0) return;  // every point is within eps of the current span
    Point b = residual[best] / std::sqrt(best_norm2);
    // Re-orthogonalise against the earlier directions: residuals carry rounding from each step.
    for (int j = 0; j < k; ++j) b -= out.direction[j].dot(b) * out.direction[j];
    b.normalize();
    out.direction[k] = b;
    out.simplex[k + 1] = best;
    out.dim = k + 1;
    if (k + 1 == D) return;
    best = -1;
    best_norm2 = eps * eps;
    for (int i = 0; i < n; ++i) {
      residual[i] -= b.dot(residual[i]) * b;
      const double r2 = residual[i].squaredNorm();
      if (r2 > best_norm2) {
        best_norm2 = r2;
        best = i;
      }
    }
  }
}

}  // namespace gwsweep
