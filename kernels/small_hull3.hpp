#pragma once
// A 3-D quickhull for at most 64 points: the projection space's usual size (3 to 5 contacts of
// 8 to 16 edges). ConvexHull<3> runs it first and falls back to its general build whenever this
// one declines, so it only has to be right on the inputs it accepts and it may decline freely.
//
// Why a second 3-D hull: at 24 points the general build's per-step machinery (outside-point
// lists, generation stamps, ridge keys, rotated planes with their error bounds, vectors that must
// be grown) costs several times the geometry. Here:
// - A facet's outside points are a 64-bit mask, so reassigning them is a loop over set bits.
// - The surface is kept consistently oriented (counter-clockwise seen from outside), so the
//   horizon is one closed chain of edges and the new facets link along it through a table
//   indexed by vertex.
// - Planes come straight from the facet's three points by a cross product and stay unnormalised:
//   no square root or division sits between a new facet and the tests against it.
// - Facet slots are used once each (no free list) and every array has a fixed size: no
//   allocation, no bounds to grow.
//
// It declines (build returns false) when the points are not clearly full-dimensional, when a
// horizon is not one simple chain, when a plane is degenerate or does not face away from the
// interior point, or when the facet slots run out. Its tolerance rules are the general hull's: a
// point within eps of a facet's plane is on it, each step adds the point furthest above its facet
// over all facets, and a point above no new facet is inside and dropped.

#include <array>
#include <cstdint>
#include <span>

#include <Eigen/Core>

#include "kernels/hull/constants.hpp"
#include "kernels/simd_abi_check.hpp"

namespace gwsweep {

class SmallHull3 {
 public:
  static constexpr int kMaxPoints = 64;
  static constexpr int kMaxFacets = 512;  // slots over a whole build (created, not alive)

  /// Builds the hull of `points` (at most kMaxPoints, finite) with thickness tolerance eps.
  /// Returns false when it declines; the caller must then use the general build.
  [[nodiscard]] bool build(std::span<const Eigen::Vector3d> points, double eps);
  /// The same, built only as far as Q_eps and the rays along `rays` need when the origin is
  /// strictly inside (ConvexHull::build_targeted has the rules); whole() says whether it
  /// stopped early.
  [[nodiscard]] bool build_targeted(std::span<const Eigen::Vector3d> points, double eps,
                                    std::span<const Eigen::Vector3d> rays);
  bool whole() const { return whole_; }
  /// After a build_targeted that stopped early: min over facets of -offset, and for ray k
  /// |u_k| / (its exit distance) (0 for a zero ray), read off the target facets.
  double nearest_depth() const { return nearest_depth_; }
  double ray_exit_ratio(int k) const { return ray_ratio_[k]; }
  static constexpr int kMaxRays = 64;  // build_targeted with more rays builds the whole hull
  /// Facets the last build created, the initial four included (what its time follows).
  int facets_created() const { return used_; }

  /// The last accepted build's simplicial facets, packed: unit outward normal
  /// (normal(0)[f], normal(1)[f], normal(2)[f]) and offset offsets()[f]; inside is a.x + d <= 0.
  /// (A build that stopped early packs them on first use: evaluate_quality reads its metrics off
  /// the target facets and never needs them.)
  int facet_count() const {
    ensure_packed();
    return n_packed_;
  }
  const double* normal(int coord) const {
    ensure_packed();
    return packed_normal_[coord].data();
  }
  const double* offsets() const {
    ensure_packed();
    return packed_offset_.data();
  }
  const std::array<int, 3>& facet_vertices(int f) const {
    ensure_packed();
    return packed_vertices_[f];
  }
  /// Facets after merging adjacent coplanar simplices (within eps), as ConvexHull counts them;
  /// -1 after a build_targeted that stopped early (whole() false), as ConvexHull.
  int merged_facet_count();

 private:
  friend struct HullTestAccess;  // reads rays_by_pivots_ and rays_by_steps_ (quickhull.hpp)
  static constexpr int kMaxAlive = 2 * kMaxPoints;  // a simplicial 3-polytope has 2V - 4 facets

  // Vertex i is opposite edge i, which runs vertex[i + 1] -> vertex[i + 2] (indices mod 3);
  // neighbor[i] is the edge across edge i as facet * 4 + slot (the neighbour's edge back), so a
  // new facet re-points its neighbour without searching the neighbour's three edges.
  struct Topology {
    std::array<std::uint8_t, 3> vertex;
    std::array<std::int32_t, 3> neighbor;  // whole words (16-bit slots measured no faster)
  };

