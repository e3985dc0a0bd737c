#pragma once
// The graspable surface of an object: an analytic sphere or an Embree triangle-mesh scene, with
// one projection call for both. Copies share the (immutable) mesh scene.

#include <memory>
#include <optional>
#include <span>
#include <variant>

#include "engine/geometry/embree_scene.hpp"
#include "engine/geometry/sphere_surface.hpp"

namespace gwsweep {

enum class SurfaceKind { sphere, mesh };

class GraspableSurface {
 public:
  /// Precondition: radius > 0, center finite.
  explicit GraspableSurface(SphereSurface sphere);
  /// Precondition: scene not null.
  explicit GraspableSurface(std::shared_ptr<const EmbreeMeshScene> scene);

  SurfaceKind kind() const;

  /// The surface point nearest to `marker` with its unit inward normal. Returns nullopt only for
  /// a sphere when the marker is at its centre. Precondition: marker finite.
  /// Thread-safe and allocation-free.
  std::optional<SurfacePoint> project(const Vec3& marker) const;

  /// Largest distance from `point` to the surface: |point - s| + r for a sphere, the farthest
  /// vertex for a mesh (the default torque scale of docs/semantics.md section 1).
  double max_distance_from(const Vec3& point) const;

  /// The sphere, or nullptr for a mesh.
  const SphereSurface* sphere() const;
  /// The mesh scene, or nullptr for a sphere.
  const EmbreeMeshScene* mesh_scene() const;

 private:
  std::variant<SphereSurface, std::shared_ptr<const EmbreeMeshScene>> surface_;
};

/// Projects markers[i] into out[i] for every i (the batch form, for timing projections per
/// second). A marker without a projection (at a sphere's centre) leaves out[i].face = kNoFace and
/// a NaN point. Returns how many markers were projected. Precondition: out.size() >=
/// markers.size(). Allocation-free.
std::size_t project_markers(const GraspableSurface& surface, std::span<const Vec3> markers,
                            std::span<SurfacePoint> out);

}  // namespace gwsweep
