// The quickhull three ways: exact answers on hand-built shapes, properties on random and
// degenerate input, and facet counts / offsets against Qhull.

#include "kernels/quickhull.hpp"

#include <cstdio>
#include <map>
#include <random>
#include <string>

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

// Allowed disagreement with Qhull on offsets: both hulls are exact up to their tolerances.
constexpr double kOracleTol = 1e-8;

// Every input point is inside or on the hull; every facet's vertices are on its plane; normals
// are unit length.
template <int D>
void expect_hull_properties(const ConvexHull<D>& hull, const std::vector<P<D>>& pts, double eps) {
  ASSERT_EQ(hull.status(), HullStatus::ok);
  for (int f = 0; f < hull.facet_count(); ++f) {
    P<D> a;
    for (int c = 0; c < D; ++c) a[c] = hull.normal(c)[f];
    EXPECT_NEAR(a.norm(), 1.0, 1e-12);
    for (int v : hull.facet_vertices(f))
      EXPECT_NEAR(a.dot(pts[v]) + hull.offsets()[f], 0.0, 10 * eps);
    for (const auto& p : pts) EXPECT_LE(a.dot(p) + hull.offsets()[f], 10 * eps) << "facet " << f;
  }
}

template <int D>
std::vector<Eigen::VectorXd> dyn(const std::vector<P<D>>& pts) {
  std::vector<Eigen::VectorXd> out;
  for (const auto& p : pts) out.push_back(p);
  return out;
}

template <int D>
void expect_matches_qhull(ConvexHull<D>& hull, const std::vector<P<D>>& pts) {
  const oracle::QhullResult q = oracle::qhull_hull(dyn<D>(pts), "");
  ASSERT_TRUE(q.ok) << q.error;
  EXPECT_EQ(hull.merged_facet_count(), q.n_facets);
  EXPECT_NEAR(nearest_depth<D>(hull), oracle::qhull_q_eps_signed(q), kOracleTol);
}

