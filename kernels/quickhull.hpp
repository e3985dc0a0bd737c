#pragma once
// Incremental quickhull in D dimensions (D = 2..6), with simplicial facets.
//
// Why simplicial: every metric here (minimum offset, ray exit) is unchanged by triangulating
// coplanar faces, so the build never merges; merged facets are only counted afterwards by
// grouping adjacent coplanar simplices (merged_facet_count).
//
// Robustness: a point within `eps` of a facet's plane is "on" it (not visible), so duplicate,
// coplanar and nearly coplanar points are absorbed instead of creating slivers; an input whose
// affine span is lower-dimensional is reported as HullStatus::not_full_dimensional before any
// facet is built. Each iteration consumes one input point, so a build ends after at most n
// iterations whatever the input. Every input point ends within eps (plus rounding) of the hull.
//
// Speed (bench/README.md): new facets' planes are rotated from their parents' instead of solved
// for; new facets are linked by ridge keys, not by walking the old hull; each step adds the point
// furthest above its facet over all facets; coin-flip decisions in the hot loops are data, not
// branches, where that measured faster.
//
// Only what the metrics need (build_targeted): when the origin is strictly inside, the build
// refines just the facet nearest the origin and the rays' exit facets until no pending point is
// above them, and stops; Q_eps and Q_w are then exact (the argument is at build_targeted) from
// a hull with a quarter of the facets (6-D pcwf-8 tripod: 211 created instead of 811).
//
// Small 3-D inputs (4 to 64 points, the projection space's usual size) go first to SmallHull3
// (small_hull3.hpp), a leaner build of the same hull under the same tolerance rules that declines
// anything unusual back to the general one.
//
// Memory: all storage lives in the object and only grows; rebuilding for a grasp of a size
// seen before does not allocate.
//
// Vocabulary (one word per concept, here, in small_hull3.* and kernels/hull/; docs/kernel.md):
// - whole build / whole hull: build(), every facet of the hull (whole() is true).
// - targeted build: build_targeted(), which refines only the target facets (the facet nearest
//   the origin and each ray's exit facet) and stops early once every target is final; the facets
//   it leaves are the targeted hull (whole() is false). When it cannot stop early it goes on as
//   the whole build. ("build_for_metrics", "partial" and "complete" were older names of these.)
// - support build: build_by_support(), the hull of a body known only by its support function,
//   grown by one quickhull step per support point where a target needs it (the L-infinity
//   kernel, kernels/minkowski_gws.cpp); its targets are *verified* (the body is within eps of
//   their half-spaces) rather than final.
// - final: a facet that no pending point is above by more than eps.
// - depth: the origin's distance inside a facet's plane, -offset (positive when the origin is
//   inside); the nearest facet has the smallest depth, the nearest depth, which is q_eps_signed
//   (nearest_depth(): of the target facet after a targeted build; the free nearest_depth() in
//   hull_metrics.hpp: over the packed facets).
// - pending point: an input point not added yet that is above some facet by more than eps (the
//   only candidates for an apex). A facet's outside set is its share of them while outside sets
//   are kept; outside facets (outside_facets_) are the facets that may have a non-empty one.
// - exit facet: the facet through which a ray from the origin leaves the hull; its exit ratio
//   is (a . u) / depth = 1 / t_exit.

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "kernels/affine_basis.hpp"
#include "kernels/simd_abi_check.hpp"
#include "kernels/small_hull3.hpp"

