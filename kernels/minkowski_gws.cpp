#include "kernels/minkowski_gws.hpp"

// The expanding inner polytope, and why its metrics are exact.
//
// S = sum_i conv({0} + W_i) is a polytope whose support function is cheap:
//   h(u) = max_{x in S} <u, x> = sum_i max(0, max_j <u, w_ij>),
// attained at the support point s(u) = sum_i (the maximising w_ij, or 0 when every <u, w_ij> <= 0).
// P is the convex hull of the origin and support points found so far, so P is inside S (each point
// is in S, S is convex). A facet a . x <= depth of P is *verified* when h(a) <= depth + eps: then
// every point of S is within eps of the facet's half-space, so the plane supports S (to eps).
//
// - Q_eps: the ball of radius depth* (P's nearest facet) lies in P, hence in S; if that facet is
//   verified, S lies in its half-space, so no ball larger than depth* + eps fits in S. Hence
//   Q_eps(S) = depth* (to eps). With the slice, the same holds for P cut by the slice (its facets
//   are P's facets cut by the slice) and the verified 6-D half-space cut by the slice.
// - Q_w: the ray t u leaves P at t_P, through facet f with a . u > 0; t_P u is in P, hence in S, so
//   t_S >= t_P; if f is verified, S lies in a . x <= depth_f + eps, so t_S <= t_P + eps / (a . u).
//   Hence 1 / t_S = 1 / t_P (to eps, relative to the ray's angle with the facet).
// - Termination: an unverified facet's support point is above it by more than eps, so it is not
//   within eps of P: every added point is new, and all of them come from the finite set of sums of
//   one choice per contact (at most (m+1)^k). In practice a few dozen points suffice (the tests
//   and bench/linf_bench.cpp count them).
//
// The rays come first, each as its LP (kernels/ray_exit_lp.hpp), whose answer is certified by a
// point of S on the ray and a supporting plane of S within eps of it: the same test as a verified
// exit facet below. Only rays the LP leaves undecided become hull targets, so P usually has to
// certify the nearest facet alone (a third fewer points, a third of the facets; measured in
// results/linf-benchmarks.md).
//
// P starts as the hull of the origin and at most 2K support points that span K dimensions (or S is
// flat). It then grows by
// ConvexHull::build_by_support (kernels/hull/support_build.hpp): the first target facet (the
// nearest, then each open ray's exit facet) not verified yet has h queried in its normal, and an
// unverified facet's support point is inserted into the hull at once by one quickhull step
// (visible facets, horizon, cone), never by rebuilding it; the targets follow the steps through
// the facets each step creates. It ends when every target is verified.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "kernels/affine_basis.hpp"
#include "kernels/contracts.hpp"
#include "kernels/hull_metrics.hpp"
#include "kernels/quickhull.hpp"
#include "kernels/ray_exit_lp.hpp"
#include "kernels/tolerances.hpp"

namespace gwsweep {
namespace {

template <int K>
using PointK = Eigen::Matrix<double, K, 1>;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A bound that no grasp comes near (a tripod needs a few dozen points): beyond it the polytope is
// given up as a numerical failure rather than grown without end by rounding.
constexpr int kMaxPolytopePoints = 4096;

template <int K>
struct LinfScratch {
  ConvexHull<K> hull;
  std::vector<PointK<K>> wrenches;   // the wrench sets in this space's coordinates
  std::vector<PointK<K>> points;     // P's points: the origin, then support points
  std::vector<PointK<K>> rays;       // unit direction of -w (in these coordinates)
  std::vector<double> ray_norm;      // |w|; 0 for a ray already answered
  std::vector<PointK<K>> open_rays;  // the rays the hull targets (zero: answered already)
  std::vector<PointK<K>> residual;
  AffineBasis<K> basis;
  RayExitLp<K> lp;  // each ray's Q_w, certified (kernels/ray_exit_lp.hpp)
};

}  // namespace

struct LinfWorkspace::Impl {
  LinfScratch<2> d2;
  LinfScratch<3> d3;
  LinfScratch<4> d4;
  LinfScratch<5> d5;
  LinfScratch<6> d6;
  int points = 0;
  int rounds = 0;
  int queries = 0;
  int hull_facets = 0;
  int facets_created = 0;
  int rays_by_lp = 0;
  int rays_by_hull = 0;
  int lp_pivots = 0;

