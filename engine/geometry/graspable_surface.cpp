#include "engine/geometry/graspable_surface.hpp"

#include <limits>

namespace gwsweep {

GraspableSurface::GraspableSurface(SphereSurface sphere) : surface_(sphere) {}

GraspableSurface::GraspableSurface(std::shared_ptr<const EmbreeMeshScene> scene)
    : surface_(std::move(scene)) {}

SurfaceKind GraspableSurface::kind() const {
  return std::holds_alternative<SphereSurface>(surface_) ? SurfaceKind::sphere : SurfaceKind::mesh;
}

std::optional<SurfacePoint> GraspableSurface::project(const Vec3& marker) const {
  if (const auto* s = std::get_if<SphereSurface>(&surface_)) return project_onto_sphere(*s, marker);
  return std::get<std::shared_ptr<const EmbreeMeshScene>>(surface_)->closest_point(marker);
}

double GraspableSurface::max_distance_from(const Vec3& point) const {
  if (const auto* s = std::get_if<SphereSurface>(&surface_))
    return (point - s->center).norm() + s->radius;
  return max_vertex_distance(std::get<std::shared_ptr<const EmbreeMeshScene>>(surface_)->mesh(),
                             point);
}

const SphereSurface* GraspableSurface::sphere() const {
  return std::get_if<SphereSurface>(&surface_);
}

const EmbreeMeshScene* GraspableSurface::mesh_scene() const {
  const auto* scene = std::get_if<std::shared_ptr<const EmbreeMeshScene>>(&surface_);
  return scene ? scene->get() : nullptr;
}

std::size_t project_markers(const GraspableSurface& surface, std::span<const Vec3> markers,
                            std::span<SurfacePoint> out) {
  std::size_t projected = 0;
  for (std::size_t i = 0; i < markers.size(); ++i) {
    if (const auto hit = surface.project(markers[i])) {
      out[i] = *hit;
      ++projected;
    } else {
      out[i] = SurfacePoint{};
      out[i].point.setConstant(std::numeric_limits<double>::quiet_NaN());
      out[i].face = kNoFace;
    }
  }
  return projected;
}

}  // namespace gwsweep
