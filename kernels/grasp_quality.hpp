#pragma once
// The kernel's entry point: from a grasp's wrench set to force closure, Q_eps and a batch of Q_w
// (docs/semantics.md sections 3 and 4). Degenerate input is reported as values, never thrown.

#include <array>
#include <memory>
#include <span>

#include "kernels/wrench.hpp"

namespace gwsweep {

enum class SpaceKind {
  full6d,  ///< the full 6-D hull
  slice,   ///< the 6-D hull cut by the 3-D subspace where the fixed coordinates take given values
  projection,  ///< the 3-D hull of the wrenches' free coordinates (the shadow)
};

/// The name a space kind has on the command line, in study files and in recorded settings
/// (`--space 6d|slice|projection`).
constexpr const char* space_kind_name(SpaceKind kind) {
  switch (kind) {
    case SpaceKind::full6d:
      return "6d";
    case SpaceKind::slice:
      return "slice";
    case SpaceKind::projection:
      return "projection";
  }
  return "?";
}

/// Which space the metrics are computed in. `free` lists the three free coordinates (strictly
/// increasing); for `slice`, `fixed_values` gives the other three coordinates' values, in
/// increasing coordinate order (default fx = fy = tz = 0).
struct Space {
  SpaceKind kind = SpaceKind::full6d;
  std::array<int, 3> free = {kFz, kTx, kTy};
  std::array<double, 3> fixed_values = {0.0, 0.0, 0.0};
};

/// How the hull build went. numerical_failure means rounding broke the hull's topology even after
/// a retry with a 100x thicker tolerance (never seen in the tests), or the grasp has more than 2^30
/// wrenches; the metrics are then reported as for a hull that is not full-dimensional.
/// non_finite_input: a wrench has a NaN or infinite coordinate (or the sum of the wrenches'
/// squared norms overflows, |w| beyond about 1e150): no hull is built, force_closure is false,
/// q_eps and q_eps_signed are 0, n_facets 0, and every Q_w is +inf (nothing is certified).
enum class QualityStatus {
  ok,
  not_full_dimensional,
  no_wrenches,
  numerical_failure,
  non_finite_input
};

/// What the metrics say about one grasp. See docs/semantics.md section 4 and docs/conventions.md.
struct QualityResult {
  QualityStatus status = QualityStatus::ok;
  bool force_closure = false;
  double q_eps = 0.0;         ///< max(0, q_eps_signed); 0 when the hull is not full-dimensional
  double q_eps_signed = 0.0;  ///< min over facets of -offset; 0 when not full-dimensional
  int n_facets = 0;    ///< facets after merging coplanar simplices; 0 when not full-dimensional,
                       ///< -1 on a full-dimensional hull when not counted (QualityOptions)
  int affine_dim = 0;  ///< affine dimension of the wrench set in the chosen space
  bool full_dimensional = false;
};

/// What evaluate_quality computes beyond the hull, Q_eps and Q_w.
struct QualityOptions {
  /// Count the facets after merging coplanar simplices (QualityResult::n_facets; in `slice`
  /// space this builds the slice's dual hull). The count needs the whole hull. With false,
  /// n_facets is -1 and, in `6d` and `projection` space, only the facets that Q_eps and the Q_w
  /// rays read are built when the origin is strictly inside (ConvexHull::build_targeted):
  /// 3.9x faster on a 6-D pcwf-8 tripod, 2.3x in 3-D; the other outputs are the same up to
  /// rounding (within 1e-9 relative; the tests hold both to Qhull and the LP).
  bool count_facets = true;
};

/// Reusable scratch memory for evaluate_quality. Grows to the largest grasp seen and is then
/// reused, so steady-state evaluation does not allocate. One per thread; not thread-safe.
class QualityWorkspace {
 public:
  QualityWorkspace();
  ~QualityWorkspace();
  QualityWorkspace(QualityWorkspace&&) noexcept;
  QualityWorkspace& operator=(QualityWorkspace&&) noexcept;
  struct Impl;
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Evaluates one grasp.
/// - wrenches: the grasp's generated wrenches (6-D wrench coordinates), finite values.
/// - disturbances: external disturbance wrenches w in wrench coordinates; q_w[k] receives the
///   minimum total normal force that resists disturbances[k] (the grasp applies -w), +inf when
///   the grasp cannot resist it, 0 for w = 0. In `projection` space only the free coordinates
///   of w are used; in `slice` space Q_w is the 6-D value.
/// Precondition: q_w.size() == disturbances.size().
QualityResult evaluate_quality(std::span<const Wrench> wrenches,
                               std::span<const Wrench> disturbances, const Space& space,
                               QualityWorkspace& workspace, std::span<double> q_w,
                               const QualityOptions& options = {});

template <int D>
class ConvexHull;

/// The hulls that the last evaluate_quality call on `workspace` built, read-only, for drawing
/// them (viz/gws_scene.cpp) and for tests; valid until the next call. Outside the hot path: they
/// only return references. What they hold depends on that call:
/// - projection_hull: in `projection` space, the 3-D hull of the projected wrenches (facet
///   vertices index the wrenches in input order); whole when QualityOptions::count_facets was
///   true, else possibly the targeted subset (ConvexHull::whole()).
/// - wrench_hull_6d: in `6d` and `slice` space, the 6-D hull of the wrenches (always whole in
///   `slice` space, whose metrics read every facet).
/// Either is meaningful only when the call's result is full_dimensional (otherwise the
/// workspace may hold a hull of the wrenches and the origin, built for Q_w).
const ConvexHull<3>& projection_hull(const QualityWorkspace& workspace);
const ConvexHull<6>& wrench_hull_6d(const QualityWorkspace& workspace);

}  // namespace gwsweep
