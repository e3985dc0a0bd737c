#include "engine/formats/input_limits.hpp"

#include <cstdio>

namespace gwsweep::input_limits {
namespace {

std::string shortest(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace

std::string range_problem(double value, double lo, double hi) {
  if (value >= lo && value <= hi) return {};
  return "must be in [" + shortest(lo) + ", " + shortest(hi) + "], got " + shortest(value) +
         " (docs/input-limits.md)";
}

}  // namespace gwsweep::input_limits
