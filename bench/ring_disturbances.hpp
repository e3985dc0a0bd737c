#pragma once
// The benchmarks' disturbances: two 100 g weights in bins of a ring of 10 bins (radius 60 mm) at
// the height of the sphere's base, in the reference apparatus's style. Shared by kernel_bench and
// tools/kernel_profile, so that both time the same grasps.

#include <vector>

#include "kernels/wrench.hpp"

namespace gwsweep::bench {

/// `count` disturbances for a sphere of radius `radius` (base at z = -radius): disturbance k holds
/// weights in bins k and k + 3 + k % 3, as wrenches in `frame`.
std::vector<Wrench> ring_disturbances(const TorqueFrame& frame, double radius, int count);

}  // namespace gwsweep::bench