std::vector<P<3>> cube_points() {
  std::vector<P<3>> pts;
  for (int i = 0; i < 8; ++i) pts.push_back(P<3>(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  return pts;
}

TEST(QuickhullExact, CubeHasTwelveTrianglesAndSixFaces) {
  const auto pts = cube_points();
  ConvexHull<3> hull;
  ASSERT_EQ(hull.build(pts, oracle::hull_eps<3>(pts)), HullStatus::ok);
  EXPECT_EQ(hull.facet_count(), 12);
  EXPECT_EQ(hull.merged_facet_count(), 6);
  EXPECT_NEAR(nearest_depth<3>(hull), 1.0, 1e-15);
  expect_hull_properties<3>(hull, pts, oracle::hull_eps<3>(pts));
}

TEST(QuickhullExact, CubeWithFacePointsDuplicatesAndInteriorPoints) {
  auto pts = cube_points();
  const auto corners = pts;
  for (const auto& c : corners) pts.push_back(c);  // duplicates
  pts.push_back(P<3>(0, 0, 1));                    // face centres (coplanar)
  pts.push_back(P<3>(1, 0.3, -0.2));
  pts.push_back(P<3>(0.5, 1, 0.5));
  pts.push_back(P<3>(0.1, -0.2, 0.3));  // interior
  pts.push_back(P<3>(1, 1, 0));         // on an edge
  ConvexHull<3> hull;
  ASSERT_EQ(hull.build(pts, oracle::hull_eps<3>(pts)), HullStatus::ok);
  EXPECT_EQ(hull.merged_facet_count(), 6);
  EXPECT_NEAR(nearest_depth<3>(hull), 1.0, 1e-15);
  expect_hull_properties<3>(hull, pts, oracle::hull_eps<3>(pts));
}

TEST(QuickhullExact, SixDimensionalHypercubeAndCrossPolytope) {
  std::vector<P<6>> cube, cross;
  for (int i = 0; i < 64; ++i) {
    P<6> p;
    for (int c = 0; c < 6; ++c) p[c] = (i >> c) & 1 ? 1.0 : -1.0;
    cube.push_back(p);
  }
  for (int c = 0; c < 6; ++c) {
    cross.push_back(P<6>::Unit(c));
    cross.push_back(-P<6>::Unit(c));
  }
  ConvexHull<6> hull;
  ASSERT_EQ(hull.build(cube, oracle::hull_eps<6>(cube)), HullStatus::ok);
  EXPECT_EQ(hull.merged_facet_count(), 12);  // 2 * 6 facets
  EXPECT_NEAR(nearest_depth<6>(hull), 1.0, 1e-14);
  expect_hull_properties<6>(hull, cube, oracle::hull_eps<6>(cube));

  ASSERT_EQ(hull.build(cross, oracle::hull_eps<6>(cross)), HullStatus::ok);
  EXPECT_EQ(hull.facet_count(), 64);  // 2^6 simplices, none coplanar
  EXPECT_EQ(hull.merged_facet_count(), 64);
  EXPECT_NEAR(nearest_depth<6>(hull), 1.0 / std::sqrt(6.0), 1e-14);
}

TEST(QuickhullExact, SquareInTwoDimensions) {
  std::vector<P<2>> pts = {P<2>(0, 0), P<2>(2, 0), P<2>(2, 2), P<2>(0, 2), P<2>(1, 1), P<2>(1, 0)};
  ConvexHull<2> hull;
  ASSERT_EQ(hull.build(pts, oracle::hull_eps<2>(pts)), HullStatus::ok);
  EXPECT_EQ(hull.merged_facet_count(), 4);
  expect_hull_properties<2>(hull, pts, oracle::hull_eps<2>(pts));
}

TEST(QuickhullDegenerate, LowerDimensionalInputIsReportedNotBuilt) {
  ConvexHull<3> hull;
  std::vector<P<3>> none;
  EXPECT_EQ(hull.build(none, 1e-9), HullStatus::empty);
  EXPECT_EQ(hull.affine_dim(), -1);

  std::vector<P<3>> same(5, P<3>(1, 2, 3));
  EXPECT_EQ(hull.build(same, 1e-9), HullStatus::not_full_dimensional);
  EXPECT_EQ(hull.affine_dim(), 0);

  std::vector<P<3>> line = {P<3>(0, 0, 0), P<3>(1, 1, 1), P<3>(2, 2, 2), P<3>(-1, -1, -1)};
  EXPECT_EQ(hull.build(line, 1e-9), HullStatus::not_full_dimensional);
  EXPECT_EQ(hull.affine_dim(), 1);

  std::vector<P<3>> plane = {P<3>(0, 0, 0), P<3>(1, 0, 0), P<3>(0, 1, 0), P<3>(1, 1, 0),
                             P<3>(0.5, 0.2, 1e-12)};
  EXPECT_EQ(hull.build(plane, 1e-9), HullStatus::not_full_dimensional);
  EXPECT_EQ(hull.affine_dim(), 2);
  EXPECT_EQ(hull.facet_count(), 0);
  EXPECT_EQ(hull.merged_facet_count(), 0);
}

TEST(QuickhullDegenerate, PointsOnASphereGreatCircleAreFlatIn3D) {
  std::vector<P<3>> pts;
  for (int i = 0; i < 50; ++i) pts.push_back(P<3>(std::cos(i * 0.3), std::sin(i * 0.3), 0));
  ConvexHull<3> hull;
  EXPECT_EQ(hull.build(pts, oracle::hull_eps<3>(pts)), HullStatus::not_full_dimensional);
  EXPECT_EQ(hull.affine_dim(), 2);
}

// Random clouds, including rounded coordinates that make many points exactly coplanar, built
// with the given way of linking the cone.
template <int D>
void random_cloud_against_qhull(int trials, int n, bool rounded, unsigned seed,
                                HullLinking linking = HullLinking::automatic) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_int_distribution<int> grid(-2, 2);
  ConvexHull<D> hull;
  HullTestAccess::set_linking(hull, linking);
  for (int t = 0; t < trials; ++t) {
    std::vector<P<D>> pts(n);
    for (auto& p : pts)
      for (int c = 0; c < D; ++c) p[c] = rounded ? grid(rng) : g(rng);
    const double eps = oracle::hull_eps<D>(pts);
    if (hull.build(pts, eps) != HullStatus::ok) {
      ADD_FAILURE() << "trial " << t << " status " << static_cast<int>(hull.status());
      continue;
    }
    expect_hull_properties<D>(hull, pts, eps);
    expect_matches_qhull<D>(hull, pts);
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "first failing trial " << t;
      return;
    }
  }
}

