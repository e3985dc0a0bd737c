#pragma once
// The ranges every numeric input must lie in, in one place (documented in
// docs/input-limits.md). Each is far beyond any physical grasp, and narrow enough that the
// arithmetic on it stays exact enough: squares and products of coordinates, forces and torques
// stay far from overflow and underflow (a coordinate of 1e200 mm squared is infinite, a torque
// scale of 1e-320 is a denormal whose reciprocal is infinite, mu = 1e154 squared overflows).
// Readers refuse a value outside its range at parse time, naming the file, line and field.

#include <cstddef>
#include <string>

namespace gwsweep::input_limits {

/// |x|, |y|, |z| of every point: markers, contact points, sphere centres, sites, mass positions,
/// torque references, centres of mass, OBJ vertices after scaling (mm; 1 km).
inline constexpr double kMaxCoordinateMm = 1e6;
/// Sphere radius and torque scale rho (mm): from 1 nm to 1 km.
inline constexpr double kMinLengthMm = 1e-6;
inline constexpr double kMaxLengthMm = 1e6;
/// OBJ mesh scale factor (dimensionless).
inline constexpr double kMinMeshScale = 1e-6;
inline constexpr double kMaxMeshScale = 1e6;
/// Friction coefficient mu, everywhere (files, --mu, distributions' bounds and grid values).
inline constexpr double kMaxMu = 1e3;
/// Torsion length e and patch radius of soft fingers (mm).
inline constexpr double kMaxTorsionLengthMm = 1e6;
/// Object mass and the mass of each disturbance mass (g; 1000 t).
inline constexpr double kMaxMassG = 1e9;
/// Gravity g (m/s^2).
inline constexpr double kMaxGravity = 1e4;
/// Every component of a wrench given directly: --disturbance forces (N) and torques (N*mm),
/// --slice-at and [space] fixed_values.
inline constexpr double kMaxWrenchComponent = 1e12;
/// Marker noise sigma (mm): the size of the largest object.
inline constexpr double kMaxMarkerSigmaMm = 1e6;
/// A lognormal mu distribution: log_mean in [-kMaxLogMu, log(kMaxMu)], log_sd in (0, kMaxLogSd].
inline constexpr double kMaxLogMu = 50.0;
inline constexpr double kMaxLogSd = 3.0;
/// Contacts (fingers) of one grasp: the lean 3-D hull and the kernels' workspaces are sized for
/// grasps of this order, and a grasp of 1000 contacts would run for minutes.
inline constexpr std::size_t kMaxContactsPerGrasp = 64;

/// "" when lo <= value <= hi, else `must be in [lo, hi], got value` (%g numbers).
std::string range_problem(double value, double lo, double hi);

}  // namespace gwsweep::input_limits