namespace gwsweep {

enum class HullStatus {
  ok,                    ///< a full-dimensional hull was built
  empty,                 ///< no input points
  not_full_dimensional,  ///< the points span fewer than D dimensions (within eps)
  numerical_failure,     ///< rounding broke the facet topology (reported, never seen in tests)
  too_many_points,       ///< more than ConvexHull<D>::kMaxPoints input points
};

/// Test hook (HullTestAccess::set_linking): how new facets are linked to each other (link_cone_in_order, link_cone_by_keys,
/// link_cone_by_walks). `automatic`: in 3-D along the horizon chain; otherwise, or when the
/// chain breaks, by ridge keys (point bits when there are at most 64 points, 64-bit hashes of
/// the point index beyond, each pair verified); the walk around ridges when a horizon is not a
/// manifold. The others force one path, so that tests can hold each against Qhull; the hull is
/// the same. `keys`: no chain; `hashed_codes`: no chain, hashed codes whatever the number of
/// points (in 3-D the keys are horizon vertices, so this is `keys` there); `walks`: walks only.
/// In 3-D, `automatic` first tries SmallHull3 (at most 64 points), which builds the same hull
/// with less machinery and declines anything unusual; the forced values skip it.
enum class HullLinking { automatic, keys, hashed_codes, walks };

/// A convex body known only through its support function (build_by_support; the L-infinity
/// kernel's Minkowski sum): support(u, point) returns h(u) = max over the body of <u, x> and
/// writes into `point` a point of the body where it is attained.
template <int D>
class SupportOracle {
 public:
  virtual double support(const Eigen::Matrix<double, D, 1>& u,
                         Eigen::Matrix<double, D, 1>& point) = 0;

 protected:
  ~SupportOracle() = default;
};

/// An affine slice for build_by_support's Q_eps target (docs/semantics.md section 3): free
/// coordinates, fixed coordinates and their values. A facet's depth in the slice is the origin's
/// distance inside the facet cut by the slice; facets nearly parallel to it
/// (free part of the normal below tol::kSliceNormal) are no target.
struct HullSlice {
  std::array<int, 3> free;
  std::array<int, 3> fixed;
  std::array<double, 3> values;
};

template <int D>
class ConvexHull {
 public:
  static_assert(D >= 2 && D <= 6, "ConvexHull supports dimensions 2 to 6");
  using Point = Eigen::Matrix<double, D, 1>;

  /// Builds the hull of `points` with thickness tolerance `eps` (> 0, absolute). The points must
  /// be finite and must outlive the hull's use (facet vertices refer to them).
  [[nodiscard]] HullStatus build(std::span<const Point> points, double eps);

  /// Builds as much of the hull as the metrics need: Q_eps (the facet nearest the origin) and
  /// the exit facets of the rays from the origin along `rays` (zero rays are ignored). When the
  /// origin turns out strictly inside (by more than eps), the build stops as soon as those facets
  /// are final (no pending point above them) and whole() is false: the facets are then those
  /// of the hull of the points added so far, a subset, which contains every target facet of the
  /// full hull; min over facets of -offset and each ray's exit are the full hull's (every facet a
  /// later step would create is a combination of two existing ones with positive weights, so it
  /// is no nearer the origin than the nearest existing one, and an exit facet that is final stays
  /// the exit facet; with eps-thick visibility both hold to rounding, and the tests hold the
  /// result to the full build within 1e-9 relative). In 3-D, SmallHull3 refines only the nearest
  /// facet this way and finds each ray's exit by simplex pivots started at its exit facet of the
  /// partial hull (SmallHull3::ray_exit_by_pivots), so its partial hull need not hold the rays'
  /// exit facets: read Q_w from ray_exit_ratio(). Otherwise (the origin not strictly inside, a
  /// ray with a non-finite coordinate, more than kMaxTargetedPoints points, or in 3-D more than
  /// SmallHull3::kMaxRays rays for a SmallHull3 build) the full hull is built, as by build().
  [[nodiscard]] HullStatus build_targeted(std::span<const Point> points, double eps,
                                          std::span<const Point> rays);
  /// Grows the hull of a convex body B from its support function, refining only the facets the
  /// metrics need (kernels/hull/support_build.hpp has the exactness argument). `points` holds
  /// points of B spanning D dimensions, the origin (a point of B) among them; the build hulls
  /// them, then repeats: take the first target facet (the nearest to the origin, in `slice`
  /// when given, then each ray's exit facet) that is not verified yet, query h in its normal a;
  /// if h <= depth + eps the facet is verified (B lies within eps of its half-space), else the
  /// support point is appended to `points` and inserted by one quickhull step (the facet is
  /// visible from it). It stops when every target is verified (ok), or with too_many_points
  /// once `points` would exceed max_points. `points` must stay alive while the hull is read.
  /// Afterwards the hull is the whole hull of `points` (whole() is true), nearest_depth() is the
  /// target's depth (in the slice when given; 0 when no facet meets the slice), and
  /// support_ray_exit(k) is ray k's exit t: the ray leaves the hull at t * rays[k] (+inf for a
  /// zero ray or when no facet faces it). Never uses SmallHull3.
  [[nodiscard]] HullStatus build_by_support(std::vector<Point>& points, double eps,
                                            std::span<const Point> rays, SupportOracle<D>& oracle,
                                            int max_points, const HullSlice* slice = nullptr);
  double support_ray_exit(int k) const { return ray_exit_t_[k]; }
  /// Support queries and inserted points of the last build_by_support.
  int support_queries() const { return support_queries_; }
  int support_insertions() const { return support_insertions_; }

