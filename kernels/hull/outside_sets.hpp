#pragma once
// Part of ConvexHull<D> (kernels/quickhull.hpp), included by kernels/quickhull.cpp only, which
// holds the explicit instantiations: member definitions of one phase of the build.
//
// Outside sets: a point to the first facet it is above; rebuilt when a targeted build falls back
// to the whole build.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "kernels/hull/storage.hpp"
#include "kernels/quickhull.hpp"
#include "kernels/tolerances.hpp"

namespace gwsweep {

template <int D>
void ConvexHull<D>::add_outside(int facet, int point, double dist) {
  Facet& f = facets_[facet];
  if (f.outside_head < 0) outside_facets_.push_back(facet);
  next_point_[point] = f.outside_head;
  f.outside_head = point;
  if (dist > f.furthest_distance) {
    f.furthest_distance = dist;
    f.furthest = point;
  }
}

// Every point but the simplex's own to the first initial facet it is above; the others are
// inside. A point so assigned is pending (above some facet, not added yet).
template <int D>
[[gnu::always_inline]] inline void ConvexHull<D>::assign_initial_outside_sets() {
  const int n = static_cast<int>(points_.size());
  next_point_.assign(n, -1);
  point_pending_.assign(n, 0);
  for (int v : basis_.simplex) next_point_[v] = -2;  // the simplex's own points are not assigned
  for (int i = 0; i < n; ++i) {
    if (next_point_[i] == -2) continue;
    for (int f = 0; f <= D; ++f) {
      const double dist = distance(f, i);
      if (dist > eps_) {
        add_outside(f, i, dist);
        point_pending_[i] = 1;
        break;
      }
    }
  }
}

// Leaving the targeted build for the full one: every pending point to the first live facet it
// is above (the targeted steps kept no outside sets); the others are inside.
template <int D>
void ConvexHull<D>::rebuild_outside_sets() {
  targeting_ = false;
  outside_facets_.clear();
  for (int id = 0; id < used_facets_; ++id) {
    facets_[id].outside_head = -1;
    facets_[id].furthest = -1;
    facets_[id].furthest_distance = 0.0;
  }
  const int n = static_cast<int>(points_.size());
  for (int p = 0; p < n; ++p) {
    if (!point_pending_[p]) continue;
    point_pending_[p] = 0;
    for (int id = 0; id < used_facets_; ++id) {
      if (!alive_[id]) continue;
      const double d = distance(id, p);
      if (d > eps_) {
        add_outside(id, p, d);
        break;
      }
    }
  }
}

}  // namespace gwsweep