  bool build_impl(std::span<const Eigen::Vector3d> points, double eps,
                  std::span<const Eigen::Vector3d> rays, bool targeted);
  int build_targets(std::span<const Eigen::Vector3d> rays);
  int nearest_facet() const;
  int ray_facet(int first, int end, const Eigen::Vector3d& u) const;
  int furthest_pending_above(int facet);
  template <bool kPendingOnly>
  int furthest_above(double nx, double ny, double nz, double offset, double threshold2);
  bool ray_exit_by_pivots(const Eigen::Vector3d& u, int start, double& ratio);
  void rebuild_outside_sets();
  bool initial_simplex(int n, double eps);
  double tetrahedron_width(const std::array<int, 4>& t) const;
  double six_volume(const std::array<int, 4>& t) const;
  bool greedy_simplex(int n, double eps, const std::array<int, 3>& lo,
                      const std::array<double, 3>& lo_v, const std::array<double, 3>& hi_v,
                      std::array<int, 4>& t) const;
  bool make_facet_plane(int facet);
  template <int kCount>
  bool cone_planes(int base, int n, int p);
  template <int kCount>
  bool make_cone(int base, int n_horizon, int p);
  void new_facet(int facet);
  void assign(int point, int facet, double raw_distance);
  void distribute(std::uint64_t points, int base, int count);
  bool add_point(int start_facet, int p);
  void pack() const;
  void ensure_packed() const {
    if (!packed_) pack();
  }
  // The plane n.x + offset = 0 with n the cross product of two edges: a point is above it by
  // more than eps when d > 0 and d^2 > eps^2 |n|^2, with d = n.x + offset.
  double raw_distance(int facet, int point) const {
    return nx_[facet] * px_[point] + ny_[facet] * py_[point] + nz_[facet] * pz_[point] +
           off_[facet];
  }
  bool above_by_eps(int facet, double d) const { return (d > 0.0) & (d * d > threshold2_[facet]); }
  bool within_eps(int facet, int point) const {
    const double d = raw_distance(facet, point);
    return d * d <= threshold2_[facet];
  }

  double eps2_ = 0.0;
  double interior_[3] = {0.0, 0.0, 0.0};
  int used_ = 0;  // facet slots [0, used_) have been handed out
  std::uint32_t step_ = 0;

  int n_points_ = 0;
  // kPointPadding slots past kMaxPoints: the passes over the points take that many at a time.
  alignas(64) std::array<double, kMaxPoints + hull_constants::kPointPadding> px_, py_, pz_;
  alignas(64) std::array<
      double, kMaxPoints + hull_constants::kPointPadding> pending_bias_;  // 0 pending, -inf not
  alignas(64) std::array<
      double,
      kMaxPoints + hull_constants::kPointPadding> point_distance_;  // furthest_above's scratch
  alignas(64) std::array<double, kMaxFacets> nx_, ny_, nz_, off_;   // unnormalised plane
  std::array<double, kMaxFacets> threshold2_;                       // eps^2 |n|^2
  std::array<double, kMaxFacets> inv_length_;                       // 1 / |n|
  std::array<double, kMaxFacets> depth_;  // -offset / |n| (+inf once dead)
  std::array<double, kMaxFacets>
      inv_neg_offset_;  // 1 / -offset: a ray's exit ratio is (n . u) times it
  std::array<std::uint64_t, kMaxFacets> outside_;     // points assigned to the facet
  std::array<double, kMaxFacets> furthest_raw_;       // the largest of their raw distances
  std::array<double, kMaxFacets> furthest_distance_;  // the same in length units
  std::array<std::uint8_t, kMaxFacets> furthest_;     // and its point
  std::array<std::uint8_t, kMaxFacets> alive_;
  std::array<std::uint8_t, kMaxFacets> final_;  // targeted build: no pending point above it
  std::uint64_t pending_points_ = 0;  // targeted build: points not added yet (none is dropped)
  bool whole_ = true;
  double nearest_depth_ = 0.0;
  std::array<double, kMaxRays> ray_ratio_;
  bool targeting_ = false;
  // Triangles the rays' pivots have priced in this build (vertex triple -> entering point or -1):
  // a direct-mapped cache whose tags hold the build's number above the triple (24 bits), so that
  // a new build forgets the old entries without clearing them. A collision only costs a pricing.
  static constexpr int kPricedBits = hull_constants::kPricedBits;
  std::array<std::uint64_t, 1 << kPricedBits> priced_tag_{};
  std::array<std::int8_t, 1 << kPricedBits> priced_point_{};
  std::uint64_t priced_build_ = 0;
  // After a targeted build that stopped early: rays whose exits the simplex pivots found, and rays
  // whose pivots gave up and that hull steps refined instead (test hooks: HullTestAccess).
  int rays_by_pivots_ = 0, rays_by_steps_ = 0;
  std::array<std::uint32_t, kMaxFacets> mark_;  // step at which visibility was classified
  std::array<Topology, kMaxFacets> topo_;

  // Facets that may have outside points: every facet that got some when created; dead or empty
  // ones are dropped when the next apex is chosen.
  std::array<std::uint16_t, kMaxFacets> outside_facets_;
  int n_outside_facets_ = 0;

  // Per step.
  std::array<std::uint16_t, kMaxAlive + 1> visible_list_;
  std::array<std::uint16_t, 3 * kMaxAlive> horizon_facet_;  // visible facet of horizon edge k
  std::array<std::uint8_t, 3 * kMaxAlive> horizon_slot_;
  std::array<std::uint8_t, kMaxPoints> chain_start_;  // vertex -> horizon edge starting there

  // Output.
  mutable bool packed_ = true;
  mutable int n_packed_ = 0;
  mutable std::array<std::array<double, kMaxAlive + 1>, 3> packed_normal_;
  mutable std::array<double, kMaxAlive + 1> packed_offset_;
  mutable std::array<std::array<int, 3>, kMaxAlive + 1> packed_vertices_;
  mutable std::array<std::uint16_t, kMaxAlive + 1> packed_slot_;
  std::array<std::uint16_t, kMaxFacets> union_parent_;
  std::array<std::array<std::uint16_t, 2>, 3 * kMaxAlive> merge_pairs_;
};

}  // namespace gwsweep