  /// False when the last build stopped early (build_targeted): merged_facet_count() is then -1.
  bool whole() const { return !stopped_early_; }
  /// After a build_targeted that stopped early (whole() false), the metrics as the target
  /// facets give them (equal to the passes of hull_metrics.hpp over all facets up to rounding):
  /// min over facets of -offset, and for ray k, |u_k| / (its exit distance) (0 for a zero ray).
  double nearest_depth() const { return small() ? small_->nearest_depth() : nearest_depth_; }
  double ray_exit_ratio(int k) const { return small() ? small_->ray_exit_ratio(k) : ray_ratio_[k]; }
  /// Simplicial facets the last build created, the initial simplex's included (what its time
  /// follows).
  int facets_created() const { return small() ? small_->facets_created() : created_; }

  HullStatus status() const { return status_; }
  /// Affine dimension of the input (-1 for no points).
  int affine_dim() const { return basis_.dim; }
  const AffineBasis<D>& basis() const { return basis_; }

  /// Simplicial facets of the last successful build, as structure-of-arrays: facet f has unit
  /// outward normal (normal(0)[f], ..., normal(D-1)[f]) and offset offsets()[f]; inside is
  /// a . x + offset <= 0.
  int facet_count() const { return small() ? small_->facet_count() : packed_count_; }
  const double* normal(int coord) const {
    return small() ? small_->normal(coord) : packed_normal_[coord].data();
  }
  const double* offsets() const { return small() ? small_->offsets() : packed_offset_.data(); }
  /// Input-point indices of facet f's D vertices.
  const std::array<int, D>& facet_vertices(int f) const {
    if constexpr (D == 3) {
      if (small()) return small_->facet_vertices(f);
    }
    return facets_[packed_facet_[f]].vertex;
  }

  /// Number of facets after merging adjacent simplices that are coplanar within eps (what Qhull
  /// reports with its default merging). 0 unless status() == ok.
  int merged_facet_count();

 private:
  using Linking = HullLinking;
  friend struct HullTestAccess;  // the test hooks: linking, which build made the hull, ray counts

  // Storage is split by use. `Facet` holds the topology that the visibility search and the cone
  // construction read; planes live in their own array (the point reassignment and the metric
  // passes read only those); per-step flags are dense byte/word arrays, so the breadth-first
  // search touches one small word per neighbour it classifies.
  struct Facet {
    std::array<int, D> vertex;  // vertex[i] is opposite the ridge shared with neighbor[i]
    std::array<int, D> neighbor;
    std::uint64_t key = 0;  // sum of the vertices' codes (link_cone_by_keys)
    int outside_head = -1;  // first point of the outside set (linked through next_point_)
    int furthest = -1;
    double furthest_distance = 0.0;
  };
  struct alignas(D >= 4 ? 64 : 32) Plane {
    Point normal;
    double offset;
  };
  // One slot of the open-addressing table that pairs the cone's ridges.
  struct RidgeSlot {
    std::uint64_t key = 0;
    int facet = -1;  // -1 once matched
    std::uint16_t slot = 0;
    std::uint16_t generation = 0;  // entries of other generations are empty
  };
  struct Lookup {  // a ridge key to pair through the table, and where it came from
    std::uint64_t key;
    std::uint32_t table_slot;
    int facet;
    int slot;
  };

