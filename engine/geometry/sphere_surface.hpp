#pragma once
// The analytic sphere surface and its closed-form marker projection (docs/semantics.md section 7).

#include <optional>

#include "engine/geometry/surface_point.hpp"

namespace gwsweep {

/// A marker closer to the sphere centre than this fraction of the radius has no defined
/// projection direction.
inline constexpr double kMarkerAtCentreRelTol = 1e-9;

struct SphereSurface {
  Vec3 center = Vec3::Zero();  ///< mm
  double radius = 1.0;         ///< mm, > 0
};

/// p = s + r (m - s)/|m - s|, inward normal n = (s - p)/r, distance = | |m - s| - r |.
/// Returns nullopt when |m - s| <= kMarkerAtCentreRelTol * r (the marker is at the centre).
/// Precondition: marker finite, sphere.radius > 0. Allocation-free.
std::optional<SurfacePoint> project_onto_sphere(const SphereSurface& sphere, const Vec3& marker);

}  // namespace gwsweep
