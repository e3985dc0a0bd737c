#pragma once
// Every tolerance the kernel uses, named once (docs/semantics.md section 5: tolerances are relative to the
// scale of the input). `scale` is the largest Euclidean norm of the input points.

namespace gwsweep::tol {

/// Hull thickness, relative to scale: a point within kRelative * scale of a facet's plane is
/// "on" the facet; two adjacent simplicial facets whose opposite vertices are within it of each
/// other's planes are one merged facet; an input whose points are all within it of a lower-
/// dimensional affine subspace is "not full-dimensional". Every metric is exact for a hull
/// perturbed by at most this distance (see docs/semantics.md section 5).
inline constexpr double kRelative = 1e-9;

/// Force closure needs q_eps_signed > kRelative * scale.
/// A slice facet whose free-coordinate normal part is shorter than kSliceNormal (of a unit
/// normal) is parallel to the slice and dropped (docs/semantics.md section 3).
inline constexpr double kSliceNormal = 1e-9;

/// Slice facet count: two unit facet normals of the dual hull are parallel when |a x b| is below
/// kExtremeNormal; three are coplanar when |(a x b) . c| is below it.
inline constexpr double kExtremeNormal = 1e-11;

/// A ray direction component |a . u| below kParallel (u and a unit vectors) is treated as
/// parallel to the facet.
inline constexpr double kParallel = 1e-12;

/// A hull build whose topology rounding broke is retried once with a tolerance this much thicker.
inline constexpr double kRetryFactor = 100.0;

/// ConvexHull's rotated planes (kernels/hull/planes.hpp): a new facet's plane, rotated from its
/// parents', carries a bound on its vertices' distance from it; above kPlaneCheck * eps the
/// vertices are measured, and the plane is recomputed when they are that far off.
inline constexpr double kPlaneCheck = 1e-3;
/// The rounding of one plane rotation, in units of the largest |coordinate| times the machine
/// epsilon: what each rotation adds to that bound.
inline constexpr double kPlaneRoundingUlps = 32.0;

/// SmallHull3 accepts an input only when its first tetrahedron is wider than kSmallHullMargin *
/// eps in every direction: then the general hull finds it full-dimensional too, and the two
/// builds never disagree about whether a hull exists.
inline constexpr double kSmallHullMargin = 8.0;

/// SmallHull3's ray pivots: the final triangle may miss the ray by at most kPivotInside relative
/// (to the sum of |s_i|) before the ray is handed back to hull steps.
inline constexpr double kPivotInside = 1e-12;

/// Floor for the scale, so that an all-zero input still gets a positive absolute tolerance.
inline constexpr double kMinScale = 1e-300;

}  // namespace gwsweep::tol
