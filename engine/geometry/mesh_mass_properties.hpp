#pragma once
// Volume and centroid of a closed triangle mesh by the divergence theorem, the closedness check
// that makes those numbers meaningful, and outward orientation from the sign of the volume.

#include <optional>
#include <string>

#include "engine/geometry/triangle_mesh.hpp"

namespace gwsweep {

struct MeshMassProperties {
  double volume = 0.0;           ///< mm^3; negative when the triangles face inward
  Vec3 centroid = Vec3::Zero();  ///< centre of mass of the enclosed solid (uniform density), mm
};

/// Signed volume and centroid of the solid bounded by the mesh: the sum over triangles of the
/// tetrahedra they span with a fixed apex. Precondition: the mesh is closed (see closure_defect);
/// for an open mesh the numbers depend on the apex and mean nothing. Centroid is NaN for a mesh
/// of zero volume.
MeshMassProperties mass_properties(const TriangleMesh& mesh);

/// Checks that no edge is traversed twice in the same direction, which open meshes must satisfy
/// too: otherwise neighbouring triangles are wound oppositely (or more than two share an edge),
/// and their normals cannot all face the same side. Returns nullopt when it holds, otherwise a
/// one-line description of the first offending edge, by its end-point coordinates.
std::optional<std::string> orientation_defect(const TriangleMesh& mesh);

/// Checks that every edge is shared by exactly two triangles that traverse it in opposite
/// directions (a closed, consistently oriented surface). Returns nullopt when it is, otherwise a
/// one-line description of the first offending edge (orientation defects reported first).
std::optional<std::string> closure_defect(const TriangleMesh& mesh);

/// Flips the mesh when its signed volume is negative, so that its triangles face outward, and
/// returns its mass properties afterwards (volume >= 0). Precondition: the mesh is closed.
MeshMassProperties orient_outward(TriangleMesh& mesh);

}  // namespace gwsweep
