// ConvexHull::build_targeted: the hull built only as far as Q_eps and the rays need. Held
// against the full build and Qhull on random clouds around the origin and grasp wrench sets:
// the same nearest-facet distance and ray exits, the target facets final (no input point above
// them), the early stop actually taken, and the whole hull whenever the origin is not strictly
// inside.

#include "kernels/quickhull.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "kernels/hull_metrics.hpp"
#include "kernels/tolerances.hpp"
#include "testing/oracles/hull_eps.hpp"
#include "testing/oracles/qhull_oracle.hpp"
#include "testing/oracles/random_grasps.hpp"

namespace gwsweep {
namespace {

template <int D>
using P = Eigen::Matrix<double, D, 1>;

// The partial and the full hull come from different insertion orders: the same facets, planes
// equal to rounding (a rotated plane may be off by up to 1e-3 of eps before it is recomputed).
constexpr double kRoundingTol = 1e-9;
constexpr double kOracleTol = 1e-8;

template <int D>
P<D> facet_normal(const ConvexHull<D>& hull, int f) {
  P<D> a;
  for (int c = 0; c < D; ++c) a[c] = hull.normal(c)[f];
  return a;
}

// Index of the facet with the smallest -offset, and of the facet a ray from the origin leaves by.
template <int D>
int nearest(const ConvexHull<D>& hull) {
  int best = 0;
  for (int f = 1; f < hull.facet_count(); ++f)
    best = -hull.offsets()[f] < -hull.offsets()[best] ? f : best;
  return best;
}
template <int D>
int exit_facet(const ConvexHull<D>& hull, const P<D>& u) {
  int best = -1;
  double best_q = -std::numeric_limits<double>::infinity();
  for (int f = 0; f < hull.facet_count(); ++f) {
    const double q = facet_normal<D>(hull, f).dot(u) / -hull.offsets()[f];
    if (q > best_q) {
      best_q = q;
      best = f;
    }
  }
  return best;
}

struct Tally {
  int partial = 0, whole = 0;
};
// Facets of the partial hulls and of the full hulls of the same inputs, over a test.
long facets_built[2] = {0, 0};
// 3-D early stops: rays that SmallHull3's pivots solved, and rays they left to hull steps.
long rays_pivoted = 0, rays_stepped = 0;

// Builds pts both ways and compares. Returns whether the targeted build stopped early.
template <int D>
bool compare_builds(ConvexHull<D>& full, ConvexHull<D>& targeted, const std::vector<P<D>>& pts,
                    const std::vector<P<D>>& rays, const char* what, int trial) {
  SCOPED_TRACE(testing::Message() << what << " trial " << trial);
  const double eps = oracle::hull_eps<D>(pts);
  const HullStatus fs = full.build(pts, eps);
  const HullStatus ts = targeted.build_targeted(pts, eps, rays);
  EXPECT_EQ(ts, fs);
  if (fs != HullStatus::ok || ts != HullStatus::ok) return false;
  EXPECT_TRUE(full.whole());

  const double q_full = nearest_depth<D>(full), q_part = nearest_depth<D>(targeted);
  EXPECT_NEAR(q_part, q_full, kRoundingTol * std::max(1.0, std::abs(q_full)));
  // SmallHull3 finds the rays' exits by simplex pivots, whose triangles need not be facets of
  // the partial hull; the general build refines the exit facets themselves, so its partial hull
  // must give each ray's exit too.
  const bool pivoted_rays = !targeted.whole() && HullTestAccess::used_small_hull(targeted);
  for (const P<D>& u : rays) {
    if (u.squaredNorm() == 0.0 || pivoted_rays) continue;
    const double t_full = ray_exit_distance<D>(full, u.normalized(), eps);
    const double t_part = ray_exit_distance<D>(targeted, u.normalized(), eps);
    EXPECT_NEAR(t_part, t_full, kRoundingTol * std::max(1.0, std::abs(t_full)));
  }
  if (targeted.whole()) {
    // The whole hull, as build() makes it (its coplanar faces may be triangulated differently:
    // the points went in in another order).
    EXPECT_EQ(targeted.merged_facet_count(), full.merged_facet_count());
    return false;
  }
  // Stopped early: only when the origin is strictly inside, and the facets the metrics read are
  // final: no input point above them. (The hull of a subset may have more simplices than the
  // whole hull; fewer facets overall is checked by the callers.)
  EXPECT_GT(q_full, eps);
  // The metrics as the target facets give them (what evaluate_quality reads).
  EXPECT_NEAR(targeted.nearest_depth(), q_full, kRoundingTol * std::max(1.0, std::abs(q_full)));
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const double norm = rays[k].norm();
    const double expected =
        norm == 0.0 ? 0.0 : norm / ray_exit_distance<D>(full, rays[k] / norm, eps);
    EXPECT_NEAR(targeted.ray_exit_ratio(static_cast<int>(k)), expected,
                kRoundingTol * std::max(1.0, expected))
        << "ray " << k;
  }
  facets_built[0] += targeted.facet_count();
  facets_built[1] += full.facet_count();
  rays_pivoted += HullTestAccess::rays_by_pivots(targeted);
  rays_stepped += HullTestAccess::rays_by_steps(targeted);
  EXPECT_EQ(targeted.merged_facet_count(), -1);
  // The nearest facet is final. When several facets are exactly as near (symmetric inputs), the
  // build certifies one of them: at least one must be final.
  auto is_final = [&](int f) {
    const P<D> a = facet_normal<D>(targeted, f);
    for (const P<D>& p : pts)
      if (!(a.dot(p) + targeted.offsets()[f] <= 2 * eps)) return false;
    return true;
  };
  const double nearest_offset = targeted.offsets()[nearest<D>(targeted)];
  bool nearest_final = false;
  for (int f = 0; f < targeted.facet_count(); ++f)
    nearest_final |= targeted.offsets()[f] == nearest_offset && is_final(f);
  EXPECT_TRUE(nearest_final);
  for (const P<D>& u : rays)
    if (u.squaredNorm() > 0.0 && !pivoted_rays) {
      const int f = exit_facet<D>(targeted, u);
      EXPECT_TRUE(is_final(f)) << "exit facet " << f;
    }
  return true;
}

template <int D>
std::vector<P<D>> random_rays(std::mt19937_64& rng, int count) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<P<D>> rays(count);
  for (auto& u : rays)
    for (int c = 0; c < D; ++c) u[c] = g(rng);
  return rays;
}

