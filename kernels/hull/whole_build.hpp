#pragma once
// Part of ConvexHull<D> (kernels/quickhull.hpp), included by kernels/quickhull.cpp only, which
// holds the explicit instantiations: member definitions of one phase of the build.
//
// The whole build's loop: quickhull steps until no facet has an outside set.

#include <cstddef>

#include "kernels/quickhull.hpp"

namespace gwsweep {

// Each step adds the point furthest above its facet over all facets with outside sets (dead ones
// are dropped on the way): far points first make the intermediate hulls large early, so fewer
// facets are built only to be deleted. False on a numerical failure.
template <int D>
[[gnu::always_inline]] inline bool ConvexHull<D>::build_whole() {
  while (!outside_facets_.empty()) {
    std::size_t best = 0, kept = 0;
    double best_distance = -1.0;
    for (std::size_t k = 0; k < outside_facets_.size(); ++k) {
      const int f = outside_facets_[k];
      if (!alive_[f] || facets_[f].outside_head < 0) continue;
      const double d = facets_[f].furthest_distance;
      if (d > best_distance) {
        best_distance = d;
        best = kept;
      }
      outside_facets_[kept++] = f;
    }
    outside_facets_.resize(kept);
    if (kept == 0) break;
    const int f = outside_facets_[best];
    outside_facets_[best] = outside_facets_.back();
    outside_facets_.pop_back();
    if (!add_point(f, facets_[f].furthest, facets_[f].furthest_distance)) return false;
  }
  return true;
}

}  // namespace gwsweep
