#pragma once
// Metric passes over a built hull's structure-of-arrays facets: plain loops the compiler
// vectorises. docs/semantics.md 4.

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "kernels/quickhull.hpp"
#include "kernels/tolerances.hpp"

namespace gwsweep {

/// min over facets of -offset: the signed distance from the origin to the hull boundary
/// (positive inside). Precondition: hull.status() == ok.
/// Four running minima, combined at the end: one chain of dependent minimum instructions would
/// cost their latency per facet (the result is the same: a minimum does not depend on order).
template <int D>
double nearest_depth(const ConvexHull<D>& hull) {
  const double* off = hull.offsets();
  const int nf = hull.facet_count();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double m[4] = {kInf, kInf, kInf, kInf};
  int f = 0;
  for (; f + 4 <= nf; f += 4)
    for (int k = 0; k < 4; ++k) m[k] = std::min(m[k], -off[f + k]);
  for (; f < nf; ++f) m[0] = std::min(m[0], -off[f]);
  return std::min(std::min(m[0], m[1]), std::min(m[2], m[3]));
}

/// Distance t along the unit direction u at which the ray t*u (t >= 0) leaves the hull, or a
/// negative value when the ray misses it. Exact whether the origin is inside or outside:
/// t_in = max over facets facing the ray of their entry parameter, t_out = min over facets the
/// ray heads towards; facets parallel to the ray (|a.u| < tol::kParallel) only reject it when the
/// origin is outside them by more than eps.
template <int D>
double ray_exit_distance(const ConvexHull<D>& hull, const Eigen::Matrix<double, D, 1>& u,
                         double eps) {
  const int nf = hull.facet_count();
  const double* off = hull.offsets();
  const double* normal[D];
  for (int c = 0; c < D; ++c) normal[c] = hull.normal(c);
  double t_in = 0.0;
  double t_out = std::numeric_limits<double>::infinity();
  bool blocked = false;
  for (int f = 0; f < nf; ++f) {
    double s = 0.0;
    for (int c = 0; c < D; ++c) s += normal[c][f] * u[c];
    const double t = -off[f] / s;
    if (s > tol::kParallel) {
      t_out = std::min(t_out, t);
    } else if (s < -tol::kParallel) {
      t_in = std::max(t_in, t);
    } else {
      blocked |= off[f] > eps;
    }
  }
  if (blocked || t_out < t_in - eps) return -1.0;
  return t_out;
}

/// Q_w for a batch of rays when the origin is strictly inside the hull (every offset below -eps):
/// ray u exits through the facet that minimises -offset / (a . u), so Q_w = |u| / t_exit = max
/// over facets of (a . u) * inv_depth[f], with inv_depth[f] = 1 / -offset[f] computed once per
/// hull (fill_inverse_depths). No division per ray, no branch, and four rays per pass over the
/// facets (each normal loaded once per four rays). A zero ray gives 0.
template <int D>
void q_w_inside_batch(const ConvexHull<D>& hull, const double* inv_depth,
                      std::span<const Eigen::Matrix<double, D, 1>> directions,
                      std::span<double> q_w) {
  constexpr int kLanes = 4;
  const int nf = hull.facet_count();
  const double* normal[D];
  for (int c = 0; c < D; ++c) normal[c] = hull.normal(c);
  for (std::size_t first = 0; first < directions.size(); first += kLanes) {
    const int lanes = static_cast<int>(std::min<std::size_t>(kLanes, directions.size() - first));
    double u[kLanes][D] = {};
    for (int k = 0; k < lanes; ++k)
      for (int c = 0; c < D; ++c) u[k][c] = directions[first + k][c];
    double best[kLanes] = {0.0, 0.0, 0.0, 0.0};
    for (int f = 0; f < nf; ++f) {
      double a[D];
      for (int c = 0; c < D; ++c) a[c] = normal[c][f];
      const double w = inv_depth[f];
      for (int k = 0; k < kLanes; ++k) {
        double s = 0.0;
        for (int c = 0; c < D; ++c) s += a[c] * u[k][c];
        best[k] = std::max(best[k], s * w);
      }
    }
    for (int k = 0; k < lanes; ++k) q_w[first + k] = best[k];
  }
}

/// inv_depth[f] = 1 / -offset[f]. Precondition: the origin is strictly inside (offsets < 0).
template <int D>
void fill_inverse_depths(const ConvexHull<D>& hull, std::vector<double>& inv_depth) {
  const int nf = hull.facet_count();
  const double* const off = hull.offsets();  // hoisted: the accessor chooses between two builds
  inv_depth.resize(nf);
  double* const out = inv_depth.data();
  for (int f = 0; f < nf; ++f) out[f] = -1.0 / off[f];
}

/// Q_w from a ray exit distance along the unit direction of u = -w: |u| / t, or +inf when the
/// hull does not reach farther than eps along u (the grasp cannot resist w).
inline double q_w_from_exit(double u_norm, double t_exit, double eps) {
  if (!(t_exit > eps)) return std::numeric_limits<double>::infinity();
  return u_norm / t_exit;
}

}  // namespace gwsweep
