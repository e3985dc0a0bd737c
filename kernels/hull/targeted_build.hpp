#pragma once
// Part of ConvexHull<D> (kernels/quickhull.hpp), included by kernels/quickhull.cpp only, which
// holds the explicit instantiations: member definitions of one phase of the build.
//
// The targeted build (build_targeted): only the target facets are refined, until each is final.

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

// The pending point furthest above `facet` by more than eps (-1 when none): the next apex that
// makes the facet final, as quickhull would choose it for that facet. Branch-free: a maximum,
// then the first point that has it (whether a point is pending, and whether it beats the best so
// far, are coin flips).
template <int D>
int ConvexHull<D>::furthest_pending_above(int facet, double& distance_out) {
  const int n = static_cast<int>(points_.size());
  const unsigned char* const pending = point_pending_.data();
  const Plane& plane = planes_[facet];
  double* const d = hull_detail::at_least(point_scratch_, static_cast<std::size_t>(n));
  double best = eps_;
  for (int p = 0; p < n; ++p) {
    d[p] = pending[p] ? plane.normal.dot(points_[p]) + plane.offset : -1.0;
    best = std::max(best, d[p]);
  }
  distance_out = best;
  if (!(best > eps_)) return -1;
  for (int p = 0; p < n; ++p)
    if (d[p] == best) return p;
  return -1;
}

// The live facet nearest the origin (smallest depth; a dead facet's depth is +inf), by a minimum
// and then the first facet that has it.
template <int D>
int ConvexHull<D>::nearest_facet() const {
  const double* const depth = depth_.data();
  double m = std::numeric_limits<double>::infinity();
  for (int id = 0; id < used_facets_; ++id) m = std::min(m, depth[id]);
  for (int id = 0; id < used_facets_; ++id)
    if (depth[id] == m) return alive_[id] ? id : -1;
  return -1;
}

// The facet among `ids` (live ones) through which the ray from the origin along u leaves the
// hull, when the origin is inside it: the largest (a . u) / depth. A maximum, then the first.
template <int D>
int ConvexHull<D>::ray_facet(const int* ids, int count, const Point& u) {
  double* const q = hull_detail::at_least(point_scratch_, static_cast<std::size_t>(count));
  double best = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < count; ++k) {
    const int id = ids[k];
    q[k] = planes_[id].normal.dot(u) / depth_[id];
    best = std::max(best, q[k]);
  }
  for (int k = 0; k < count; ++k)
    if (q[k] == best) return ids[k];
  return -1;
}

// Builds only the part of the hull that Q_eps and the rays need, when the origin is inside.
// Returns 0 when every target facet is final (the hull built so far gives exact metrics: see
// build_targeted), 1 when the full build must go on (the origin is not strictly inside), -1 on
// a numerical failure.
template <int D>
int ConvexHull<D>::build_targets(std::span<const Point> rays) {
  targeting_ = true;
  const int n_rays = static_cast<int>(rays.size());
  ray_target_.assign(n_rays, -1);
  int* const ray_target = ray_target_.data();
  live_ray_.resize(n_rays);
  for (int k = 0; k < n_rays; ++k)
    live_ray_[k] = rays[k].squaredNorm() > 0.0;  // zero rays have no exit
  const unsigned char* const live_ray = live_ray_.data();
  int nearest = nearest_facet();
  int last_created = 0;  // facets created by the last step: new_facets_[0, last_created)
  for (;;) {
    // The nearest facet: the old one if it survived, unless a new facet is nearer.
    if (nearest < 0 || !alive_[nearest]) {
      nearest = nearest_facet();
    } else {
      for (int k = 0; k < last_created; ++k) {
        const int id = new_facets_[k];
        nearest = depth_[id] < depth_[nearest] ? id : nearest;
      }
    }
    if (nearest < 0) return -1;
    int apex = -1, target = -1;
    double apex_dist = 0.0;
    if (!(depth_[nearest] > eps_)) {
      // The origin is not strictly inside yet: grow towards it, or stop targeting when the
      // facet that keeps it out is final (no force closure: the full build follows). The rays'
      // exit facets are found afresh once it is inside.
      for (int k = 0; k < n_rays; ++k) ray_target[k] = -1;
      apex = furthest_pending_above(nearest, apex_dist);
      target = nearest;
      if (apex < 0) {
        rebuild_outside_sets();
        return 1;
      }
    } else {
      // Ray targets: a ray's exit facet changes only when it is removed, and then the new one is
      // among the facets just created (the old exit point is now inside the hull).
      int n_live = -1;  // live facets listed in target_scratch_ (-1: not listed this step)
      for (int k = 0; k < n_rays; ++k) {
        if (!live_ray[k]) continue;
        const int t = ray_target[k];
        if (t < 0) {
          // First time inside: the exit facet among all live facets.
          if (n_live < 0) {
            n_live = 0;
            int* const ids =
                hull_detail::at_least(target_scratch_, static_cast<std::size_t>(used_facets_));
            for (int id = 0; id < used_facets_; ++id) {
              ids[n_live] = id;
              n_live += alive_[id];
            }
          }
          ray_target[k] = ray_facet(target_scratch_.data(), n_live, rays[k]);
        } else if (!alive_[t]) {
          ray_target[k] = ray_facet(new_facets_.data(), last_created, rays[k]);
        }
        if (ray_target[k] < 0) return -1;
      }
      // The first target facet that is not final yet gets its furthest pending point.
      for (int k = -1; k < n_rays && apex < 0; ++k) {
        if (k >= 0 && !live_ray[k]) continue;
        const int t = k < 0 ? nearest : ray_target[k];
        if (final_[t]) continue;
        apex = furthest_pending_above(t, apex_dist);
        target = t;
        if (apex < 0) final_[t] = 1;
      }
      if (apex < 0) {
        // Every target is final: the metrics are read off them.
        nearest_depth_ = depth_[nearest];
        ray_ratio_.resize(n_rays);
        for (int k = 0; k < n_rays; ++k)
          ray_ratio_[k] = live_ray[k]
                              ? planes_[ray_target[k]].normal.dot(rays[k]) / depth_[ray_target[k]]
                              : 0.0;
        return 0;
      }
    }
    // The visibility search starts at the target, which the apex is above by more than eps.
    if (!add_point(target, apex, apex_dist)) return -1;
    last_created = n_horizon_;
  }
}

}  // namespace gwsweep