TEST(QuickhullRandom, GaussianCloudsMatchQhull3D) {
  random_cloud_against_qhull<3>(300, 40, false, 1);
}
TEST(QuickhullRandom, GaussianCloudsMatchQhull4D) {
  random_cloud_against_qhull<4>(100, 30, false, 2);
}
TEST(QuickhullRandom, GaussianCloudsMatchQhull6D) {
  random_cloud_against_qhull<6>(60, 30, false, 3);
}
TEST(QuickhullRandom, IntegerGridCloudsWithCoplanarPointsMatchQhull3D) {
  random_cloud_against_qhull<3>(300, 60, true, 4);
}
// Massively coplanar in 4-D and 6-D too (a 5^D grid): where eps-thick visibility can make a
// horizon that is not a manifold.
TEST(QuickhullRandom, IntegerGridCloudsWithCoplanarPointsMatchQhull4D) {
  random_cloud_against_qhull<4>(100, 60, true, 5);
}
TEST(QuickhullRandom, IntegerGridCloudsWithCoplanarPointsMatchQhull6D) {
  random_cloud_against_qhull<6>(30, 40, true, 6);
}

}  // namespace
}  // namespace gwsweep

namespace gwsweep {
namespace {

// Grasp wrench sets are coplanar by construction (each pcwf contact's wrenches lie in a 2-D
// affine plane, each sfc contact's in a 3-D one): every wrench inside or on the hull, every facet
// supported by input points, and the same facets as Qhull.
TEST(QuickhullGraspWrenchSets, TripodsIn6DAndTheirForceProjections) {
  std::mt19937_64 rng(31);
  const TorqueFrame frame{Vec3(0, 0, -40), 80};
  const ContactModel models[] = {{ContactModelKind::pcwf, 8, 0.0, SfcSampling::parametric},
                                 {ContactModelKind::sfc, 8, 4.0, SfcSampling::parametric}};
  ConvexHull<6> hull6;
  ConvexHull<3> hull3;
  for (const ContactModel& model : models) {
    for (int g = 0; g < 40; ++g) {
      const auto wrenches =
          oracle::grasp_wrenches(oracle::random_tripod(rng, 40, 0.5), model, frame);
      std::vector<P<6>> pts6(wrenches.begin(), wrenches.end());
      std::vector<P<3>> pts3;
      for (const Wrench& w : wrenches) pts3.push_back(w.head<3>());
      ASSERT_EQ(hull6.build(pts6, oracle::hull_eps<6>(pts6)), HullStatus::ok);
      expect_hull_properties<6>(hull6, pts6, oracle::hull_eps<6>(pts6));
      expect_matches_qhull<6>(hull6, pts6);
      ASSERT_EQ(hull3.build(pts3, oracle::hull_eps<3>(pts3)), HullStatus::ok);
      expect_hull_properties<3>(hull3, pts3, oracle::hull_eps<3>(pts3));
      expect_matches_qhull<3>(hull3, pts3);
      if (::testing::Test::HasFailure()) return;
    }
  }
}

}  // namespace
}  // namespace gwsweep

