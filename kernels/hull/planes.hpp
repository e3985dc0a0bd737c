#pragma once
// Part of ConvexHull<D> (kernels/quickhull.hpp), included by kernels/quickhull.cpp only, which
// holds the explicit instantiations: member definitions of one phase of the build.
//
// Planes: through a facet's vertices by elimination, and rotated about a horizon ridge.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "kernels/hull/storage.hpp"
#include "kernels/quickhull.hpp"
#include "kernels/tolerances.hpp"

namespace gwsweep {

// The hyperplane through the facet's D vertices: the null vector of the (D-1) x D matrix of edge
// vectors, by Gaussian elimination with full pivoting (no allocation, stable for the thin
// simplices that coplanar input produces), oriented away from the interior point.
template <int D>
[[gnu::noinline]] bool ConvexHull<D>::compute_plane(int facet) {
  const Facet& f = facets_[facet];
  if constexpr (D == 3) {
    // In 3-D the null vector is the cross product of two edges, taken from the vertex opposite
    // the longest edge (the two shorter edges: smaller rounding).
    const Point& p0 = points_[f.vertex[0]];
    const Point& p1 = points_[f.vertex[1]];
    const Point& p2 = points_[f.vertex[2]];
    const double l0 = (p2 - p1).squaredNorm(), l1 = (p2 - p0).squaredNorm(),
                 l2 = (p1 - p0).squaredNorm();
    const Point& o = (l0 >= l1 && l0 >= l2) ? p0 : (l1 >= l2 ? p1 : p2);
    const Point& u = (&o == &p0) ? p1 : p0;
    const Point& w = (&o == &p2) ? p1 : p2;
    const Point e1 = u - o, e2 = w - o;
    Point a;
    a << e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
        e1[0] * e2[1] - e1[1] * e2[0];
    return finish_plane(facet, a);
  }
  constexpr int R = D - 1;
  double m[R][D];
  const Point& p0 = points_[f.vertex[0]];
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < D; ++c) m[r][c] = points_[f.vertex[r + 1]][c] - p0[c];

  int col[D];
  for (int c = 0; c < D; ++c) col[c] = c;
  for (int k = 0; k < R; ++k) {
    int pr = k, pc = k;
    double best = -1.0;
    for (int r = k; r < R; ++r)
      for (int c = k; c < D; ++c) {
        const double v = std::abs(m[r][col[c]]);
        if (v > best) {
          best = v;
          pr = r;
          pc = c;
        }
      }
    if (!(best > 0.0)) return false;
    if (pr != k)
      for (int c = 0; c < D; ++c) std::swap(m[k][c], m[pr][c]);
    std::swap(col[k], col[pc]);
    const double inv = 1.0 / m[k][col[k]];
    for (int r = k + 1; r < R; ++r) {
      const double factor = m[r][col[k]] * inv;
      if (factor == 0.0) continue;
      for (int c = k; c < D; ++c) m[r][col[c]] -= factor * m[k][col[c]];
    }
  }
  // Free variable: the last pivot column; back-substitute the others.
  Point a;
  a[col[D - 1]] = 1.0;
  for (int k = R - 1; k >= 0; --k) {
    double s = 0.0;
    for (int c = k + 1; c < D; ++c) s += m[k][col[c]] * a[col[c]];
    a[col[k]] = -s / m[k][col[k]];
  }
  return finish_plane(facet, a);
}

// Normalises the plane normal `a` of facet's vertices, sets the offset from their centroid and
// orients the plane away from the interior point.
template <int D>
bool ConvexHull<D>::finish_plane(int facet, Point a) {
  const Facet& f = facets_[facet];
  const double norm = a.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return false;
  a /= norm;

  // Offset from the vertex centroid: smaller rounding than from one vertex.
  Point centroid = Point::Zero();
  for (int v : f.vertex) centroid += points_[v];
  centroid /= D;
  double offset = -a.dot(centroid);
  if (a.dot(interior_) + offset > 0.0) {
    a = -a;
    offset = -offset;
  }
  planes_[facet].normal = a;
  planes_[facet].offset = offset;
  depth_[facet] = -offset;
  plane_error_[facet] = vertex_residual(facet);
  return true;
}

// The largest distance of the facet's vertices from its plane: how far the plane is off.
template <int D>
double ConvexHull<D>::vertex_residual(int facet) const {
  double worst = 0.0;
  for (int v : facets_[facet].vertex) worst = std::max(worst, std::abs(distance(facet, v)));
  return worst;
}

// The new facet's plane by rotating about the horizon ridge: every hyperplane through the ridge is
// a combination of the visible facet's plane hA and the outside neighbour's plane hB, and the one
// through the apex p is hA(p) hB - hB(p) hA. Both distances were computed by the visibility
// search, so this costs a few vector operations instead of a D x D elimination.
// Rounding must not accumulate over generations of rotated planes, so every facet carries a bound
// on how far its vertices are from its plane (plane_error). The rotated plane's bound follows from
// its parents' (their combination, divided by the normal's length) plus the rounding of the
// combination itself; only when that bound exceeds tol::kPlaneCheck * eps are the vertices measured,
// and the plane is recomputed from them when they are off by more.
template <int D>
[[gnu::always_inline]] inline bool ConvexHull<D>::rotate_plane(int facet, int visible,
                                                               int outside) {
  constexpr double kRounding = tol::kPlaneRoundingUlps * std::numeric_limits<double>::epsilon();
  const double ha = apex_distance_[visible], hb = apex_distance_[outside];
  const Plane& pv = planes_[visible];
  const Plane& po = planes_[outside];
  Point a = ha * po.normal - hb * pv.normal;
  double d = ha * po.offset - hb * pv.offset;
  const double norm = a.norm();
  if (!(norm > 0.0)) return compute_plane(facet);
  const double inv = 1.0 / norm;
  a *= inv;
  d *= inv;
  if (a.dot(interior_) + d > 0.0) return compute_plane(facet);
  planes_[facet].normal = a;
  planes_[facet].offset = d;
  depth_[facet] = -d;
  const double limit = tol::kPlaneCheck * eps_;
  const double weight = (ha + std::abs(hb)) * inv;
  double& error = plane_error_[facet];
  error = weight * (std::max(plane_error_[visible], plane_error_[outside]) + kRounding * scale_);
  if (error > limit) {
    error = vertex_residual(facet);
    if (error > limit) return compute_plane(facet);
  }
  return true;
}

}  // namespace gwsweep
