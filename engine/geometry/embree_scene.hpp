#pragma once
// A triangle mesh in an Embree 3 BVH, for closest-point projection of markers onto the surface.
// One scene per mesh object: built once, then shared read-only by any number of threads.

#include <memory>

#include "engine/geometry/surface_point.hpp"
#include "engine/geometry/triangle_mesh.hpp"

namespace gwsweep {

class EmbreeMeshScene {
 public:
  /// Builds the BVH over `mesh` (copied in). Preconditions: the triangles face outward
  /// (counter-clockwise seen from outside; see orient_outward), coordinates finite and of
  /// magnitude well inside float range. Throws std::invalid_argument when the mesh has no
  /// triangle of non-zero area, std::runtime_error when Embree fails.
  explicit EmbreeMeshScene(TriangleMesh mesh);
  ~EmbreeMeshScene();
  EmbreeMeshScene(EmbreeMeshScene&&) noexcept;
  EmbreeMeshScene& operator=(EmbreeMeshScene&&) noexcept;
  EmbreeMeshScene(const EmbreeMeshScene&) = delete;
  EmbreeMeshScene& operator=(const EmbreeMeshScene&) = delete;

  /// The surface point nearest to `marker` (an Embree point query; the distance is computed in
  /// double precision on the original vertices). The normal is the inward unit normal of the
  /// FACE that holds the point: face normals, not interpolated vertex normals, so a point on an
  /// edge or vertex gets the normal of one adjacent face. Among exactly equally near faces the
  /// lowest face id wins, so the result does not depend on BVH traversal order. Zero-area
  /// triangles are never reported. Precondition: marker finite. Thread-safe, allocation-free.
  SurfacePoint closest_point(const Vec3& marker) const;

  /// The mesh as given (vertices in mm, outward triangles).
  const TriangleMesh& mesh() const;

  /// Unit inward normal of triangle `face`; zero for a zero-area triangle.
  const Vec3& inward_normal(int face) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace gwsweep
