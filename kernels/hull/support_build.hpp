#pragma once
// Part of ConvexHull<D> (kernels/quickhull.hpp), included by kernels/quickhull.cpp only, which
// holds the explicit instantiations: member definitions of one phase of the build.
//
// The hull of a convex body B known only through its support function h (build_by_support; the
// L-infinity kernel's Minkowski sum), grown one support point at a time where the metrics look,
// and why its metrics are B's.
//
// P, the hull of the points so far, lies inside B (each point is B's, B is convex). A facet
// a . x + offset <= 0 of P (a unit, depth = -offset) is *verified* when h(a) <= depth + eps: B
// then lies within eps of the facet's half-space, so the plane supports B (to eps).
// - Q_eps: the ball of radius depth* (P's nearest facet) lies in P, hence in B; once that facet
//   is verified no ball larger than depth* + eps fits in B, so Q_eps(B) = depth* (to eps). In a
//   slice the same holds for P cut by the slice, whose facets are P's facets cut by it.
// - A ray t u leaves P at t_P through facet f (a . u > 0); t_P u is in B, so t_B >= t_P; once f
//   is verified, t_B <= t_P + eps / (a . u). So 1 / t_B = 1 / t_P (to eps, relative to the
//   ray's angle with the facet).
// - A verified facet stays: every later point is B's, so it is at most eps above the facet, never
//   visible from it (visibility needs more than eps); the facet survives every later step.
// - The targets follow the steps without a pass over the hull: a step removes only facets visible
//   from the new point, and the facets it keeps were no nearer the origin (and no earlier on a
//   ray) than the old target, so the new target is the old one, if it survived, or the best of
//   the facets the step created. (A surviving ray exit stays the exit: the segment from the
//   origin to the old exit point lies in the grown hull, and the point is on a facet of it.)
//   Only when the old nearest facet was removed is the nearest searched among all facets (a
//   ray's exit then is among the new facets, or among all when none of those faces the ray).
// - Termination: a query that does not verify its facet returns a point more than eps above it;
//   the step removes that facet, and the point, more than eps outside P, was not a point of P.
//   Every point is one of B's finitely many support points (for the Minkowski sum, one choice
//   per contact), so the build ends; max_points only guards against rounding.
// One point per query, inserted at once: the next query is asked of the grown hull, so no support
// point is added for a target that an earlier point already removed or verified.

#include <cmath>
#include <limits>
#include <vector>

#include "kernels/hull/initial_simplex.hpp"
#include "kernels/hull/storage.hpp"
#include "kernels/quickhull.hpp"
#include "kernels/tolerances.hpp"

namespace gwsweep {

// A support point becomes input point points.size(): the per-point arrays grow with it (within
// their capacity after warm-up: no allocation). Its ridge-key code is its own bit while the
// points fit in 64, as in a build from a fixed point set (exact keys: the hashed keys' pairwise
// check measured three quarters of a support build's time); the 65th point switches every code
// to the hashed ones and re-sums every live facet's key.
template <int D>
void ConvexHull<D>::append_support_point(std::vector<Point>& points, const Point& p) {
  const int i = static_cast<int>(points.size());
  points.push_back(p);
  points_ = std::span<const Point>(points);
  scale_ = std::max(scale_, p.cwiseAbs().maxCoeff());
  if (exact_keys_ && i >= hull_constants::kMaxExactKeyPoints) {
    exact_keys_ = false;
    for (int k = 0; k < i; ++k) code_[k] = hull_detail::hashed_ridge_code(k);
    for (int id = 0; id < used_facets_; ++id) {
      if (!alive_[id]) continue;
      std::uint64_t key = 0;
      for (int v : facets_[id].vertex) key += code_[v];
      facets_[id].key = key;
    }
  }
  code_.push_back(exact_keys_ ? std::uint64_t{1} << i : hull_detail::hashed_ridge_code(i));
  next_point_.push_back(-1);
  point_pending_.push_back(0);
  if constexpr (D == 3) hull_detail::at_least(chain_start_, points.size());
}

// The origin's depth inside live facet f cut by the slice (+inf for a dead facet or one nearly
// parallel to the slice). The slice's coordinates are below D.
template <int D>
double ConvexHull<D>::slice_depth(int f, const HullSlice& slice) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!alive_[f]) return kInf;
  const Plane& plane = planes_[f];
  double free2 = 0.0;
  for (int c : slice.free) free2 += plane.normal[c] * plane.normal[c];
  const double len = std::sqrt(free2);
  if (len < tol::kSliceNormal) return kInf;
  double d = plane.offset;
  for (int j = 0; j < 3; ++j) d += plane.normal[slice.fixed[j]] * slice.values[j];
  return -d / len;
}

