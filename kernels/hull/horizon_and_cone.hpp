#pragma once
// Part of ConvexHull<D> (kernels/quickhull.hpp), included by kernels/quickhull.cpp only, which
// holds the explicit instantiations: member definitions of one phase of the build.
//
// One quickhull step: the visible facets and their horizon, the cone over it from the apex, the
// reassignment of the removed facets' outside sets.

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

// One quickhull step: adds outside point `apex`, which is above `start_facet` by apex_dist > eps.
template <int D>
bool ConvexHull<D>::add_point(int start_facet, int apex, double apex_dist) {
  if (++stamp_ == 0) {  // wrapped: forget every old mark
    std::fill(mark_.begin(), mark_.end(), 0u);
    stamp_ = 1;
  }

  // Visible facets: breadth-first from the start facet through neighbours with the apex
  // strictly above their plane (by more than eps). Connected by construction. The same pass
  // collects the horizon ridges: a visible facet's ridge whose neighbour is not visible (each
  // neighbour is classified before its flag is read). Appends are branch-free (write, then
  // advance the count by the condition).
  const std::size_t bound = static_cast<std::size_t>(used_facets_);
  int* const visible = hull_detail::at_least(visible_, bound);
  std::array<int, 2>* const horizon = hull_detail::at_least(horizon_, D * bound);
  Facet* const facets = facets_.data();
  std::uint32_t* const mark = mark_.data();
  unsigned char* const flag = visible_flag_.data();
  double* const apex_distance = apex_distance_.data();
  const std::uint32_t stamp = stamp_;
  const Point apex_point = points_[apex];
  const double eps = eps_;
  mark[start_facet] = stamp;
  flag[start_facet] = 1;
  apex_distance[start_facet] = apex_dist;
  visible[0] = start_facet;
  int n_visible = 1, n_horizon = 0;
  unsigned char* const own_horizon = horizon_mask_.data();
  for (int q = 0; q < n_visible; ++q) {
    const int v = visible[q];
    unsigned own = 0;
    for (int s = 0; s < D; ++s) {
      // Whether the neighbour was classified already is a coin flip, so it is classified again
      // (same distance, same answer) instead of branching; it joins the queue only once.
      const int nb = facets[v].neighbor[s];
      const bool fresh = mark[nb] != stamp;
      mark[nb] = stamp;
      const double dist = planes_[nb].normal.dot(apex_point) + planes_[nb].offset;
      apex_distance[nb] = dist;
      const bool vis = dist > eps;
      flag[nb] = vis;
      visible[n_visible] = nb;
      n_visible += fresh & vis;
      horizon[n_horizon] = {v, s};
      n_horizon += !flag[nb];
      own |= static_cast<unsigned>(!flag[nb]) << s;
    }
    own_horizon[v] = static_cast<unsigned char>(own);
  }
  n_horizon_ = n_horizon;
  created_ += n_horizon;

  // Cone from the apex over the horizon. The new facet keeps the visible facet's vertex order
  // with the apex in the slot of the vertex it replaces, so neighbour slots stay aligned.
  int* const created = hull_detail::at_least(new_facets_, static_cast<std::size_t>(n_horizon));
  const std::uint64_t apex_code = code_[apex];
  for (int i = 0; i < n_horizon; ++i) {
    const auto [v, s] = horizon[i];
    const int nf = allocate_facet();
    Facet& f = facets_[nf];  // allocate_facet may have grown the arrays
    const Facet& vis = facets_[v];
    f.vertex = vis.vertex;
    f.vertex[s] = apex;
    f.key = vis.key - code_[vis.vertex[s]] + apex_code;
    const int outside = vis.neighbor[s];
    f.neighbor[s] = outside;
    Facet& out = facets_[outside];
    int back = 0;
    for (int j = 0; j < D; ++j) back = out.neighbor[j] == v ? j : back;
    out.neighbor[back] = nf;
    cone_[v][s] = nf;
    if (!rotate_plane(nf, v, outside)) return false;
    created[i] = nf;
  }
  const bool linked = linking_ == Linking::walks
                          ? link_cone_by_walks()
                          : (linking_ == Linking::automatic && link_cone_in_order()) ||
                                link_cone_by_keys() || link_cone_by_walks();
  if (!linked) return false;

  // Reassign the visible facets' outside points: a point above a removed facet and outside the
  // new hull is above one of the new facets (Barber, Dobkin & Huhdanpaa 1996), so only new
  // facets are tested. Points above none are inside and are dropped.
  point_pending_[apex] = 0;
  // While targeting (build_targets) no outside sets are kept: the targets' checks test every
  // pending point, so the reassignment is skipped.
  for (int q = 0; q < n_visible && !targeting_; ++q) {
    int p = facets_[visible[q]].outside_head;
    while (p >= 0) {
      const int next = next_point_[p];
      if (p != apex) {
        for (int i = 0; i < n_horizon; ++i) {
          const double dist = distance(created[i], p);
          if (dist > eps) {
            add_outside(created[i], p, dist);
            break;
          }
        }
      }
      p = next;
    }
  }
  int* const free_list =
      hull_detail::at_least(free_facets_, static_cast<std::size_t>(used_facets_));
  for (int q = 0; q < n_visible; ++q) {
    const int v = visible[q];
    alive_[v] = 0;
    depth_[v] = std::numeric_limits<double>::infinity();  // never the nearest facet
    visible_flag_[v] = 0;
    facets_[v].outside_head = -1;
    free_list[n_free_++] = v;
  }
  return true;
}

}  // namespace gwsweep
