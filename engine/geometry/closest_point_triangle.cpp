#include "engine/geometry/closest_point_triangle.hpp"

#include <algorithm>

namespace gwsweep {

Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();

  // Barycentric coordinates of p's projection q onto the plane, from signed sub-areas. A
  // degenerate triangle has no plane: mark every coordinate negative so all edges are tried.
  double u = -1.0, v = -1.0, w = -1.0;
  Vec3 q = p;
  if (n2 > 0.0) {
    q = p - ((p - a).dot(n) / n2) * n;
    u = (b - q).cross(c - q).dot(n) / n2;  // weight of a
    v = (c - q).cross(a - q).dot(n) / n2;  // weight of b
    w = 1.0 - u - v;                       // weight of c
    if (u >= 0.0 && v >= 0.0 && w >= 0.0) return q;
  }

  // Outside: by convexity the nearest point lies on an edge whose opposite barycentric
  // coordinate is negative (the edges whose outer side q is on), so only those are tried.
  Vec3 best = a;
  double best_d2 = -1.0;
  auto consider = [&](const Vec3& s0, const Vec3& s1) {
    const Vec3 x = closest_point_on_segment(p, s0, s1);
    const double d2 = (p - x).squaredNorm();
    if (best_d2 < 0.0 || d2 < best_d2) {
      best = x;
      best_d2 = d2;
    }
  };
  if (u < 0.0) consider(b, c);
  if (v < 0.0) consider(c, a);
  if (w < 0.0) consider(a, b);
  return best;
}

}  // namespace gwsweep