// Gaussian clouds: centred (origin inside), shifted so that the origin is near or outside the
// boundary, and rounded to a grid (coplanar and duplicate points).
template <int D>
void clouds(int trials, int min_n, int max_n, unsigned seed, HullLinking linking,
            bool expect_small_hull = false) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_int_distribution<int> size(min_n, max_n), grid(-2, 2), rays_count(0, 5);
  ConvexHull<D> full, targeted;
  HullTestAccess::set_linking(full, linking);
  HullTestAccess::set_linking(targeted, linking);
  Tally tally;
  int small = 0;  // 3-D: builds that SmallHull3 made
  facets_built[0] = facets_built[1] = 0;
  rays_pivoted = rays_stepped = 0;
  for (int t = 0; t < trials; ++t) {
    const int kind = t % 3;  // 0 centred, 1 shifted, 2 grid
    std::vector<P<D>> pts(size(rng));
    for (auto& p : pts)
      for (int c = 0; c < D; ++c)
        p[c] = kind == 2 ? grid(rng) : g(rng) + (kind == 1 && c == 0 ? 2.5 : 0.0);
    std::vector<P<D>> rays = random_rays<D>(rng, rays_count(rng));
    if (!rays.empty() && t % 5 == 0) rays[0].setZero();  // a zero ray is ignored
    const bool early = compare_builds<D>(full, targeted, pts, rays, "cloud", t);
    (early ? tally.partial : tally.whole) += 1;
    small += early && HullTestAccess::used_small_hull(targeted);
    if (::testing::Test::HasFailure()) return;
  }
  // Both outcomes are exercised.
  EXPECT_GT(tally.partial, trials / 4);
  EXPECT_GT(tally.whole, trials / 10);
  EXPECT_LT(facets_built[0], facets_built[1]);
  if (expect_small_hull) {
    EXPECT_GT(small, tally.partial / 2);
    // The pivots carry the rays; hull steps only catch what they give up (a broken ratio test
    // would leave rays outside their triangles and hand nearly all of them over).
    EXPECT_GT(rays_pivoted, 0);
    EXPECT_LE(rays_stepped * 20, rays_pivoted) << rays_stepped << " rays by hull steps";
  } else {
    EXPECT_EQ(small, 0);
    EXPECT_EQ(rays_pivoted + rays_stepped, 0);
  }
  std::printf(
      "D=%d: %d stopped early (%ld facets, %ld in the whole hulls), %d whole; rays %ld by pivots, "
      "%ld by steps\n",
      D, tally.partial, facets_built[0], facets_built[1], tally.whole, rays_pivoted, rays_stepped);
}