 public:
  /// Largest number of input points a build accepts.
  static constexpr long long kMaxPoints = 1LL << 30;
  /// build_targeted builds the whole hull beyond this many points (its finality checks cost
  /// a pass over the pending points per target; grasps have at most a few hundred wrenches).
  static constexpr int kMaxTargetedPoints = 1024;

 private:
  double distance(int facet, int point) const {
    return planes_[facet].normal.dot(points_[point]) + planes_[facet].offset;
  }
  int allocate_facet();
  void grow_facet_arrays();
  bool compute_plane(int facet);
  bool finish_plane(int facet, Point normal);
  bool rotate_plane(int facet, int visible, int outside);
  double vertex_residual(int facet) const;
  void add_outside(int facet, int point, double dist);
  bool add_point(int start_facet, int apex, double apex_dist);
  // The build's steps (quickhull.cpp: build_impl), in order.
  HullStatus build_impl(std::span<const Point> points, double eps, std::span<const Point> rays,
                        bool targeted);
  bool build_small_hull(std::span<const Point> points, double eps, std::span<const Point> rays,
                        bool targeted);
  void start_build(std::span<const Point> points, double eps);
  void assign_ridge_codes();
  bool make_initial_simplex();
  void assign_initial_outside_sets();
  bool can_target(std::span<const Point> rays) const;
  bool build_whole();
  int build_targets(std::span<const Point> rays);
  // build_by_support's steps (kernels/hull/support_build.hpp).
  void append_support_point(std::vector<Point>& points, const Point& p);
  double slice_depth(int facet, const HullSlice& slice) const;
  int nearest_in_slice(const HullSlice& slice) const;
  void update_ray_exit(int k, const Point& u, int last_created);
  int furthest_pending_above(int facet, double& distance_out);
  int nearest_facet() const;
  void rebuild_outside_sets();
  int ray_facet(const int* ids, int count, const Point& u);
  bool link_cone_in_order();
  bool link_cone_by_keys();
  bool link_cone_by_walks();
  bool link_cone_ridge(int facet, int visible, int s, int slot);
  bool same_ridge(int f, int f_slot, int g, int g_slot) const;
  void pack();

  std::span<const Point> points_;
  std::unique_ptr<SmallHull3> small_;  // 3-D only, created at the first build that can use it
  bool small_active_ = false;
  // A constant false outside 3-D, so that the accessors cost nothing there.
  bool small() const {
    if constexpr (D == 3) return small_active_;
    return false;
  }
  double eps_ = 0.0;
  double scale_ = 0.0;  // largest |coordinate| of the input: the rounding unit of distances
  HullStatus status_ = HullStatus::empty;
  AffineBasis<D> basis_;
  Point interior_;
  std::uint32_t stamp_ = 0;

