// ConvexHull::build_by_support: a body's hull grown from its support function, one quickhull step
// per support point, refining only the metrics' targets. Held against a whole rebuild of the same
// points (the incremental steps and the targets they track give what rebuilding from scratch
// gives), against the body itself (the targets verified: no point of the body beyond them), on
// Minkowski sums of grasp wrench sets, point clouds past 64 points (where the exact ridge keys
// switch to hashed ones), 3-D, and degenerate input.

#include "kernels/quickhull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "kernels/contact_models.hpp"
#include "kernels/hull_metrics.hpp"
#include "kernels/tolerances.hpp"
#include "testing/oracles/random_grasps.hpp"

namespace gwsweep {
namespace {

template <int D>
using P = Eigen::Matrix<double, D, 1>;

constexpr double kInf = std::numeric_limits<double>::infinity();
// The incremental and the rebuilt hull come from different insertion orders: the same facets up
// to triangulation, planes equal to rounding.
constexpr double kRoundingTol = 1e-9;

// The convex hull of a point cloud and the origin, through its support function (a Minkowski sum
// with one summand), or the sum of several such sets (`per` points each, one choice or none per
// set): the L-infinity GWS's shape, computed here independently of the kernel.
template <int D>
class CloudSum final : public SupportOracle<D> {
 public:
  CloudSum(std::vector<P<D>> points, int per) : points_(std::move(points)), per_(per) {}
  double support(const P<D>& u, P<D>& out) override {
    ++queries;
    double h = 0.0;
    out.setZero();
    for (std::size_t i = 0; i < points_.size(); i += per_) {
      double best = 0.0;
      int arg = -1;
      for (int j = 0; j < per_; ++j) {
        const double v = u.dot(points_[i + j]);
        if (v > best) {
          best = v;
          arg = j;
        }
      }
      if (arg >= 0) {
        h += best;
        out += points_[i + arg];
      }
    }
    return h;
  }
  int queries = 0;