  template <int K>
  LinfScratch<K>& scratch() {
    if constexpr (K == 2)
      return d2;
    else if constexpr (K == 3)
      return d3;
    else if constexpr (K == 4)
      return d4;
    else if constexpr (K == 5)
      return d5;
    else
      return d6;
  }
};

LinfWorkspace::LinfWorkspace() : impl_(std::make_unique<Impl>()) {}
LinfWorkspace::~LinfWorkspace() = default;
LinfWorkspace::LinfWorkspace(LinfWorkspace&&) noexcept = default;
LinfWorkspace& LinfWorkspace::operator=(LinfWorkspace&&) noexcept = default;
int LinfWorkspace::last_points() const { return impl_->points; }
int LinfWorkspace::last_rounds() const { return impl_->rounds; }
int LinfWorkspace::last_queries() const { return impl_->queries; }
int LinfWorkspace::last_hull_facets() const { return impl_->hull_facets; }
int LinfWorkspace::last_facets_created() const { return impl_->facets_created; }
int LinfWorkspace::last_rays_by_lp() const { return impl_->rays_by_lp; }
int LinfWorkspace::last_rays_by_hull() const { return impl_->rays_by_hull; }
int LinfWorkspace::last_lp_pivots() const { return impl_->lp_pivots; }

namespace {

// h(u) and the support point s(u) of the sum over contacts of conv({0} + W_i); contact i owns
// wrenches [i * per, (i + 1) * per). Ties keep the first maximiser (any choice is a point of S).
template <int K>
double support(std::span<const PointK<K>> wrenches, int per, const PointK<K>& u, PointK<K>& point) {
  double h = 0.0;
  point.setZero();
  const std::size_t contacts = wrenches.size() / static_cast<std::size_t>(per);
  for (std::size_t i = 0; i < contacts; ++i) {
    const PointK<K>* w = wrenches.data() + i * per;
    double best = 0.0;
    int arg = -1;
    for (int j = 0; j < per; ++j) {
      const double v = u.dot(w[j]);
      if (v > best) {
        best = v;
        arg = j;
      }
    }
    if (arg >= 0) {
      h += best;
      point += w[arg];
    }
  }
  return h;
}

// The sum's support function as the hull's oracle, counting the queries.
template <int K>
class SumSupport final : public SupportOracle<K> {
 public:
  SumSupport(std::span<const PointK<K>> wrenches, int per, int& queries)
      : wrenches_(wrenches), per_(per), queries_(queries) {}
  double support(const PointK<K>& u, PointK<K>& point) override {
    ++queries_;
    return gwsweep::support<K>(wrenches_, per_, u, point);
  }

