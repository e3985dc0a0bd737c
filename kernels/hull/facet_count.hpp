#pragma once
// Part of ConvexHull<D> (kernels/quickhull.hpp), included by kernels/quickhull.cpp only, which
// holds the explicit instantiations: member definitions of one phase of the build.
//
// The merged facet count: adjacent coplanar simplices grouped by a union-find.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "kernels/hull/storage.hpp"
#include "kernels/hull/union_find.hpp"
#include "kernels/quickhull.hpp"
#include "kernels/tolerances.hpp"

namespace gwsweep {

template <int D>
int ConvexHull<D>::merged_facet_count() {
  if (status_ != HullStatus::ok) return 0;
  if (stopped_early_) return -1;
  if (small_active_) return small_->merged_facet_count();
  const int n = static_cast<int>(facets_.size());
  union_parent_.resize(n);
  for (int k = 0; k < packed_count_; ++k) union_parent_[packed_facet_[k]] = packed_facet_[k];
  // Two adjacent simplices are one facet when each one's vertex off the shared ridge lies on the
  // other's plane (within eps). First the adjacent pairs are listed once each (f < g, appended
  // without a branch: which side is smaller is a coin flip); then both tests run on every pair.
  std::array<int, 2>* const pairs =
      hull_detail::at_least(merge_pairs_, static_cast<std::size_t>(D) * packed_count_);
  int n_pairs = 0;
  for (int k = 0; k < packed_count_; ++k) {
    const int id = packed_facet_[k];
    const Facet& f = facets_[id];
    for (int s = 0; s < D; ++s) {
      pairs[n_pairs] = {id, s};
      n_pairs += f.neighbor[s] > id;
    }
  }
  int n_coplanar = 0;  // coplanar pairs overwrite the list's front as it is consumed
  for (int p = 0; p < n_pairs; ++p) {
    // The neighbours' planes are scattered over the facet arrays: fetch a few pairs ahead so
    // that the cache misses overlap.
    constexpr int kAhead = hull_constants::kMergePrefetchAhead;
    if (p + kAhead < n_pairs) {
      const auto [ahead, ahead_slot] = pairs[p + kAhead];
      const int neighbor_ahead = facets_[ahead].neighbor[ahead_slot];
      __builtin_prefetch(&planes_[neighbor_ahead]);
      __builtin_prefetch(&facets_[neighbor_ahead].key);
    }
    // Both tests run for every pair and coplanar pairs are appended without a branch: about
    // one pair in five passes the first test, too many to predict.
    const auto [id, s] = pairs[p];
    const Facet& f = facets_[id];
    const int g_id = f.neighbor[s];
    const Facet& g = facets_[g_id];
    // g's vertex off the shared ridge: with point bits for codes it is the one bit of g's key
    // that f's lacks; otherwise found by g's slot that points back at f.
    int g_vertex;
    if (exact_keys_) {
      g_vertex = std::countr_zero(g.key & ~f.key);
    } else {
      int g_slot = 0;
      for (int k = 0; k < D; ++k) g_slot = g.neighbor[k] == id ? k : g_slot;
      g_vertex = g.vertex[g_slot];
    }
    const bool coplanar = (std::abs(distance(g_id, f.vertex[s])) <= eps_) &
                          (std::abs(distance(id, g_vertex)) <= eps_);
    pairs[n_coplanar] = {id, g_id};
    n_coplanar += coplanar;
  }
  return hull_detail::count_merged_groups(union_parent_.data(), pairs, n_coplanar, packed_count_);
}

}  // namespace gwsweep