TEST(BuildTargeted, CloudsIn6D) { clouds<6>(150, 8, 40, 1, HullLinking::automatic); }
TEST(BuildTargeted, CloudsIn6DBeyond64Points) { clouds<6>(20, 65, 90, 2, HullLinking::automatic); }
TEST(BuildTargeted, CloudsIn6DLinkedByWalks) { clouds<6>(40, 8, 30, 3, HullLinking::walks); }
TEST(BuildTargeted, CloudsIn4D) { clouds<4>(200, 6, 40, 4, HullLinking::automatic); }
TEST(BuildTargeted, CloudsIn3DGeneralBuild) { clouds<3>(300, 5, 60, 5, HullLinking::keys); }
TEST(BuildTargeted, CloudsIn3DSmallHull) { clouds<3>(300, 5, 64, 6, HullLinking::automatic, true); }
TEST(BuildTargeted, CloudsIn3DBeyond64Points) { clouds<3>(60, 65, 150, 7, HullLinking::automatic); }

// Grasp wrench sets (coplanar by construction) in 6-D and their force projections, against the
// full build and against Qhull.
TEST(BuildTargeted, TripodWrenchSetsAgainstQhull) {
  std::mt19937_64 rng(8);
  const TorqueFrame frame{Vec3(0, 0, -40), 80};
  rays_pivoted = rays_stepped = 0;
  const ContactModel models[] = {{ContactModelKind::pcwf, 8, 0.0, SfcSampling::parametric},
                                 {ContactModelKind::pcwf, 4, 0.0, SfcSampling::parametric},
                                 {ContactModelKind::sfc, 8, 4.0, SfcSampling::parametric}};
  ConvexHull<6> full6, part6;
  ConvexHull<3> full3, part3;
  int early6 = 0, early3 = 0, grasps = 0;
  facets_built[0] = facets_built[1] = 0;
  for (const ContactModel& model : models) {
    for (int g = 0; g < 40; ++g, ++grasps) {
      const auto contacts = g % 2 ? oracle::random_tripod(rng, 40, 0.5)
                                  : oracle::random_sphere_grasp(rng, 3 + g % 3, 40, 0.5);
      const auto wrenches = oracle::grasp_wrenches(contacts, model, frame);
      std::vector<P<6>> pts6(wrenches.begin(), wrenches.end());
      std::vector<P<3>> pts3;
      for (const Wrench& w : wrenches) pts3.push_back(w.head<3>());
      const auto rays6 = random_rays<6>(rng, 4);
      const auto rays3 = random_rays<3>(rng, 4);
      early6 += compare_builds<6>(full6, part6, pts6, rays6, "6-D grasp", g);
      early3 += compare_builds<3>(full3, part3, pts3, rays3, "force projection", g);
      std::vector<Eigen::VectorXd> dyn6(pts6.begin(), pts6.end());
      const oracle::QhullResult q = oracle::qhull_hull(dyn6, "");
      ASSERT_TRUE(q.ok) << q.error;
      EXPECT_NEAR(nearest_depth<6>(part6), oracle::qhull_q_eps_signed(q), kOracleTol);
      const double eps = oracle::hull_eps<6>(pts6);
      for (const P<6>& u : rays6) {
        const double ours =
            q_w_from_exit(1.0, ray_exit_distance<6>(part6, u.normalized(), eps), eps);
        const double theirs = oracle::qhull_q_w(q, -u.normalized(), eps);
        if (std::isinf(theirs))
          EXPECT_EQ(ours, theirs);
        else
          EXPECT_NEAR(ours, theirs, kOracleTol * std::max(1.0, theirs));
      }
      if (::testing::Test::HasFailure()) return;
    }
  }
  EXPECT_GT(early6, grasps / 3);
  EXPECT_GT(early3, grasps / 3);
  EXPECT_LT(facets_built[0], facets_built[1]);
  EXPECT_GT(rays_pivoted, grasps);  // the force projections' rays, by SmallHull3's pivots
  EXPECT_LE(rays_stepped * 20, rays_pivoted) << rays_stepped << " rays by hull steps";
  std::printf(
      "%d grasps: %d stopped early in 6-D, %d in 3-D (%ld facets, %ld in the whole hulls)\n",
      grasps, early6, early3, facets_built[0], facets_built[1]);
}

