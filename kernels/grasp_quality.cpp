#include "kernels/grasp_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "kernels/contracts.hpp"
#include "kernels/hull_metrics.hpp"
#include "kernels/quickhull.hpp"
#include "kernels/tolerances.hpp"

namespace gwsweep {
namespace {

template <int K>
using PointK = Eigen::Matrix<double, K, 1>;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Scratch for one dimension: a hull and the point buffers that feed it.
template <int K>
struct DimensionScratch {
  ConvexHull<K> hull;
  std::vector<PointK<K>> points;       // input points when they must be computed (projections)
  std::vector<PointK<K>> with_origin;  // the input plus the origin (Q_w without full dimension)
  std::vector<PointK<K>> directions;   // -w for each disturbance, in this space
  std::vector<PointK<K>> residual;
  AffineBasis<K> basis;
};

}  // namespace

struct QualityWorkspace::Impl {
  DimensionScratch<2> d2;
  DimensionScratch<3> d3;
  DimensionScratch<4> d4;
  DimensionScratch<5> d5;
  DimensionScratch<6> d6;
  std::vector<double> inv_depth;                // 1 / -offset per facet, for Q_w inside the hull
  std::vector<int> vertex_rank;                 // slice: rank of each dual vertex's facet normals
  std::vector<Eigen::Vector3d> vertex_normals;  // slice: two independent normals per dual vertex

