#pragma once
// The thickness tolerance the tests give a hull built directly (not through evaluate_quality):
// the kernel's rule, tol::kRelative times the largest norm of the points.

#include <algorithm>
#include <vector>

#include <Eigen/Core>

#include "kernels/tolerances.hpp"

namespace gwsweep::oracle {

template <int D>
double hull_eps(const std::vector<Eigen::Matrix<double, D, 1>>& points) {
  double largest = 0;
  for (const auto& p : points) largest = std::max(largest, p.norm());
  return tol::kRelative * largest;
}

}  // namespace gwsweep::oracle
