#pragma once
// Order statistics shared by the bootstrap (stats/bootstrap.cpp) and the trial comparisons
// (stats/trial_analysis.cpp).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace gwsweep {

/// The midpoint of two ordered values, without overflow; +inf if either is +inf.
inline double midpoint(double a, double b) { return a == b ? a : a / 2 + b / 2; }

/// Type-7 quantile (linear between order statistics) of sorted values, p clamped to [0, 1];
/// an infinite neighbour gives the infinity. Precondition: `sorted` is not empty.
inline double quantile(const std::vector<double>& sorted, double p) {
  const double h = double(sorted.size() - 1) * std::clamp(p, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  const double frac = h - double(lo);
  const double x = sorted[lo], y = sorted[lo + 1];
  if (frac == 0.0 || x == y) return x;
  if (std::isinf(x)) return x;
  if (std::isinf(y)) return y;
  return x + frac * (y - x);
}

}  // namespace gwsweep