 private:
  std::span<const PointK<K>> wrenches_;
  int per_;
  int& queries_;
};

// A unit vector orthogonal to the first basis.dim directions (which are orthonormal).
template <int K>
PointK<K> complement_direction(const AffineBasis<K>& basis) {
  PointK<K> best = PointK<K>::Zero();
  double best_norm = -1.0;
  for (int c = 0; c < K; ++c) {
    PointK<K> v = PointK<K>::Unit(c);
    for (int pass = 0; pass < 2; ++pass)  // twice: Gram-Schmidt against rounding
      for (int j = 0; j < basis.dim; ++j) v -= basis.direction[j].dot(v) * basis.direction[j];
    const double n = v.norm();
    if (n > best_norm) {
      best_norm = n;
      best = v;
    }
  }
  return best / best_norm;
}

// The slice of docs/semantics.md section 3: free and fixed coordinates, the fixed values.
struct SliceView {
  std::array<int, 3> free;
  std::array<int, 3> fixed;
  std::array<double, 3> values;
};

enum class Expansion { ok, flat, failed };

// The expanding inner polytope in K coordinates (the file comment): on ok, depth_out is Q_eps's
// depth (of the slice's nearest half-space when `slice` is given, 0 when none is left) and q_w[k]
// is set for every open ray (ray_norm[k] > 0). flat: S turned out thinner than eps in some
// direction although its wrenches span K dimensions (a tolerance band); failed: the hull build
// broke or the polytope grew past kMaxPolytopePoints.
template <int K>
Expansion expand(LinfWorkspace::Impl& ws, int per, double eps, const SliceView* slice,
                 bool need_depth, double& depth_out, std::span<double> q_w) {
  auto& s = ws.scratch<K>();
  const std::span<const PointK<K>> wrenches(s.wrenches);
  const std::size_t n_rays = s.rays.size();
  PointK<K> p;

  // Each ray first as its LP (kernels/ray_exit_lp.hpp): a certified answer closes the ray
  // (ray_norm 0: answered), so that the hull below refines only Q_eps's facet and the rays the
  // LP left undecided. The hull's facets for a ray exit are what made P's hull large
  // (results/linf-benchmarks.md); the LP costs a few dozen pivots on a (K + k)-row basis.
  std::size_t open = 0;
  for (std::size_t k = 0; k < n_rays; ++k) {
    if (!(s.ray_norm[k] > 0.0)) continue;
    double exit_t = 0.0;
    const auto outcome = s.lp.solve(
        wrenches, per, s.rays[k], eps,
        [&](const PointK<K>& v) {
          PointK<K> unused;
          return support<K>(wrenches, per, v, unused);
        },
        exit_t);
    ws.lp_pivots += s.lp.last_pivots();
    if (outcome == RayExitLp<K>::Outcome::certified) {
      q_w[k] = q_w_from_exit(s.ray_norm[k], exit_t, eps);
      s.ray_norm[k] = 0.0;
      ++ws.rays_by_lp;
    } else {
      ++open;
    }
  }
  ws.rays_by_hull += static_cast<int>(open);
  if (!need_depth && open == 0) {
    depth_out = 0.0;
    return Expansion::ok;
  }
  // A support point adds to P only when it is farther than eps from the origin's side: h >= 0
  // always (the origin is in S), and h <= eps says the direction adds nothing.
  auto query = [&](const PointK<K>& u) {
    ++ws.queries;
    return support<K>(wrenches, per, u, p);
  };

  // The seed: the origin, then, while P is flat, the support points on either side of its span
  // (S spans K dimensions, so one side reaches farther than eps unless S is within eps of flat).
  // Nothing more: seeding also with the coordinate axes' and the rays' support points made the
  // 6-D builds create 11 to 24 percent more facets (bench/linf_bench.cpp, facets_created), as
  // points that no target needs still cost their share of the hull.
  s.points.clear();
  s.points.push_back(PointK<K>::Zero());
  for (int raised = 0;; ++raised) {
    compute_affine_basis<K>(std::span<const PointK<K>>(s.points), eps, s.residual, s.basis);
    if (s.basis.dim == K) break;
    if (raised == K) return Expansion::flat;
    const PointK<K> n = complement_direction<K>(s.basis);
    bool grew = false;
    for (double sign : {1.0, -1.0}) {
      if (query(sign * n) > eps) {
        s.points.push_back(p);
        grew = true;
      }
    }
    if (!grew) return Expansion::flat;
  }

  // Open rays as unit directions, answered ones as zero (no target): the hull's ray list.
  s.open_rays.resize(n_rays);
  for (std::size_t k = 0; k < n_rays; ++k)
    s.open_rays[k] = s.ray_norm[k] > 0.0 ? s.rays[k] : PointK<K>::Zero();
  HullSlice hull_slice{};
  if (slice) hull_slice = HullSlice{slice->free, slice->fixed, slice->values};
  SumSupport<K> oracle(wrenches, per, ws.queries);
  HullStatus status =
      s.hull.build_by_support(s.points, eps, std::span<const PointK<K>>(s.open_rays), oracle,
                              kMaxPolytopePoints, slice ? &hull_slice : nullptr);
  if (status == HullStatus::numerical_failure) {
    // Again with a thicker tolerance, from every point found so far (all of them are S's).
    ws.rounds += s.hull.support_insertions();
    status = s.hull.build_by_support(s.points, eps * tol::kRetryFactor,
                                     std::span<const PointK<K>>(s.open_rays), oracle,
                                     kMaxPolytopePoints, slice ? &hull_slice : nullptr);
  }
  if (status != HullStatus::ok) return Expansion::failed;
  ws.rounds += s.hull.support_insertions();
  depth_out = s.hull.nearest_depth();
  for (std::size_t k = 0; k < n_rays; ++k)
    if (s.ray_norm[k] > 0.0) q_w[k] = q_w_from_exit(s.ray_norm[k], s.hull.support_ray_exit(k), eps);
  ws.points = static_cast<int>(s.points.size());
  ws.hull_facets = s.hull.facet_count();
  ws.facets_created = s.hull.facets_created();
  return Expansion::ok;
}

// Every open ray gets +inf: nothing certified it.
template <int K>
void refuse_open_rays(const LinfScratch<K>& s, std::span<double> q_w) {
  for (std::size_t k = 0; k < s.rays.size(); ++k)
    if (s.ray_norm[k] > 0.0) q_w[k] = kInf;
}

// Q_w when S spans only K < D dimensions: the wrenches and the rays in the coordinates of the
// span's orthonormal basis (the support of S in direction B v is h(B v), which is the support of
// the wrenches' coordinates B^T w in direction v); a ray off the span gets +inf.
template <int K, int D>
void q_w_in_span(LinfWorkspace::Impl& ws, const AffineBasis<D>& basis, int per, double eps,
                 std::span<double> q_w) {
  const auto& in = ws.scratch<D>();
  auto to_span = [&](const PointK<D>& x) {
    PointK<K> y;
    for (int j = 0; j < K; ++j) y[j] = basis.direction[j].dot(x);
    return y;
  };
  const std::size_t n_rays = in.rays.size();
  if constexpr (K == 1) {
    // S is the segment [-h(-b), h(b)] along the span's one direction b.
    double hi = 0.0, lo = 0.0;
    for (std::size_t i = 0; i < in.wrenches.size(); i += per) {
      double best_hi = 0.0, best_lo = 0.0;
      for (int j = 0; j < per; ++j) {
        const double v = basis.direction[0].dot(in.wrenches[i + j]);
        best_hi = std::max(best_hi, v);
        best_lo = std::max(best_lo, -v);
      }
      hi += best_hi;
      lo += best_lo;
    }
    for (std::size_t k = 0; k < n_rays; ++k) {
      if (!(in.ray_norm[k] > 0.0)) continue;
      const PointK<D>& u = in.rays[k];
      const double y = basis.direction[0].dot(u);
      const bool in_span = (u - y * basis.direction[0]).norm() <= tol::kRelative;
      q_w[k] = in_span ? q_w_from_exit(in.ray_norm[k], y > 0 ? hi : lo, eps) : kInf;
    }
  } else {
    auto& out = ws.scratch<K>();
    out.wrenches.resize(in.wrenches.size());
    for (std::size_t i = 0; i < in.wrenches.size(); ++i) out.wrenches[i] = to_span(in.wrenches[i]);
    out.rays.resize(n_rays);
    out.ray_norm.resize(n_rays);
    for (std::size_t k = 0; k < n_rays; ++k) {
      out.ray_norm[k] = 0.0;
      if (!(in.ray_norm[k] > 0.0)) continue;
      const PointK<D>& u = in.rays[k];
      const PointK<K> y = to_span(u);
      PointK<D> back = PointK<D>::Zero();
      for (int j = 0; j < K; ++j) back += y[j] * basis.direction[j];
      if ((u - back).norm() > tol::kRelative) {
        q_w[k] = kInf;  // -w is not in the span of the wrenches
        continue;
      }
      out.rays[k] = y / y.norm();
      out.ray_norm[k] = in.ray_norm[k];
    }
    double depth = 0.0;
    if (expand<K>(ws, per, eps, nullptr, false, depth, q_w) != Expansion::ok)
      refuse_open_rays<K>(out, q_w);
  }
}

// The metrics of S in D coordinates: ws.scratch<D>() holds the wrenches and the rays (-w,
// unnormalised) on entry.
template <int D>
QualityResult evaluate_in(LinfWorkspace::Impl& ws, int per, const SliceView* slice,
                          std::span<double> q_w) {
  auto& s = ws.scratch<D>();
  QualityResult r;
  r.n_facets = 0;

  // The scale of S: sum over contacts of the largest wrench norm bounds |x| on S, as the largest
  // wrench norm bounds the L1 hull (docs/semantics.md section 5). A non-finite coordinate makes
  // the sum of squares non-finite.
  double scale = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < s.wrenches.size(); i += per) {
    double largest2 = 0.0;
    for (int j = 0; j < per; ++j) {
      const double n2 = s.wrenches[i + j].squaredNorm();
      largest2 = std::max(largest2, n2);
      sum2 += n2;
    }
    scale += std::sqrt(largest2);
  }
  const double eps = tol::kRelative * std::max(scale, tol::kMinScale);

