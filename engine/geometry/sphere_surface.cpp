#include "engine/geometry/sphere_surface.hpp"

#include <cmath>

namespace gwsweep {

std::optional<SurfacePoint> project_onto_sphere(const SphereSurface& sphere, const Vec3& marker) {
  const Vec3 offset = marker - sphere.center;
  const double dist = offset.norm();
  if (dist <= kMarkerAtCentreRelTol * sphere.radius) return std::nullopt;
  SurfacePoint out;
  const Vec3 outward = offset / dist;
  out.point = sphere.center + sphere.radius * outward;
  out.inward_normal = -outward;  // (s - p)/r, exactly unit up to rounding
  out.face = kNoFace;
  out.distance = std::abs(dist - sphere.radius);
  return out;
}

}  // namespace gwsweep
