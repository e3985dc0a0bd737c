#pragma once
// Part of ConvexHull<D> (kernels/quickhull.hpp), included by kernels/quickhull.cpp only, which
// holds the explicit instantiations: member definitions of one phase of the build.
//
// Facet storage: grow-only scratch and the per-facet arrays.

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "kernels/hull/constants.hpp"
#include "kernels/quickhull.hpp"

namespace gwsweep {
namespace hull_detail {
// Bits set in a 6-bit mask (std::popcount is a library call without -mpopcnt).
constexpr std::array<std::uint8_t, 64> kBitCount = [] {
  std::array<std::uint8_t, 64> t{};
  for (int m = 0; m < 64; ++m) t[m] = static_cast<std::uint8_t>((m & 1) + t[m >> 1]);
  return t;
}();
// Grow-only scratch: the vector's size is its capacity, and callers keep their own counts.
template <class T>
[[gnu::noinline]] void grow_to(std::vector<T>& v, std::size_t n) {
  v.resize(std::max(n, 2 * v.size()));
}
template <class T>
inline T* at_least(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) [[unlikely]]
    grow_to(v, n);
  return v.data();
}
}  // namespace hull_detail

// The per-facet arrays keep their size between builds; they only grow, geometrically.
template <int D>
[[gnu::noinline]] void ConvexHull<D>::grow_facet_arrays() {
  const std::size_t size = std::max(hull_constants::kFirstFacetCapacity, 2 * facets_.size());
  facets_.resize(size);
  planes_.resize(size);
  mark_.resize(size, 0);
  visible_flag_.resize(size, 0);
  alive_.resize(size, 0);
  final_.resize(size, 0);
  depth_.resize(size, std::numeric_limits<double>::infinity());
  apex_distance_.resize(size, 0.0);
  plane_error_.resize(size, 0.0);
  cone_.resize(size);
  horizon_mask_.resize(size, 0);
}

template <int D>
inline int ConvexHull<D>::allocate_facet() {
  int id;
  if (n_free_ > 0) {
    id = free_facets_[--n_free_];
  } else {
    id = used_facets_++;
    if (id >= static_cast<int>(facets_.size())) grow_facet_arrays();
  }
  // mark_ and visible_flag_ need no reset: a freed facet's flag was cleared when it was freed,
  // and its mark is from an earlier step (stamps only grow; a wrap clears every mark).
  Facet& f = facets_[id];
  f.outside_head = -1;
  f.furthest = -1;
  f.furthest_distance = 0.0;
  alive_[id] = 1;
  final_[id] = 0;
  return id;
}

}  // namespace gwsweep