  std::vector<Facet> facets_;  // facets [0, used_facets_) are in use, alive or on the free list
  int used_facets_ = 0;
  std::vector<Plane> planes_;
  std::vector<std::uint32_t> mark_;  // step at which the facet's visibility was classified
  std::vector<unsigned char> visible_flag_;
  std::vector<unsigned char> alive_;
  std::vector<unsigned char> final_;          // targeted build: no pending point is above the facet
  std::vector<unsigned char> point_pending_;  // targeted build: above some facet, not added yet
  std::vector<int> ray_target_;               // targeted build: each ray's exit facet
  std::vector<int> target_scratch_;
  std::vector<unsigned char> live_ray_;
  std::vector<double> point_scratch_;
  std::vector<double> depth_;  // -offset of a live facet, +inf once freed
  bool stopped_early_ = false;
  double nearest_depth_ = 0.0;
  std::vector<double> ray_ratio_;
  std::vector<double> ray_exit_t_;  // build_by_support: each ray's exit distance
  int support_queries_ = 0;
  int support_insertions_ = 0;
  bool targeting_ = false;  // build_targets' steps keep no outside sets
  int created_ = 0;
  std::vector<double> apex_distance_;  // distance of the current apex, valid when mark_ == stamp_
  std::vector<double> plane_error_;    // bound on the distance of the vertices from the plane
  std::vector<std::array<int, D>> cone_;  // while visible: the new facet built on each slot's ridge
  std::vector<unsigned char>
      horizon_mask_;              // while visible: bit s set when slot s is on the horizon
  std::vector<int> free_facets_;  // the first n_free_ entries
  int n_free_ = 0;
  std::vector<int> next_point_;
  std::vector<std::uint64_t> code_;  // per point: its bit (n <= 64) or a 64-bit hash
  bool exact_keys_ = true;           // codes are bits, so equal keys are equal vertex sets
  Linking linking_ = Linking::automatic;
  std::vector<RidgeSlot> ridge_table_;
  std::vector<Lookup> ridge_lookups_;
  std::vector<RidgeSlot> edge_table_;  // 3-D: cone ridges indexed by their horizon vertex
  std::uint16_t ridge_generation_ = 0;
  int ridge_sink_ = 0;  // target of the branch-free linking's stores when a key is first seen
  std::vector<int> outside_facets_;  // facets that may have outside points
  std::vector<int> visible_;         // grow-only scratch, counts kept by add_point
  std::vector<int> chain_start_;  // 3-D: vertex -> horizon edge starting there (link_cone_in_order)
  std::vector<int> new_facets_;   // new_facets_[i] is built on horizon_[i]
  std::vector<std::array<int, 2>> horizon_;  // (visible facet, slot) pairs, the first n_horizon_
  int n_horizon_ = 0;
  std::vector<Point> residual_;
  std::vector<int> union_parent_;
  std::vector<std::array<int, 2>> merge_pairs_;  // (facet, slot) of each adjacent pair, once

  std::array<std::vector<double>, D> packed_normal_;
  std::vector<double> packed_offset_;
  std::vector<int> packed_facet_;
  int packed_count_ = 0;  // the packed arrays only grow; this many entries are valid
};

/// The test hooks, kept out of ConvexHull's interface: only tests (tests/kernels) use them.
struct HullTestAccess {
  /// Forces one cone-linking path (HullLinking) for the next builds; the hull is the same.
  template <int D>
  static void set_linking(ConvexHull<D>& hull, HullLinking linking) {
    hull.linking_ = linking;
  }
  /// Whether the last build's hull came from SmallHull3 (tests check that it is exercised).
  template <int D>
  static bool used_small_hull(const ConvexHull<D>& hull) {
    return hull.small();
  }
  /// 3-D with SmallHull3, after a targeted build that stopped early: rays whose exits came from
  /// simplex pivots, and rays that hull steps refined after the pivots gave up (0 and 0
  /// otherwise; the tests require the pivots to carry almost all of them).
  template <int D>
  static int rays_by_pivots(const ConvexHull<D>& hull) {
    return hull.small() ? hull.small_->rays_by_pivots_ : 0;
  }
  template <int D>
  static int rays_by_steps(const ConvexHull<D>& hull) {
    return hull.small() ? hull.small_->rays_by_steps_ : 0;
  }
};

extern template class ConvexHull<2>;
extern template class ConvexHull<3>;
extern template class ConvexHull<4>;
extern template class ConvexHull<5>;
extern template class ConvexHull<6>;

}  // namespace gwsweep