namespace gwsweep {
namespace {

// Every way of linking the cone (the 3-D horizon chain, ridge bits, hashed ridge codes, walks
// around ridges) builds the same hull as Qhull, on random clouds and on grasp wrench sets; and
// clouds of more than 64 points (where the automatic choice switches to hashed codes) do too.
template <int D>
void linking_against_qhull(HullLinking linking, int trials, int n, unsigned seed) {
  random_cloud_against_qhull<D>(trials, n, false, seed, linking);
}

using Linking6 = HullLinking;
using Linking4 = HullLinking;
using Linking3 = HullLinking;

TEST(QuickhullLinking, HashedCodesMatchQhull) {
  linking_against_qhull<6>(Linking6::hashed_codes, 20, 30, 41);
  linking_against_qhull<4>(Linking4::hashed_codes, 40, 30, 42);
}

TEST(QuickhullLinking, KeysWithoutTheHorizonChainMatchQhull) {
  linking_against_qhull<3>(Linking3::keys, 100, 40, 50);
  linking_against_qhull<3>(Linking3::keys, 10, 300, 51);
  linking_against_qhull<6>(Linking6::keys, 10, 30, 52);
}

TEST(QuickhullLinking, WalksMatchQhull) {
  linking_against_qhull<6>(Linking6::walks, 20, 30, 43);
  linking_against_qhull<4>(Linking4::walks, 40, 30, 44);
  linking_against_qhull<3>(Linking3::walks, 100, 40, 45);
}

TEST(QuickhullLinking, MoreThan64PointsMatchQhull) {
  linking_against_qhull<6>(Linking6::automatic, 5, 90, 46);
  linking_against_qhull<4>(Linking4::automatic, 10, 150, 47);
  linking_against_qhull<3>(Linking3::automatic, 20, 300, 48);
}

TEST(QuickhullLinking, GraspWrenchSetsAreTheSameHullWhicheverWay) {
  std::mt19937_64 rng(49);
  const TorqueFrame frame{Vec3(0, 0, -40), 80};
  const ContactModel pcwf{ContactModelKind::pcwf, 8, 0.0, SfcSampling::parametric};
  const ContactModel sfc{ContactModelKind::sfc, 8, 4.0, SfcSampling::parametric};
  ConvexHull<6> automatic, hashed, walks;
  HullTestAccess::set_linking(hashed, Linking6::hashed_codes);
  HullTestAccess::set_linking(walks, Linking6::walks);
  for (int g = 0; g < 20; ++g) {
    // Tripods (24 and 60 wrenches) and a five-finger soft grasp (100 wrenches: hashed codes).
    const auto contacts = g % 4 == 3 ? oracle::random_sphere_grasp(rng, 5, 40, 0.5)
                                     : oracle::random_tripod(rng, 40, 0.5);
    const auto wrenches = oracle::grasp_wrenches(contacts, g % 2 == 0 ? pcwf : sfc, frame);
    std::vector<P<6>> pts(wrenches.begin(), wrenches.end());
    const double eps = oracle::hull_eps<6>(pts);
    ASSERT_EQ(automatic.build(pts, eps), HullStatus::ok) << "grasp " << g;
    ASSERT_EQ(hashed.build(pts, eps), HullStatus::ok) << "grasp " << g;
    ASSERT_EQ(walks.build(pts, eps), HullStatus::ok) << "grasp " << g;
    expect_matches_qhull<6>(automatic, pts);
    EXPECT_EQ(hashed.merged_facet_count(), automatic.merged_facet_count()) << "grasp " << g;
    EXPECT_EQ(walks.merged_facet_count(), automatic.merged_facet_count()) << "grasp " << g;
    EXPECT_EQ(hashed.facet_count(), automatic.facet_count()) << "grasp " << g;
    EXPECT_EQ(walks.facet_count(), automatic.facet_count()) << "grasp " << g;
    EXPECT_NEAR(nearest_depth<6>(hashed), nearest_depth<6>(automatic), kOracleTol);
    EXPECT_NEAR(nearest_depth<6>(walks), nearest_depth<6>(automatic), kOracleTol);
    expect_hull_properties<6>(walks, pts, eps);
    expect_hull_properties<6>(hashed, pts, eps);
    if (::testing::Test::HasFailure()) return;
  }
}

}  // namespace
}  // namespace gwsweep