  const std::size_t n_rays = s.rays.size();
  s.ray_norm.resize(n_rays);
  for (std::size_t k = 0; k < n_rays; ++k) {
    const double n = s.rays[k].norm();
    s.ray_norm[k] = 0.0;
    if (n == 0.0) {
      q_w[k] = 0.0;  // w = 0 needs no force
    } else if (!std::isfinite(n)) {
      q_w[k] = kInf;  // nothing certifies an infinite or NaN disturbance
    } else {
      s.rays[k] /= n;
      s.ray_norm[k] = n;
    }
  }
  if (!std::isfinite(sum2)) {
    r.status = QualityStatus::non_finite_input;
    refuse_open_rays<D>(s, q_w);
    return r;
  }
  if (s.wrenches.empty()) {
    r.status = QualityStatus::no_wrenches;
    refuse_open_rays<D>(s, q_w);
    return r;
  }

  // The dimension of S is that of the wrenches' linear span: the affine span of them and the
  // origin (P's points go in s.points; expand<D> reuses the buffer after the basis is taken).
  s.points.assign(s.wrenches.begin(), s.wrenches.end());
  s.points.push_back(PointK<D>::Zero());
  compute_affine_basis<D>(std::span<const PointK<D>>(s.points), eps, s.residual, s.basis);
  const AffineBasis<D> basis = s.basis;
  r.affine_dim = basis.dim;