// The live facet with the smallest slice depth (the first of equals), -1 when none meets it.
template <int D>
int ConvexHull<D>::nearest_in_slice(const HullSlice& slice) const {
  int best = -1;
  double best_depth = std::numeric_limits<double>::infinity();
  for (int id = 0; id < used_facets_; ++id) {
    const double d = slice_depth(id, slice);
    if (d < best_depth) {
      best_depth = d;
      best = id;
    }
  }
  return best;
}

// Ray k's exit facet after a step that created new_facets_[0, last_created): the old one while it
// lives (the hull only grew, so the old exit point, on a facet that is still the hull's, is still
// where the ray leaves), else the one among the new facets, or among all facets when none of the
// new ones faces the ray: the smallest t = depth / (a . u) over facets heading out along u
// (a . u > tol::kParallel). Candidates are compared by cross-multiplying (both a . u are
// positive), without a division per facet.
template <int D>
void ConvexHull<D>::update_ray_exit(int k, const Point& u, int last_created) {
  const int old = ray_target_[k];
  if (old >= 0 && alive_[old]) return;
  int best = -1;
  double best_depth = 1.0, best_s = 0.0;  // t of the best so far: best_depth / best_s
  auto consider = [&](int f) {
    const double s = planes_[f].normal.dot(u);
    const double depth = depth_[f];
    const bool better = s > tol::kParallel && (best < 0 || depth * best_s < best_depth * s);
    best = better ? f : best;
    best_depth = better ? depth : best_depth;
    best_s = better ? s : best_s;
  };
  for (int i = 0; i < last_created; ++i) consider(new_facets_[i]);
  if (best < 0)
    for (int id = 0; id < used_facets_; ++id)
      if (alive_[id]) consider(id);
  ray_target_[k] = best;
  ray_exit_t_[k] = best < 0 ? std::numeric_limits<double>::infinity() : best_depth / best_s;
}

template <int D>
HullStatus ConvexHull<D>::build_by_support(std::vector<Point>& points, double eps,
                                           std::span<const Point> rays, SupportOracle<D>& oracle,
                                           int max_points, const HullSlice* slice) {
  small_active_ = false;
  stopped_early_ = false;
  targeting_ = false;
  support_queries_ = 0;
  support_insertions_ = 0;
  start_build(points, eps);
  const int n = static_cast<int>(points.size());
  if (n > max_points) return status_ = HullStatus::too_many_points;
  compute_affine_basis<D>(points_, eps, residual_, basis_);
  if (basis_.dim < 0) return status_ = HullStatus::empty;
  if (basis_.dim < D) return status_ = HullStatus::not_full_dimensional;
  assign_ridge_codes();
  if (!make_initial_simplex()) return status_ = HullStatus::numerical_failure;
  assign_initial_outside_sets();
  if (!build_whole()) return status_ = HullStatus::numerical_failure;
  targeting_ = true;  // from here every point is inserted as it arrives: no outside sets

  const int n_rays = static_cast<int>(rays.size());
  ray_target_.assign(n_rays, -1);
  ray_exit_t_.assign(n_rays, std::numeric_limits<double>::infinity());
  auto depth_of = [&](int f) { return slice ? slice_depth(f, *slice) : depth_[f]; };
  int nearest = -1;
  int last_created = 0;  // facets created by the last step: new_facets_[0, last_created)
  bool first = true;     // the targets are searched among all facets once
  Point apex;
  for (;;) {
    if (nearest < 0 || !alive_[nearest]) {
      nearest = slice ? nearest_in_slice(*slice) : nearest_facet();
    } else {
      for (int i = 0; i < last_created; ++i) {
        const int id = new_facets_[i];
        nearest = depth_of(id) < depth_of(nearest) ? id : nearest;
      }
    }
    for (int k = 0; k < n_rays; ++k)
      if (rays[k].squaredNorm() > 0.0) update_ray_exit(k, rays[k], first ? 0 : last_created);
    first = false;

    int target = nearest >= 0 && !final_[nearest] ? nearest : -1;
    for (int k = 0; k < n_rays && target < 0; ++k) {
      const int t = ray_target_[k];
      target = t >= 0 && !final_[t] ? t : -1;
    }
    if (target < 0) break;  // every target verified

    const Point a = planes_[target].normal;
    ++support_queries_;
    oracle.support(a, apex);
    // Measured from the point, as every visibility test is (h(a) is a . apex up to rounding).
    const double dist = a.dot(apex) + planes_[target].offset;
    if (!(dist > eps_)) {
      final_[target] = 1;
      last_created = 0;
      continue;
    }
    if (static_cast<int>(points.size()) >= max_points) return status_ = HullStatus::too_many_points;
    const int index = static_cast<int>(points.size());
    append_support_point(points, apex);
    ++support_insertions_;
    if (!add_point(target, index, dist)) return status_ = HullStatus::numerical_failure;
    last_created = n_horizon_;
  }
  nearest_depth_ = nearest < 0 ? 0.0 : depth_of(nearest);
  pack();
  return status_ = HullStatus::ok;
}

}  // namespace gwsweep
