// ConvexHull<D>: the build as a page of named steps. Each phase's member definitions are in
// kernels/hull/ (headers private to this file, so that the explicit instantiations below see every
// definition and the hot phases inline into each other as they did in one file):
//
//   storage.hpp           grow-only scratch, the per-facet arrays, facet slots
//   planes.hpp            a facet's plane by elimination; a new facet's plane rotated about its ridge
//   outside_sets.hpp      points to the first facet they are above; the rebuild after a targeted build
//   cone_linking.hpp      pairing the new facets' ridges: horizon chain, ridge keys, walks
//   horizon_and_cone.hpp  one quickhull step: visible facets, horizon, cone, reassignment
//   initial_simplex.hpp   ridge-key codes and the initial simplex's facets
//   whole_build.hpp       steps until no facet has an outside set
//   targeted_build.hpp    steps on the target facets only, until each is final
//   support_build.hpp     a body's hull from its support function, refining only the targets
//   pack.hpp              the live facets into structure-of-arrays storage
//   facet_count.hpp       the merged facet count

#include "kernels/quickhull.hpp"

#include "kernels/hull/storage.hpp"
#include "kernels/hull/planes.hpp"
#include "kernels/hull/outside_sets.hpp"
#include "kernels/hull/cone_linking.hpp"
#include "kernels/hull/horizon_and_cone.hpp"
#include "kernels/hull/initial_simplex.hpp"
#include "kernels/hull/whole_build.hpp"
#include "kernels/hull/targeted_build.hpp"
#include "kernels/hull/support_build.hpp"
#include "kernels/hull/pack.hpp"
#include "kernels/hull/facet_count.hpp"

namespace gwsweep {

template <int D>
HullStatus ConvexHull<D>::build(std::span<const Point> points, double eps) {
  return build_impl(points, eps, {}, false);
}

template <int D>
HullStatus ConvexHull<D>::build_targeted(std::span<const Point> points, double eps,
                                         std::span<const Point> rays) {
  return build_impl(points, eps, rays, true);
}

// 3-D, 4 to SmallHull3::kMaxPoints points, automatic linking: SmallHull3's build. True when it
// accepted the input (the hull is then SmallHull3's).
template <int D>
[[gnu::always_inline]] inline bool ConvexHull<D>::build_small_hull(std::span<const Point> points,
                                                                   double eps,
                                                                   std::span<const Point> rays,
                                                                   bool targeted) {
  if constexpr (D == 3) {
    if (linking_ == Linking::automatic &&
        static_cast<int>(points.size()) <= SmallHull3::kMaxPoints && points.size() >= 4) {
      if (!small_) small_ = std::make_unique<SmallHull3>();
      if (targeted ? small_->build_targeted(points, eps, rays) : small_->build(points, eps)) {
        small_active_ = true;
        stopped_early_ = !small_->whole();
        basis_.dim = 3;
        return true;
      }
    }
  }
  return false;
}

// The build's state for a new input: nothing built, nothing packed.
template <int D>
[[gnu::always_inline]] inline void ConvexHull<D>::start_build(std::span<const Point> points,
                                                              double eps) {
  points_ = points;
  eps_ = eps;
  scale_ = 0.0;
  for (const Point& p : points) scale_ = std::max(scale_, p.cwiseAbs().maxCoeff());
  used_facets_ = 0;
  n_free_ = 0;
  created_ = D + 1;
  outside_facets_.clear();
  packed_count_ = 0;
}

// Targeting needs finite rays (a ray with an infinite or NaN coordinate has no exit facet to aim
// at), and at most kMaxTargetedPoints points; otherwise the whole hull.
template <int D>
[[gnu::always_inline]] inline bool ConvexHull<D>::can_target(std::span<const Point> rays) const {
  bool finite = true;
  for (const Point& u : rays) finite &= u.allFinite();
  return finite && static_cast<int>(points_.size()) <= kMaxTargetedPoints;
}

template <int D>
HullStatus ConvexHull<D>::build_impl(std::span<const Point> points, double eps,
                                     std::span<const Point> rays, bool targeted) {
  small_active_ = false;
  stopped_early_ = false;
  targeting_ = false;
  if (build_small_hull(points, eps, rays, targeted)) return status_ = HullStatus::ok;
  start_build(points, eps);
  if (static_cast<long long>(points.size()) > kMaxPoints)
    return status_ = HullStatus::too_many_points;
  compute_affine_basis<D>(points, eps, residual_, basis_);
  if (basis_.dim < 0) return status_ = HullStatus::empty;
  if (basis_.dim < D) return status_ = HullStatus::not_full_dimensional;
  assign_ridge_codes();
  if (!make_initial_simplex()) return status_ = HullStatus::numerical_failure;
  assign_initial_outside_sets();
  if (targeted && can_target(rays)) {
    const int outcome = build_targets(rays);
    if (outcome < 0) return status_ = HullStatus::numerical_failure;
    if (outcome == 0) {
      stopped_early_ = true;
      pack();
      return status_ = HullStatus::ok;
    }
  }
  if (!build_whole()) return status_ = HullStatus::numerical_failure;
  pack();
  return status_ = HullStatus::ok;
}

template class ConvexHull<2>;
template class ConvexHull<3>;
template class ConvexHull<4>;
template class ConvexHull<5>;
template class ConvexHull<6>;

}  // namespace gwsweep