namespace gwsweep {
namespace {

// SmallHull3, the 3-D build for at most 64 points that ConvexHull<3> tries first: on each input
// the same status as the general build (forced with Linking::keys), and when a hull exists the
// same hull: the facet properties, the merged facet count, the minimum offset, ray exits, and
// Qhull's answer. With `thin` (a slab tens of eps thick) only the status is compared: two
// hulls that are each right within eps differ there by several eps in their offsets and much
// more in grazing ray exits, Qhull's tolerances merge such facets differently, and the general
// build's slivers leave points up to about 15 eps outside (the small build declines the thinnest
// slabs). Returns whether the small build was used.
bool expect_small_hull_matches_general(const std::vector<P<3>>& pts, const std::string& what,
                                       bool thin = false) {
  SCOPED_TRACE(what);
  ConvexHull<3> hull, general;
  HullTestAccess::set_linking(general, HullLinking::keys);
  const double eps = oracle::hull_eps<3>(pts);
  const HullStatus status = hull.build(pts, eps);
  EXPECT_EQ(status, general.build(pts, eps));
  EXPECT_FALSE(HullTestAccess::used_small_hull(general));
  if (status != HullStatus::ok || general.status() != HullStatus::ok || thin)
    return HullTestAccess::used_small_hull(hull);
  expect_hull_properties<3>(hull, pts, eps);
  EXPECT_EQ(hull.merged_facet_count(), general.merged_facet_count());
  const double scale = eps / tol::kRelative;
  EXPECT_NEAR(nearest_depth<3>(hull), nearest_depth<3>(general), 1e-12 * scale);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 8; ++k) {
    const P<3> u = oracle::random_unit_vector(rng);
    EXPECT_NEAR(ray_exit_distance<3>(hull, u, eps), ray_exit_distance<3>(general, u, eps),
                1e-9 * scale)
        << "ray " << k;
  }
  expect_matches_qhull<3>(hull, pts);
  return HullTestAccess::used_small_hull(hull);
}

TEST(QuickhullSmall3D, GaussianCloudsOfEverySizeUpTo64) {
  std::mt19937_64 rng(61);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int n : {4, 5, 6, 8, 12, 24, 40, 63, 64}) {
    for (int t = 0; t < 40; ++t) {
      std::vector<P<3>> pts(n);
      for (auto& p : pts) p = P<3>(g(rng), g(rng), g(rng));
      EXPECT_TRUE(expect_small_hull_matches_general(
          pts, "n " + std::to_string(n) + " trial " + std::to_string(t)));
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TEST(QuickhullSmall3D, PointsOnASphereAreAllVertices) {
  std::mt19937_64 rng(62);
  for (int t = 0; t < 40; ++t) {
    std::vector<P<3>> pts(64);
    for (auto& p : pts) p = 3.0 * oracle::random_unit_vector(rng);
    EXPECT_TRUE(expect_small_hull_matches_general(pts, "trial " + std::to_string(t)));
    ConvexHull<3> hull;
    ASSERT_EQ(hull.build(pts, oracle::hull_eps<3>(pts)), HullStatus::ok);
    EXPECT_EQ(hull.facet_count(), 2 * 64 - 4);
    if (::testing::Test::HasFailure()) return;
  }
}

// A 5 x 5 x 5 grid: duplicates, coplanar faces, collinear edges.
TEST(QuickhullSmall3D, IntegerGridCloudsWithCoplanarAndDuplicatePoints) {
  std::mt19937_64 rng(63);
  std::uniform_int_distribution<int> grid(-2, 2);
  int used = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    std::vector<P<3>> pts(20 + t % 45);
    for (auto& p : pts) p = P<3>(grid(rng), grid(rng), grid(rng));
    used += expect_small_hull_matches_general(pts, "trial " + std::to_string(t));
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GE(used, trials * 9 / 10);  // declining is allowed, but must stay rare
}

// The projections the kernel builds: pcwf 4, 8 and 16 edges and sfc, 3 to 5 contacts, onto the
// default free coordinates and onto the force coordinates.
TEST(QuickhullSmall3D, GraspWrenchProjections) {
  std::mt19937_64 rng(64);
  const TorqueFrame frame{Vec3(0, 0, -40), 80};
  const ContactModel models[] = {{ContactModelKind::pcwf, 4, 0.0, SfcSampling::parametric},
                                 {ContactModelKind::pcwf, 8, 0.0, SfcSampling::parametric},
                                 {ContactModelKind::pcwf, 16, 0.0, SfcSampling::parametric},
                                 {ContactModelKind::sfc, 8, 4.0, SfcSampling::parametric}};
  const std::array<std::array<int, 3>, 2> projections = {{{kFz, kTx, kTy}, {kFx, kFy, kFz}}};
  for (const ContactModel& model : models) {
    for (int g = 0; g < 24; ++g) {
      const int contacts = 3 + g % 3;
      const auto grasp = contacts == 3 ? oracle::random_tripod(rng, 40, 0.5)
                                       : oracle::random_sphere_grasp(rng, contacts, 40, 0.5);
      const auto wrenches = oracle::grasp_wrenches(grasp, model, frame);
      if (wrenches.size() > 64) continue;
      for (const auto& free : projections) {
        std::vector<P<3>> pts;
        for (const Wrench& w : wrenches) pts.push_back(P<3>(w[free[0]], w[free[1]], w[free[2]]));
        EXPECT_TRUE(expect_small_hull_matches_general(pts, "grasp " + std::to_string(g)));
      }
      if (::testing::Test::HasFailure()) return;
    }
  }
}

// Slabs from exactly flat to thousands of eps thick: the small build must agree with the general
// one about whether there is a hull at all, build it when the slab is clearly thick, agree on the
// slab's half-thickness within a few eps, and at 4096 eps hold every point within 10 eps. (Below
// that, both builds' eps-thick visibility leaves some points farther out, up to hundreds of eps
// for the general build on slabs a few eps thick, which the small build declines; and Qhull's
// merging of such thin facets follows its own tolerances, so it is no oracle here.)
TEST(QuickhullSmall3D, FlatAndNearlyFlatInputsAgreeWithTheGeneralBuild) {
  std::mt19937_64 rng(65);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  // How far outside its own facets the general build leaves a point (in eps): printed and held
  // to the ceilings below, the docs/semantics.md section 5's figures for such slabs.
  auto worst_outside = [](const ConvexHull<3>& hull, const std::vector<P<3>>& pts) {
    double worst = 0.0;
    for (int f = 0; f < hull.facet_count(); ++f)
      for (const auto& p : pts)
        worst = std::max(worst, hull.normal(0)[f] * p[0] + hull.normal(1)[f] * p[1] +
                                    hull.normal(2)[f] * p[2] + hull.offsets()[f]);
    return worst / oracle::hull_eps<3>(pts);
  };
  // Measured figures (seed 65): 0, 0, 1.5, 726.5, 436.5, 72.6, 18.1, 49.6, 14.6 and 0 eps; the
  // ceilings sit slightly above them, so that a regression of the general build fails here.
  const std::map<double, double> worst_ceiling = {
      {0.0, 0.5},  {0.5, 0.5},   {1.0, 2.0},   {2.0, 760.0},  {4.0, 460.0},
      {8.0, 80.0}, {16.0, 20.0}, {64.0, 55.0}, {512.0, 16.0}, {4096.0, 0.5}};
  for (double thickness : {0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 64.0, 512.0, 4096.0}) {
    int used = 0;
    double general_worst = 0.0;
    for (int t = 0; t < 40; ++t) {
      std::vector<P<3>> pts(30);
      for (auto& p : pts) p = P<3>(unit(rng), unit(rng), 0.0);
      const double eps = oracle::hull_eps<3>(pts);
      for (auto& p : pts) p[2] = 0.5 * thickness * eps * unit(rng);
      for (auto& p : pts) p = turn * p;  // a tilted slab, so that no coordinate is special
      const std::string what =
          "thickness " + std::to_string(thickness) + " trial " + std::to_string(t);
      const bool small = expect_small_hull_matches_general(pts, what, true);
      used += small;
      ConvexHull<3> general_only;
      HullTestAccess::set_linking(general_only, HullLinking::keys);
      if (general_only.build(pts, oracle::hull_eps<3>(pts)) == HullStatus::ok)
        general_worst = std::max(general_worst, worst_outside(general_only, pts));
      if (small && thickness >= 512.0) {
        ConvexHull<3> hull, general;
        HullTestAccess::set_linking(general, HullLinking::keys);
        ASSERT_EQ(hull.build(pts, oracle::hull_eps<3>(pts)), HullStatus::ok);
        ASSERT_EQ(general.build(pts, oracle::hull_eps<3>(pts)), HullStatus::ok);
        if (thickness >= 4096.0) expect_hull_properties<3>(hull, pts, oracle::hull_eps<3>(pts));
        EXPECT_NEAR(nearest_depth<3>(hull), nearest_depth<3>(general), 4 * oracle::hull_eps<3>(pts))
            << what;
      }
      if (::testing::Test::HasFailure()) return;
    }
    std::printf(
        "slab %g eps thick: small build used %d of 40, general build leaves points up to %.1f eps "
        "outside\n",
        thickness, used, general_worst);
    EXPECT_LE(general_worst, worst_ceiling.at(thickness)) << "thickness " << thickness;
    if (thickness <= 1.0) {
      EXPECT_EQ(used, 0) << "thickness " << thickness;
    }
    if (thickness >= 4096.0) {
      EXPECT_EQ(used, 40) << "thickness " << thickness;
    }
  }
}

// The six axis-extreme points all on the plane x + y + z = 0 (their tetrahedra are flat), and
// the one point off it inside the bounding box: the initial simplex must come from the greedy
// fallback, which finds it.
TEST(QuickhullSmall3D, AxisExtremesOnOnePlaneUseTheGreedySimplex) {
  std::vector<P<3>> pts;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      P<3> p = P<3>::Constant(-0.5 * sign);
      p[axis] = sign;
      pts.push_back(p);
    }
  pts.push_back(P<3>(0.1, 0.1, 0.1));
  pts.push_back(P<3>(-0.05, 0.1, -0.05));  // on the plane, inside
  EXPECT_TRUE(expect_small_hull_matches_general(pts, "extremes on a plane"));
  ConvexHull<3> hull;
  ASSERT_EQ(hull.build(pts, oracle::hull_eps<3>(pts)), HullStatus::ok);
  EXPECT_EQ(hull.facet_count(), 10);  // a pyramid over the hexagon: 6 sides, 4 base triangles
  EXPECT_EQ(hull.merged_facet_count(), 7);
}

TEST(QuickhullSmall3D, NotUsedBeyond64PointsOrForDegenerateInput) {
  std::mt19937_64 rng(66);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<P<3>> pts(65);
  for (auto& p : pts) p = P<3>(g(rng), g(rng), g(rng));
  EXPECT_FALSE(expect_small_hull_matches_general(pts, "65 points"));
  pts.resize(64);
  EXPECT_TRUE(expect_small_hull_matches_general(pts, "64 points"));
  EXPECT_FALSE(expect_small_hull_matches_general(std::vector<P<3>>(10, P<3>(1, 2, 3)),
                                                 "one point ten times"));
  EXPECT_FALSE(expect_small_hull_matches_general(
      {P<3>(0, 0, 0), P<3>(1, 1, 1), P<3>(2, 2, 2), P<3>(3, 3, 3), P<3>(4, 4, 4)}, "collinear"));
}

}  // namespace
}  // namespace gwsweep
