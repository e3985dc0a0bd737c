#pragma once
// The result of projecting a marker onto a graspable surface.

#include "kernels/wrench.hpp"

namespace gwsweep {

/// Face id reported for surfaces without faces (the analytic sphere).
inline constexpr int kNoFace = -1;

/// A surface point with the unit inward normal there (docs/semantics.md section 7).
struct SurfacePoint {
  Vec3 point = Vec3::Zero();           ///< on the surface, mm
  Vec3 inward_normal = Vec3::UnitZ();  ///< unit, pointing into the object
  int face = kNoFace;                  ///< mesh triangle index, kNoFace for a sphere
  double distance = 0.0;               ///< |marker - point|, mm
};

}  // namespace gwsweep