  if (basis.dim == D) {
    double depth = 0.0;
    if (expand<D>(ws, per, eps, slice, true, depth, q_w) != Expansion::ok) {
      r.status = QualityStatus::numerical_failure;
      refuse_open_rays<D>(s, q_w);
      return r;
    }
    r.status = QualityStatus::ok;
    r.full_dimensional = true;
    r.n_facets = -1;
    r.q_eps_signed = depth;
    r.force_closure = depth > eps;
    r.q_eps = std::max(0.0, depth);
    return r;
  }

  r.status = QualityStatus::not_full_dimensional;
  switch (basis.dim) {
    case 1:
      q_w_in_span<1, D>(ws, basis, per, eps, q_w);
      return r;
    case 2:
      if constexpr (D > 2) q_w_in_span<2, D>(ws, basis, per, eps, q_w);
      return r;
    case 3:
      if constexpr (D > 3) q_w_in_span<3, D>(ws, basis, per, eps, q_w);
      return r;
    case 4:
      if constexpr (D > 4) q_w_in_span<4, D>(ws, basis, per, eps, q_w);
      return r;
    case 5:
      if constexpr (D > 5) q_w_in_span<5, D>(ws, basis, per, eps, q_w);
      return r;
    default:  // every wrench is zero: only the zero disturbance is resisted
      refuse_open_rays<D>(s, q_w);
      return r;
  }
}

}  // namespace

QualityResult evaluate_quality_linf(std::span<const Wrench> wrenches, int per_contact,
                                    std::span<const Wrench> disturbances, const Space& space,
                                    LinfWorkspace& workspace, std::span<double> q_w) {
  GWSWEEP_EXPECTS(per_contact >= 1);
  GWSWEEP_EXPECTS(wrenches.size() % static_cast<std::size_t>(per_contact) == 0);
  GWSWEEP_EXPECTS(q_w.size() == disturbances.size());
  LinfWorkspace::Impl& ws = workspace.impl();
  ws.points = 0;
  ws.rounds = 0;
  ws.queries = 0;
  ws.hull_facets = 0;
  ws.facets_created = 0;
  ws.rays_by_lp = 0;
  ws.rays_by_hull = 0;
  ws.lp_pivots = 0;

  if (space.kind == SpaceKind::projection) {
    // The projection of S is the Minkowski sum of the projected sets: its support in u is
    // h(P^T u), the same formula on the projected wrenches.
    auto project = [&](const Wrench& w) {
      return Eigen::Vector3d(w[space.free[0]], w[space.free[1]], w[space.free[2]]);
    };
    auto& s = ws.d3;
    s.wrenches.resize(wrenches.size());
    for (std::size_t i = 0; i < wrenches.size(); ++i) s.wrenches[i] = project(wrenches[i]);
    s.rays.resize(disturbances.size());
    for (std::size_t k = 0; k < disturbances.size(); ++k) s.rays[k] = -project(disturbances[k]);
    return evaluate_in<3>(ws, per_contact, nullptr, q_w);
  }

  auto& s = ws.d6;
  s.wrenches.assign(wrenches.begin(), wrenches.end());
  s.rays.resize(disturbances.size());
  for (std::size_t k = 0; k < disturbances.size(); ++k) s.rays[k] = -disturbances[k];
  if (space.kind != SpaceKind::slice) return evaluate_in<6>(ws, per_contact, nullptr, q_w);

  SliceView slice{space.free, {}, space.fixed_values};
  for (int c = 0, j = 0; c < 6; ++c)
    if (std::find(space.free.begin(), space.free.end(), c) == space.free.end())
      slice.fixed[j++] = c;
  return evaluate_in<6>(ws, per_contact, &slice, q_w);
}

}  // namespace gwsweep