 private:
  std::vector<P<D>> points_;
  int per_;
};

// The origin and the support points in +-e_c: a full-dimensional start for a body around the
// origin.
template <int D>
std::vector<P<D>> seed(SupportOracle<D>& body) {
  std::vector<P<D>> pts = {P<D>::Zero()};
  P<D> p;
  for (int c = 0; c < D; ++c)
    for (double sign : {1.0, -1.0}) {
      body.support(sign * P<D>::Unit(c), p);
      pts.push_back(p);
    }
  return pts;
}

template <int D>
std::vector<P<D>> unit_rays(std::mt19937_64& rng, int n) {
  std::normal_distribution<double> g;
  std::vector<P<D>> rays(n);
  for (auto& r : rays) {
    for (int c = 0; c < D; ++c) r[c] = g(rng);
    r.normalize();
  }
  return rays;
}

template <int D>
P<D> facet_normal(const ConvexHull<D>& hull, int f) {
  P<D> a;
  for (int c = 0; c < D; ++c) a[c] = hull.normal(c)[f];
  return a;
}

// Builds by support, then checks: every point found is inside the hull (within eps); the hull is
// the whole hull of those points (a rebuild from scratch gives the same nearest depth and ray
// exits, read over all its facets); the targets are verified (the body reaches no farther than
// eps beyond the nearest facet and each ray's exit facet). Returns the number of points found.
template <int D>
int check_against_rebuild(CloudSum<D>& body, std::vector<P<D>> points,
                          const std::vector<P<D>>& rays, double eps) {
  ConvexHull<D> hull;
  EXPECT_EQ(hull.build_by_support(points, eps, rays, body, 4096), HullStatus::ok);
  if (hull.status() != HullStatus::ok) return 0;
  EXPECT_EQ(hull.support_insertions() + 2 * D + 1, static_cast<int>(points.size()));
  EXPECT_GE(hull.support_queries(), hull.support_insertions());

  const int nf = hull.facet_count();
  EXPECT_GT(nf, D) << "a hull has at least D + 1 facets";
  double worst = -kInf;
  for (int f = 0; f < nf; ++f)
    for (const P<D>& x : points)
      worst = std::max(worst, facet_normal(hull, f).dot(x) + hull.offsets()[f]);
  EXPECT_LE(worst, eps * (1 + kRoundingTol)) << "a found point is outside the hull";

  ConvexHull<D> rebuilt;
  EXPECT_EQ(rebuilt.build(points, eps), HullStatus::ok);
  const double scale = eps / tol::kRelative;
  EXPECT_NEAR(hull.nearest_depth(), nearest_depth(rebuilt), kRoundingTol * scale);
  EXPECT_NEAR(hull.nearest_depth(), nearest_depth(hull), kRoundingTol * scale);
  P<D> p;
  // The nearest facet is verified: h in its normal is at most depth + eps.
  int nearest = 0;
  for (int f = 1; f < nf; ++f) nearest = hull.offsets()[f] > hull.offsets()[nearest] ? f : nearest;
  EXPECT_LE(body.support(facet_normal(hull, nearest), p), hull.nearest_depth() + eps * 1.001);
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const double t = hull.support_ray_exit(static_cast<int>(k));
    EXPECT_NEAR(t, ray_exit_distance(rebuilt, rays[k], eps), kRoundingTol * scale) << "ray " << k;
    // The exit facet is verified: some facet the ray leaves through (several tie at t = 0 when
    // the origin is on the boundary) has the body within eps of its half-space.
    double best = kInf;
    for (int f = 0; f < nf; ++f) {
      const double s = facet_normal(hull, f).dot(rays[k]);
      if (s > tol::kParallel) best = std::min(best, -hull.offsets()[f] / s);
    }
    EXPECT_NEAR(best, t, kRoundingTol * scale);
    bool verified = false;
    for (int f = 0; f < nf; ++f) {
      const double s = facet_normal(hull, f).dot(rays[k]);
      if (s > tol::kParallel && std::abs(-hull.offsets()[f] / s - best) <= kRoundingTol * scale)
        verified |= body.support(facet_normal(hull, f), p) <= -hull.offsets()[f] + eps * 1.001;
    }
    EXPECT_TRUE(verified) << "ray " << k << "'s exit facet";
  }
  return static_cast<int>(points.size());
}

template <int D>
double eps_of(const std::vector<P<D>>& wrenches, int per) {
  double scale = 0.0;
  for (std::size_t i = 0; i < wrenches.size(); i += per) {
    double largest = 0.0;
    for (int j = 0; j < per; ++j) largest = std::max(largest, wrenches[i + j].norm());
    scale += largest;
  }
  return tol::kRelative * std::max(scale, tol::kMinScale);
}

TEST(SupportBuild, MinkowskiSumsOfRandomGraspsMatchARebuild) {
  std::mt19937_64 rng(16);
  const TorqueFrame frame{Vec3(0, 0, -10), 50};
  const ContactModel pcwf8{ContactModelKind::pcwf, 8, 0.0, SfcSampling::parametric};
  const ContactModel sfc{ContactModelKind::sfc, 8, 5.0, SfcSampling::parametric};
  int grasps = 0;
  for (int g = 0; g < 30; ++g) {
    const ContactModel& model = g % 3 == 2 ? sfc : pcwf8;
    const int contacts = g % 3 == 1 ? 4 : 3;
    const auto c = contacts == 3 ? oracle::random_tripod(rng, 40, 0.5)
                                 : oracle::random_sphere_grasp(rng, contacts, 40, 0.5);
    const auto w = oracle::grasp_wrenches(c, model, frame);
    const int per = wrenches_per_contact(model);
    CloudSum<6> body(std::vector<P<6>>(w.begin(), w.end()), per);
    check_against_rebuild<6>(body, seed<6>(body), unit_rays<6>(rng, 4),
                             eps_of<6>(std::vector<P<6>>(w.begin(), w.end()), per));
    ++grasps;
  }
  EXPECT_EQ(grasps, 30);
}

// Points on a sphere around the origin, with many rays: the build needs more than 64 points, so
// the ridge keys switch from exact bits to hashes in mid-build (append_support_point), and the
// hull must stay the rebuild's.
template <int D>
void check_cloud_past_64_points(std::uint64_t seed_value, int n_points, int n_rays) {
  std::mt19937_64 rng(seed_value);
  std::vector<P<D>> cloud = unit_rays<D>(rng, n_points);
  CloudSum<D> body(cloud, n_points);  // one summand: the cloud's hull with the origin
  const int found =
      check_against_rebuild<D>(body, seed<D>(body), unit_rays<D>(rng, n_rays), tol::kRelative);
  EXPECT_GT(found, 64) << "the case must cross the exact-key limit";
}

TEST(SupportBuild, PastSixtyFourPointsIn6d) { check_cloud_past_64_points<6>(7, 400, 60); }
TEST(SupportBuild, PastSixtyFourPointsIn4d) { check_cloud_past_64_points<4>(8, 400, 120); }
TEST(SupportBuild, ThreeDimensionsWithoutSmallHull) { check_cloud_past_64_points<3>(9, 300, 200); }

TEST(SupportBuild, ForcedLinkingPathsGiveTheSameHull) {
  // Each cone-linking path (HullLinking) under the incremental steps, on one 6-D sum.
  std::mt19937_64 rng(5);
  const TorqueFrame frame{Vec3(0, 0, -10), 50};
  const ContactModel pcwf8{ContactModelKind::pcwf, 8, 0.0, SfcSampling::parametric};
  const auto w = oracle::grasp_wrenches(oracle::random_tripod(rng, 40, 0.5), pcwf8, frame);
  const std::vector<P<6>> pts(w.begin(), w.end());
  const auto rays = unit_rays<6>(rng, 4);
  double reference = kInf;
  for (HullLinking linking :
       {HullLinking::automatic, HullLinking::keys, HullLinking::hashed_codes, HullLinking::walks}) {
    CloudSum<6> body(pts, 8);
    std::vector<P<6>> points = seed<6>(body);
    ConvexHull<6> hull;
    HullTestAccess::set_linking(hull, linking);
    ASSERT_EQ(hull.build_by_support(points, eps_of<6>(pts, 8), rays, body, 4096), HullStatus::ok);
    if (reference == kInf) reference = hull.nearest_depth();
    EXPECT_NEAR(hull.nearest_depth(), reference, 1e-9 * 120) << static_cast<int>(linking);
  }
}

// The positive unit cube [0, 1]^D: the origin is a vertex, so the nearest depth is 0, a ray into
// the cube leaves where its largest coordinate reaches 1, and a ray out of it leaves at once.
class UnitCube final : public SupportOracle<6> {
 public:
  double support(const P<6>& u, P<6>& out) override {
    double h = 0.0;
    for (int c = 0; c < 6; ++c) {
      out[c] = u[c] > 0.0 ? 1.0 : 0.0;
      h += std::max(0.0, u[c]);
    }
    return h;
  }
};

TEST(SupportBuild, OriginOnTheBoundaryOfACube) {
  UnitCube cube;
  std::vector<P<6>> points = {P<6>::Zero()};
  for (int c = 0; c < 6; ++c) points.push_back(P<6>::Unit(c));
  std::vector<P<6>> rays = {P<6>::Ones().normalized(), P<6>::Unit(0), -P<6>::Unit(1), P<6>::Zero()};
  rays[1] = (P<6>::Unit(0) * 2 + P<6>::Unit(3)).normalized();
  ConvexHull<6> hull;
  ASSERT_EQ(hull.build_by_support(points, 1e-9, rays, cube, 4096), HullStatus::ok);
  EXPECT_NEAR(hull.nearest_depth(), 0.0, 1e-12);
  EXPECT_NEAR(hull.support_ray_exit(0), std::sqrt(6.0), 1e-9);        // to the far corner
  EXPECT_NEAR(hull.support_ray_exit(1), std::sqrt(5.0) / 2.0, 1e-9);  // x0 reaches 1 first
  EXPECT_NEAR(hull.support_ray_exit(2), 0.0, 1e-9);                   // out through x1 = 0
  EXPECT_EQ(hull.support_ray_exit(3), kInf);                          // a zero ray: no target
}

TEST(SupportBuild, DegenerateStartsAreReportedNotBuilt) {
  UnitCube cube;
  const std::vector<P<6>> rays = {P<6>::Unit(0)};
  ConvexHull<6> hull;
  std::vector<P<6>> none;
  EXPECT_EQ(hull.build_by_support(none, 1e-9, rays, cube, 4096), HullStatus::empty);
  std::vector<P<6>> flat = {P<6>::Zero(), P<6>::Unit(0), P<6>::Unit(1)};
  EXPECT_EQ(hull.build_by_support(flat, 1e-9, rays, cube, 4096), HullStatus::not_full_dimensional);
  // The cube needs its far corners: a bound of 7 points stops the build before them.
  std::vector<P<6>> start = {P<6>::Zero()};
  for (int c = 0; c < 6; ++c) start.push_back(P<6>::Unit(c));
  const std::vector<P<6>> diagonal = {P<6>::Ones().normalized()};
  EXPECT_EQ(hull.build_by_support(start, 1e-9, diagonal, cube, 7), HullStatus::too_many_points);
  EXPECT_EQ(start.size(), 7u);
}

}  // namespace
}  // namespace gwsweep