  template <int K>
  DimensionScratch<K>& scratch() {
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

QualityWorkspace::QualityWorkspace() : impl_(std::make_unique<Impl>()) {}
QualityWorkspace::~QualityWorkspace() = default;
QualityWorkspace::QualityWorkspace(QualityWorkspace&&) noexcept = default;
QualityWorkspace& QualityWorkspace::operator=(QualityWorkspace&&) noexcept = default;

namespace {

// Absolute hull tolerance for a point set (tol::kRelative times its largest norm). When `finite`
// is given it says whether every coordinate is finite: the same pass sums the squared norms, and
// a NaN or infinity anywhere (which std::max would silently skip) makes the sum non-finite.
template <int K>
double hull_eps(std::span<const PointK<K>> points, bool* finite = nullptr) {
  double scale2 = 0.0;
  double sum2 = 0.0;
  for (const auto& p : points) {
    const double n2 = p.squaredNorm();
    scale2 = std::max(scale2, n2);
    sum2 += n2;
  }
  if (finite) *finite = std::isfinite(sum2);
  return tol::kRelative * std::max(std::sqrt(scale2), tol::kMinScale);
}

template <int K>
double q_w_on_hull(const ConvexHull<K>& hull, const PointK<K>& u, double eps) {
  const double n = u.norm();
  if (n == 0.0) return 0.0;
  return q_w_from_exit(n, ray_exit_distance<K>(hull, u / n, eps), eps);
}

// Q_w for every direction when the points' linear span has dimension K < D: -w must lie in the
// span (else +inf); then the ray is cast in span coordinates through the K-dimensional hull of
// the points and the origin.
template <int K, int D>
void q_w_in_subspace(QualityWorkspace::Impl& ws, const AffineBasis<D>& basis, double eps,
                     std::span<const PointK<D>> with_origin, std::span<const PointK<D>> directions,
                     std::span<double> q_w) {
  auto to_span = [&](const PointK<D>& x) {
    PointK<K> y;
    for (int j = 0; j < K; ++j) y[j] = basis.direction[j].dot(x);
    return y;
  };
  // A direction counts as inside the span when, scaled to the input's size, it is within eps of it.
  const double scale = eps / tol::kRelative;
  auto in_span = [&](const PointK<D>& u, const PointK<K>& y) {
    PointK<D> back = PointK<D>::Zero();
    for (int j = 0; j < K; ++j) back += y[j] * basis.direction[j];
    return (u - back).norm() * scale <= eps * u.norm();
  };

  if constexpr (K == 1) {
    double lo = 0.0, hi = 0.0;
    for (const auto& p : with_origin) {
      const double y = basis.direction[0].dot(p);
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    for (std::size_t k = 0; k < directions.size(); ++k) {
      const auto& u = directions[k];
      if (u.norm() == 0.0) {
        q_w[k] = 0.0;
        continue;
      }
      const PointK<1> y = to_span(u);
      if (!in_span(u, y)) {
        q_w[k] = kInf;
        continue;
      }
      q_w[k] = q_w_from_exit(u.norm(), y[0] > 0 ? hi : -lo, eps);
    }
  } else {
    auto& s = ws.scratch<K>();
    s.points.resize(with_origin.size());
    for (std::size_t i = 0; i < with_origin.size(); ++i) s.points[i] = to_span(with_origin[i]);
    const bool ok = s.hull.build(s.points, eps) == HullStatus::ok;
    for (std::size_t k = 0; k < directions.size(); ++k) {
      const auto& u = directions[k];
      if (u.norm() == 0.0) {
        q_w[k] = 0.0;
        continue;
      }
      const PointK<K> y = to_span(u);
      q_w[k] = (ok && in_span(u, y)) ? q_w_on_hull<K>(s.hull, y, eps) : kInf;
    }
  }
}

// Q_w for a wrench set whose hull is not full-dimensional. The ray's exit from conv(W) equals its
// exit from conv(W + {0}) (docs/semantics.md 4), whose affine span is the linear span of W.
template <int D>
void q_w_without_full_dimension(QualityWorkspace::Impl& ws, std::span<const PointK<D>> points,
                                std::span<const PointK<D>> directions, double eps,
                                std::span<double> q_w) {
  auto& s = ws.scratch<D>();
  s.with_origin.assign(points.begin(), points.end());
  s.with_origin.push_back(PointK<D>::Zero());
  std::span<const PointK<D>> wo(s.with_origin);
  compute_affine_basis<D>(wo, eps, s.residual, s.basis);
  const int k = s.basis.dim;
  if (k == D) {
    const bool ok = s.hull.build(wo, eps) == HullStatus::ok;
    for (std::size_t i = 0; i < directions.size(); ++i)
      q_w[i] = directions[i].norm() == 0.0 ? 0.0
               : ok                        ? q_w_on_hull<D>(s.hull, directions[i], eps)
                                           : kInf;
    return;
  }
  const AffineBasis<D> basis = s.basis;
  switch (k) {
    case 1:
      q_w_in_subspace<1, D>(ws, basis, eps, wo, directions, q_w);
      return;
    case 2:
      if constexpr (D > 2) {
        q_w_in_subspace<2, D>(ws, basis, eps, wo, directions, q_w);
        return;
      }
      break;
    case 3:
      if constexpr (D > 3) {
        q_w_in_subspace<3, D>(ws, basis, eps, wo, directions, q_w);
        return;
      }
      break;
    case 4:
      if constexpr (D > 4) {
        q_w_in_subspace<4, D>(ws, basis, eps, wo, directions, q_w);
        return;
      }
      break;
    case 5:
      if constexpr (D > 5) {
        q_w_in_subspace<5, D>(ws, basis, eps, wo, directions, q_w);
        return;
      }
      break;
    default:
      break;
  }
  // k == 0: every wrench is zero; only the zero disturbance is resisted.
  for (std::size_t i = 0; i < directions.size(); ++i)
    q_w[i] = directions[i].norm() == 0.0 ? 0.0 : kInf;
}

// The metrics of a point set in its own space (6d, or projection).
template <int D>
// whole_hull: every facet is needed (the facet count, or the slice's metrics); otherwise only the
// facets that Q_eps and the rays read are built (ConvexHull::build_targeted).
QualityResult evaluate_points(QualityWorkspace::Impl& ws, std::span<const PointK<D>> points,
                              std::span<const PointK<D>> directions, std::span<double> q_w,
                              bool count_facets, bool whole_hull) {
  auto& s = ws.scratch<D>();
  bool finite = true;
  double eps = hull_eps<D>(points, &finite);
  QualityResult r;
  if (!finite) {
    // NaN compares false everywhere: a hull built on it would silently drop the point.
    r.status = QualityStatus::non_finite_input;
    std::fill(q_w.begin(), q_w.end(), std::numeric_limits<double>::infinity());
    return r;
  }
  auto build = [&] {
    return whole_hull ? s.hull.build(points, eps) : s.hull.build_targeted(points, eps, directions);
  };
  HullStatus status = build();
  if (status == HullStatus::numerical_failure) {
    eps *= tol::kRetryFactor;
    status = build();
  }
  r.affine_dim = s.hull.affine_dim();
  if (status != HullStatus::ok) {
    r.status = status == HullStatus::empty                  ? QualityStatus::no_wrenches
               : status == HullStatus::not_full_dimensional ? QualityStatus::not_full_dimensional
                                                            : QualityStatus::numerical_failure;
    q_w_without_full_dimension<D>(ws, points, directions, eps, q_w);
    return r;
  }
  r.full_dimensional = true;
  if (!s.hull.whole()) {
    // Stopped early with the origin strictly inside: the target facets give the metrics.
    r.q_eps_signed = s.hull.nearest_depth();
    r.force_closure = r.q_eps_signed > eps;
    r.q_eps = std::max(0.0, r.q_eps_signed);
    r.n_facets = -1;
    for (std::size_t k = 0; k < directions.size(); ++k)
      q_w[k] = s.hull.ray_exit_ratio(static_cast<int>(k));
    return r;
  }
  r.q_eps_signed = nearest_depth<D>(s.hull);
  r.force_closure = r.q_eps_signed > eps;
  r.q_eps = std::max(0.0, r.q_eps_signed);
  r.n_facets = count_facets ? s.hull.merged_facet_count() : -1;
  if (r.force_closure && !directions.empty()) {
    // The common case of a study: one reciprocal per facet, then each ray is a max of products.
    // A zero direction gives 0, as docs/semantics.md requires for w = 0.
    fill_inverse_depths<D>(s.hull, ws.inv_depth);
    q_w_inside_batch<D>(s.hull, ws.inv_depth.data(), directions, q_w);
  } else {
    for (std::size_t k = 0; k < directions.size(); ++k)
      q_w[k] = q_w_on_hull<D>(s.hull, directions[k], eps);
  }
  return r;
}

// The 6-D hull cut by the 3-D affine subspace {x : x_fixed = values} (docs/semantics.md 3). Each facet
// a.x + d <= 0 becomes a_free.y + (d + a_fixed.v) <= 0, renormalised by |a_free|.
void slice_metrics(QualityWorkspace::Impl& ws, const Space& space, double eps, bool count_facets,
                   QualityResult& r) {
  const ConvexHull<6>& hull = ws.d6.hull;
  std::array<int, 3> fixed{};
  for (int c = 0, j = 0; c < 6; ++c)
    if (std::find(space.free.begin(), space.free.end(), c) == space.free.end()) fixed[j++] = c;

  auto& dual = ws.d3;
  dual.points.clear();
  double min_distance = kInf;
  for (int f = 0; f < hull.facet_count(); ++f) {
    const Eigen::Vector3d a(hull.normal(space.free[0])[f], hull.normal(space.free[1])[f],
                            hull.normal(space.free[2])[f]);
    const double len = a.norm();
    if (len < tol::kSliceNormal) continue;
    double d = hull.offsets()[f];
    for (int j = 0; j < 3; ++j) d += hull.normal(fixed[j])[f] * space.fixed_values[j];
    d /= len;
    min_distance = std::min(min_distance, -d);
    // Dual point of the half-space a.y <= -d (only meaningful when -d > 0).
    if (-d > 0.0) dual.points.push_back(a / (len * -d));
  }
  r.q_eps_signed = std::isfinite(min_distance) ? min_distance : 0.0;
  r.force_closure = r.q_eps_signed > eps;
  r.q_eps = std::max(0.0, r.q_eps_signed);
  r.n_facets = count_facets ? 0 : -1;
  if (!r.force_closure || !count_facets) return;

  // The slice's facets are the half-spaces whose dual points are extreme points of the dual hull
  // (polarity about the origin, which is strictly inside the slice here). Duplicates collapse to
  // one hull vertex; a hull vertex is extreme only if the normals of its incident simplices span
  // 3-D (a vertex inside a flat face or on a straight edge of the dual is a half-space that only
  // touches the slice at a vertex or an edge: redundant).
  std::span<const Eigen::Vector3d> pts(dual.points);
  if (dual.hull.build(pts, hull_eps<3>(pts)) != HullStatus::ok) return;
  const int nv = static_cast<int>(pts.size());
  ws.vertex_rank.assign(nv, 0);
  ws.vertex_normals.resize(2 * nv);
  for (int f = 0; f < dual.hull.facet_count(); ++f) {
    const Eigen::Vector3d a(dual.hull.normal(0)[f], dual.hull.normal(1)[f], dual.hull.normal(2)[f]);
    for (int v : dual.hull.facet_vertices(f)) {
      int& rank = ws.vertex_rank[v];
      if (rank == 0) {
        ws.vertex_normals[2 * v] = a;
        rank = 1;
      } else if (rank == 1) {
        if (ws.vertex_normals[2 * v].cross(a).norm() > tol::kExtremeNormal) {
          ws.vertex_normals[2 * v + 1] = a;
          rank = 2;
        }
      } else if (rank == 2) {
        if (std::abs(ws.vertex_normals[2 * v].cross(ws.vertex_normals[2 * v + 1]).dot(a)) >
            tol::kExtremeNormal)
          rank = 3;
      }
    }
  }
  r.n_facets = static_cast<int>(std::count(ws.vertex_rank.begin(), ws.vertex_rank.end(), 3));
}

}  // namespace

QualityResult evaluate_quality(std::span<const Wrench> wrenches,
                               std::span<const Wrench> disturbances, const Space& space,
                               QualityWorkspace& workspace, std::span<double> q_w,
                               const QualityOptions& options) {
  GWSWEEP_EXPECTS(q_w.size() == disturbances.size());
  QualityWorkspace::Impl& ws = workspace.impl();

  if (space.kind == SpaceKind::projection) {
    auto project = [&](const Wrench& w) {
      return Eigen::Vector3d(w[space.free[0]], w[space.free[1]], w[space.free[2]]);
    };
    auto& s = ws.d3;
    s.directions.resize(disturbances.size());
    for (std::size_t k = 0; k < disturbances.size(); ++k)
      s.directions[k] = -project(disturbances[k]);
    s.points.resize(wrenches.size());
    for (std::size_t i = 0; i < wrenches.size(); ++i) s.points[i] = project(wrenches[i]);
    return evaluate_points<3>(ws, std::span<const Eigen::Vector3d>(s.points), s.directions, q_w,
                              options.count_facets, options.count_facets);
  }

  auto& s = ws.d6;
  s.directions.resize(disturbances.size());
  for (std::size_t k = 0; k < disturbances.size(); ++k) s.directions[k] = -disturbances[k];
  const bool sliced = space.kind == SpaceKind::slice;  // the slice reads every 6-D facet
  QualityResult r =
      evaluate_points<6>(ws, wrenches, s.directions, q_w, options.count_facets && !sliced,
                         options.count_facets || sliced);
  if (space.kind == SpaceKind::slice && r.full_dimensional)
    slice_metrics(ws, space, hull_eps<6>(wrenches), options.count_facets, r);
  return r;
}

const ConvexHull<3>& projection_hull(const QualityWorkspace& workspace) {
  return workspace.impl().d3.hull;
}

const ConvexHull<6>& wrench_hull_6d(const QualityWorkspace& workspace) {
  return workspace.impl().d6.hull;
}

}  // namespace gwsweep
