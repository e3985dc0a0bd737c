#include "bench/ring_disturbances.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace gwsweep::bench {

std::vector<Wrench> ring_disturbances(const TorqueFrame& frame, double radius, int count) {
  constexpr int kBins = 10;
  constexpr double kRingRadius = 60.0;  // mm
  const Vec3 weight(0, 0, -0.981);      // 100 g under gravity, N
  std::vector<Wrench> out;
  for (int k = 0; k < count; ++k) {
    Vec3 torque = Vec3::Zero(), force = Vec3::Zero();
    for (int bin : {k, k + 3 + k % 3}) {
      const double a = 2 * M_PI * bin / kBins;
      const Vec3 at(kRingRadius * std::cos(a), kRingRadius * std::sin(a), -radius);
      force += weight;
      torque += (at - frame.reference).cross(weight);
    }
    out.push_back(to_wrench(force, torque, frame));
  }
  return out;
}

}  // namespace gwsweep::bench