// More rays than SmallHull3 targets (kMaxRays: it builds the whole hull; the general build targets
// any number), and rays with an infinite or NaN coordinate (the whole hull): the metrics equal
// the whole hull's.
template <int D>
void many_or_non_finite_rays(HullLinking linking, unsigned seed, bool many_build_whole) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  ConvexHull<D> full, targeted;
  HullTestAccess::set_linking(full, linking);
  HullTestAccess::set_linking(targeted, linking);
  std::vector<P<D>> pts(30);
  for (auto& p : pts)
    for (int c = 0; c < D; ++c) p[c] = g(rng);
  const double eps = oracle::hull_eps<D>(pts);
  std::vector<P<D>> many = random_rays<D>(rng, SmallHull3::kMaxRays + 6);
  std::vector<P<D>> odd = random_rays<D>(rng, 3);
  odd[1][0] = std::numeric_limits<double>::infinity();
  odd[2][D - 1] = std::numeric_limits<double>::quiet_NaN();
  ASSERT_EQ(full.build(pts, eps), HullStatus::ok);
  for (const auto* rays : {&many, &odd}) {
    ASSERT_EQ(targeted.build_targeted(pts, eps, *rays), HullStatus::ok);
    if (many_build_whole || rays == &odd) {
      EXPECT_TRUE(targeted.whole());
    }
    if (targeted.whole()) {
      EXPECT_EQ(targeted.merged_facet_count(), full.merged_facet_count());
    }
    EXPECT_NEAR(nearest_depth<D>(targeted), nearest_depth<D>(full), kRoundingTol);
    for (const P<D>& u : many)
      EXPECT_NEAR(ray_exit_distance<D>(targeted, u.normalized(), eps),
                  ray_exit_distance<D>(full, u.normalized(), eps), kRoundingTol);
  }
}

TEST(BuildTargeted, ManyOrNonFiniteRaysIn3D) {
  many_or_non_finite_rays<3>(HullLinking::automatic, 10, true);
}
TEST(BuildTargeted, ManyOrNonFiniteRaysIn3DGeneralBuild) {
  many_or_non_finite_rays<3>(HullLinking::keys, 11, false);
}
TEST(BuildTargeted, ManyOrNonFiniteRaysIn6D) {
  many_or_non_finite_rays<6>(HullLinking::automatic, 12, false);
}

// The origin exactly on the boundary (a face, an edge, a vertex of a cube): not strictly inside,
// so the whole hull is built.
TEST(BuildTargeted, OriginOnTheBoundaryBuildsTheWholeHull) {
  const P<3> shifts[] = {P<3>(1, 0, 0), P<3>(1, 1, 0), P<3>(1, 1, 1)};
  ConvexHull<3> hull;
  HullTestAccess::set_linking(hull, HullLinking::keys);
  for (const P<3>& shift : shifts) {
    std::vector<P<3>> pts;
    for (int i = 0; i < 8; ++i)
      pts.push_back(P<3>(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1) + shift);
    const std::vector<P<3>> rays = {P<3>(-1, 0.2, 0.1)};
    ASSERT_EQ(hull.build_targeted(pts, oracle::hull_eps<3>(pts), rays), HullStatus::ok);
    EXPECT_TRUE(hull.whole());
    EXPECT_EQ(hull.merged_facet_count(), 6);
    EXPECT_NEAR(nearest_depth<3>(hull), 0.0, 1e-12);
  }
}

// A known answer: the cross-polytope |x|_1 <= 1 in 6-D with extra points inside. Every facet is
// at distance 1/sqrt(6); the ray along e_0 leaves at t = 1.
TEST(BuildTargeted, CrossPolytopeKnownAnswer) {
  std::vector<P<6>> pts;
  for (int c = 0; c < 6; ++c)
    for (double s : {1.0, -1.0}) {
      P<6> p = P<6>::Zero();
      p[c] = s;
      pts.push_back(p);
    }
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (int k = 0; k < 10; ++k) {
    P<6> p;
    for (int c = 0; c < 6; ++c) p[c] = u(rng);
    pts.push_back(p);
  }
  ConvexHull<6> hull;
  const std::vector<P<6>> rays = {P<6>::Unit(0), P<6>::Zero()};
  ASSERT_EQ(hull.build_targeted(pts, oracle::hull_eps<6>(pts), rays), HullStatus::ok);
  EXPECT_NEAR(nearest_depth<6>(hull), 1.0 / std::sqrt(6.0), 1e-14);
  EXPECT_NEAR(ray_exit_distance<6>(hull, P<6>::Unit(0), oracle::hull_eps<6>(pts)), 1.0, 1e-14);
}

}  // namespace
}  // namespace gwsweep
