#pragma once
// The L-infinity grasp wrench space (docs/semantics.md section 10): each contact's normal force is
// at most 1, so the GWS is the Minkowski sum S = sum_i conv({0} + W_i) of the contacts' wrench
// sets. Its (m+1)^k candidate vertices are never enumerated: S is reached through its support
// function h(u) = sum_i max(0, max_j <u, w_ij>) by an expanding inner polytope
// (docs/kernel.md, "The L-infinity GWS"). Degenerate input is reported as values, never thrown.

#include <memory>
#include <span>

#include "kernels/grasp_quality.hpp"
#include "kernels/wrench.hpp"

namespace gwsweep {

/// Which grasp wrench space the metrics measure (docs/semantics.md section 10): l1, the convex hull
/// of the contacts' wrenches (total normal force at most 1: evaluate_quality), or linf, their
/// Minkowski sum (each contact's normal force at most 1: evaluate_quality_linf).
enum class GwsNorm { l1, linf };

/// Reusable scratch memory for evaluate_quality_linf: grows to the largest grasp seen and is then
/// reused, so steady-state evaluation does not allocate. One per thread; not thread-safe.
class LinfWorkspace {
 public:
  LinfWorkspace();
  ~LinfWorkspace();
  LinfWorkspace(LinfWorkspace&&) noexcept;
  LinfWorkspace& operator=(LinfWorkspace&&) noexcept;
  struct Impl;
  Impl& impl() { return *impl_; }

  /// What the last evaluation did (for tests and benchmarks): support points in the final inner
  /// polytope (the origin included), support points inserted one quickhull step each after the
  /// seed hull ("rounds"), and support-function queries.
  int last_points() const;
  int last_rounds() const;
  int last_queries() const;
  /// The final hull of P: its simplicial facets, and how many facets its build created in all
  /// (the seed hull's and every insertion's; what the build's time follows).
  int last_hull_facets() const;
  int last_facets_created() const;
  /// Open rays (w != 0, finite) whose Q_w the certified LP answered (kernels/ray_exit_lp.hpp),
  /// those left to the hull (the LP undecided), and the LP's pivots in all.
  int last_rays_by_lp() const;
  int last_rays_by_hull() const;
  int last_lp_pivots() const;

 private:
  std::unique_ptr<Impl> impl_;
};

/// Evaluates one grasp in the L-infinity norm.
/// - wrenches: the grasp's generated wrenches (6-D wrench coordinates), contact after contact,
///   `per_contact` of them each (kernels/contact_models: wrenches_per_contact(model)).
/// - disturbances: external wrenches w; q_w[k] receives the smallest t with -w in t * S, the
///   least possible largest single-contact normal force that resists w (+inf when none does, 0
///   for w = 0). In `projection` space only the free coordinates are used (S projected); in
///   `slice` space Q_w is the 6-D value.
/// Result: force_closure and q_eps for the largest origin-centred ball in S (in `slice` space, in
/// S cut by the slice). The origin is always in S, so in `6d` and `projection` space q_eps_signed
/// equals q_eps (a negative signed value would need the origin outside). n_facets is -1 (not
/// counted: the polytope built is only the part of S the metrics read). status and affine_dim
/// (the dimension of S, that is of the wrenches' linear span) as for evaluate_quality.
/// Preconditions: per_contact >= 1, wrenches.size() % per_contact == 0,
/// q_w.size() == disturbances.size().
QualityResult evaluate_quality_linf(std::span<const Wrench> wrenches, int per_contact,
                                    std::span<const Wrench> disturbances, const Space& space,
                                    LinfWorkspace& workspace, std::span<double> q_w);

}  // namespace gwsweep
