#pragma once
// Wrench coordinates shared by every layer (docs/semantics.md section 1).
//
// A wrench is the 6-vector (fx fy fz tx ty tz): force in newtons and torque about the
// reference point c divided by the torque scale rho (mm), so all six coordinates are newtons.

#include <Eigen/Core>

#include "kernels/simd_abi_check.hpp"

namespace gwsweep {

using Vec3 = Eigen::Vector3d;
using Wrench = Eigen::Matrix<double, 6, 1>;

inline constexpr int kWrenchDim = 6;

/// Index of each wrench coordinate, in the fixed order fx fy fz tx ty tz.
enum WrenchCoord : int { kFx = 0, kFy = 1, kFz = 2, kTx = 3, kTy = 4, kTz = 5 };

/// Torque reference point c (mm, object frame) and torque scale rho (mm, > 0).
struct TorqueFrame {
  Vec3 reference = Vec3::Zero();
  double torque_scale = 1.0;
};

/// Wrench coordinates of a physical force (N) and torque (N*mm, about frame.reference).
inline Wrench to_wrench(const Vec3& force, const Vec3& torque, const TorqueFrame& frame) {
  Wrench w;
  // Fixed-size halves rather than a comma initializer: GCC 12 flags the latter's dynamic-size
  // packet path under AVX (-Warray-bounds) although it never runs for a 3-vector.
  w.head<3>() = force;
  w.tail<3>() = torque / frame.torque_scale;
  return w;
}

}  // namespace gwsweep
