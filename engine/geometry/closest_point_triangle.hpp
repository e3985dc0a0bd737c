#pragma once
// Closest point on a triangle to a query point, in double precision. Used by the Embree point
// query callback and by brute-force references; allocation-free.

#include <Eigen/Geometry>  // cross products

#include "kernels/wrench.hpp"

namespace gwsweep {

/// The point of triangle (a, b, c) (its closed 2-D region) nearest to p. Any triangle is accepted:
/// a degenerate one (zero area) is treated as the union of its three edges.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// The point of segment [a, b] nearest to p; a when a == b.
Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b);

}  // namespace gwsweep
