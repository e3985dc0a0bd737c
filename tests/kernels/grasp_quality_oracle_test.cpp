// Property tests on thousands of random grasps: our hull against Qhull (facet counts, q_eps),
// our ray-cast Q_w against the LP definition solved by GLPK, every wrench inside the hull.

#include "kernels/grasp_quality.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "kernels/quickhull.hpp"
#include "kernels/tolerances.hpp"
#include "testing/oracles/lp_oracle.hpp"
#include "testing/oracles/qhull_oracle.hpp"
#include "testing/oracles/random_grasps.hpp"

namespace gwsweep {
namespace {

// Agreement with the oracles. Offsets: both hulls are exact to ~1e-9 of the input scale.
// Q_w: relative, where the LP is well conditioned (finite, moderate values).
constexpr double kOffsetTol = 1e-8;
constexpr double kQwRelTol = 1e-7;
constexpr double kQwWellConditioned = 1e4;  // larger Q_w means a ray grazing the cone
// The metrics with and without the facet count come from hulls built in different orders (the
// whole hull, or only the facets the metrics need): the same facets, planes that differ by rounding
// (a rotated plane may be off by up to 1e-3 of the hull tolerance before it is recomputed).
constexpr double kRoundingTol = 1e-9;

struct Case {
  const char* name;
  ContactModel model;
  int min_contacts, max_contacts;
  Space space;
  int grasps;
};

Space projection_space() {
  Space s;
  s.kind = SpaceKind::projection;
  return s;
}
Space slice_space() {
  Space s;
  s.kind = SpaceKind::slice;
  return s;
}

// Disturbances: weights at random points of the object (the reference setting), a pure torque
// and a random wrench, so rays point both inside and outside the cones.
std::vector<Wrench> random_disturbances(std::mt19937_64& rng, const TorqueFrame& frame,
                                        double radius, const std::vector<Wrench>& wrenches) {
  std::vector<Wrench> d;
  // Two disturbances the grasp can surely resist: minus a positive mix of all its wrenches (inside
  // the cone) and of three of them (often on a face of the cone: a boundary case).
  std::uniform_int_distribution<std::size_t> pick(0, wrenches.size() - 1);
  std::uniform_real_distribution<double> weight(0.1, 1.0);
  Wrench inside = Wrench::Zero(), on_face = Wrench::Zero();
  for (const Wrench& w : wrenches) inside += weight(rng) / wrenches.size() * w;
  for (int k = 0; k < 3; ++k) on_face += weight(rng) * wrenches[pick(rng)];
  d.push_back(-inside);
  d.push_back(-on_face);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 2; ++k) {
    const Vec3 at = radius * oracle::random_unit_vector(rng);
    const Vec3 f(0, 0, -0.981 * (1 + k));
    d.push_back(to_wrench(f, (at - frame.reference).cross(f), frame));
  }
  d.push_back(to_wrench(Vec3::Zero(), radius * Vec3(g(rng), g(rng), g(rng)), frame));
  Wrench w;
  for (int c = 0; c < 6; ++c) w[c] = g(rng);
  d.push_back(w);
  return d;
}

// The slice's half-spaces from Qhull's 6-D facets (docs/semantics.md 3, fixed coordinates at 0): rows
// [a_free / |a_free|, d / |a_free|].
std::vector<Eigen::VectorXd> slice_halfspaces(const oracle::QhullResult& q, const Space& space) {
  std::vector<Eigen::VectorXd> out;
  for (std::size_t f = 0; f < q.offsets.size(); ++f) {
    Eigen::VectorXd h(4);
    for (int j = 0; j < 3; ++j) h[j] = q.normals[f][space.free[j]];
    const double len = h.head<3>().norm();
    if (len < tol::kSliceNormal) continue;
    h.head<3>() /= len;
    h[3] = q.offsets[f] / len;
    out.push_back(h);
  }
  return out;
}

// The slice's signed epsilon from Qhull's 6-D facets.
double slice_q_eps_signed(const oracle::QhullResult& q, const Space& space) {
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < q.offsets.size(); ++f) {
    double len = 0;
    for (int c : space.free) len += q.normals[f][c] * q.normals[f][c];
    len = std::sqrt(len);
    if (len < tol::kSliceNormal) continue;
    m = std::min(m, -q.offsets[f] / len);
  }
  return m;
}

// The LP value to compare the kernel's Q_w with. GLPK's floating-point simplex is unreliable on
// these degenerate LPs (see lp_oracle.hpp) and its exact simplex is slow, so: accept the
// floating-point answer where it agrees with the kernel, and settle every disagreement with the
// exact simplex.
oracle::LpResult reference_q_w(const std::vector<Eigen::VectorXd>& points, const Eigen::VectorXd& w,
                               double ours) {
  const oracle::LpResult rounded = oracle::lp_q_w(points, w, false);
  const bool agree = std::isinf(rounded.value) ? std::isinf(ours)
                                               : std::abs(ours - rounded.value) <=
                                                     kQwRelTol * std::max(1.0, rounded.value);
  return agree ? rounded : oracle::lp_q_w(points, w, true);
}

void run_case(const Case& c, unsigned seed) {
  SCOPED_TRACE(c.name);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mu_dist(0.2, 1.0);
  std::uniform_int_distribution<int> contacts_dist(c.min_contacts, c.max_contacts);
  const double radius = 40.0;
  const TorqueFrame frame{Vec3(0, 0, -10.0), radius + 10.0};
  const bool projected = c.space.kind == SpaceKind::projection;
  const std::vector<int> coords = projected
                                      ? std::vector<int>(c.space.free.begin(), c.space.free.end())
                                      : std::vector<int>{0, 1, 2, 3, 4, 5};
  QualityWorkspace ws, ws_uncounted;
  int compared_facets = 0, compared_q_w = 0, force_closure = 0, not_full = 0;
  for (int g = 0; g < c.grasps; ++g) {
    const int n = contacts_dist(rng);
    const auto contacts = n == 3 && g % 2 == 0
                              ? oracle::random_tripod(rng, radius, mu_dist(rng))
                              : oracle::random_sphere_grasp(rng, n, radius, mu_dist(rng));
    const auto wrenches = oracle::grasp_wrenches(contacts, c.model, frame);
    const auto disturbances = random_disturbances(rng, frame, radius, wrenches);
    std::vector<double> q_w(disturbances.size());
    const QualityResult r = evaluate_quality(wrenches, disturbances, c.space, ws, q_w);

    // Without the facet count only the facets the metrics need are built (build_targeted):
    // the same status, the same metrics to rounding, and n_facets says "not counted". Both
    // results are then held against the oracles.
    std::vector<double> q_w_uncounted(disturbances.size());
    const QualityResult u = evaluate_quality(wrenches, disturbances, c.space, ws_uncounted,
                                             q_w_uncounted, QualityOptions{.count_facets = false});
    EXPECT_EQ(u.status, r.status) << c.name << " grasp " << g;
    EXPECT_EQ(u.force_closure, r.force_closure) << c.name << " grasp " << g;
    EXPECT_NEAR(u.q_eps_signed, r.q_eps_signed, kRoundingTol) << c.name << " grasp " << g;
    EXPECT_EQ(u.n_facets, r.full_dimensional ? -1 : 0) << c.name << " grasp " << g;
    for (std::size_t k = 0; k < q_w.size(); ++k) {
      // A large Q_w is a ray nearly grazing its exit facet, where the same rounding of a plane
      // moves Q_w relatively more (about in proportion to Q_w).
      const double rel = kRoundingTol * std::max(1.0, q_w[k] / 100);
      if (std::isinf(q_w[k]))
        EXPECT_EQ(q_w_uncounted[k], q_w[k]) << c.name << " grasp " << g;
      else
        EXPECT_NEAR(q_w_uncounted[k], q_w[k], rel * std::max(1.0, q_w[k]))
            << c.name << " grasp " << g;
    }

    const auto points = oracle::to_dynamic(wrenches, coords);
    const oracle::QhullResult q = oracle::qhull_hull(points, "");
    if (!r.full_dimensional) {
      ++not_full;
      EXPECT_FALSE(r.force_closure);
      EXPECT_EQ(r.q_eps, 0.0);
    } else if (q.ok) {
      const double expected = c.space.kind == SpaceKind::slice ? slice_q_eps_signed(q, c.space)
                                                               : oracle::qhull_q_eps_signed(q);
      EXPECT_NEAR(r.q_eps_signed, expected, kOffsetTol) << "grasp " << g;
      EXPECT_NEAR(u.q_eps_signed, expected, kOffsetTol) << "uncounted, grasp " << g;
      if (c.space.kind != SpaceKind::slice) {
        EXPECT_EQ(r.n_facets, q.n_facets) << "grasp " << g;
        ++compared_facets;
      } else if (r.force_closure) {
        // The slice's facets: Qhull's half-space intersection of the renormalised 6-D facets.
        EXPECT_EQ(r.n_facets, oracle::qhull_halfspace_facets(slice_halfspaces(q, c.space)))
            << "grasp " << g;
        ++compared_facets;
      }
    }
    force_closure += r.force_closure;

    for (std::size_t k = 0; k < disturbances.size(); ++k) {
      Eigen::VectorXd w(coords.size());
      for (std::size_t j = 0; j < coords.size(); ++j) w[j] = disturbances[k][coords[j]];
      const oracle::LpResult lp = reference_q_w(points, w, q_w[k]);
      for (const double ours : {q_w[k], q_w_uncounted[k]}) {
        if (std::isinf(lp.value) || std::isinf(ours)) {
          // Both must agree that the disturbance cannot be resisted, except for rays grazing the cone.
          EXPECT_TRUE(std::isinf(lp.value) == std::isinf(ours) ||
                      (std::isfinite(lp.value) && lp.value > kQwWellConditioned))
              << "grasp " << g << " disturbance " << k << " ours " << ours << " lp " << lp.value
              << " glpk status " << lp.glpk_status;
          ++compared_q_w;
          continue;
        }
        if (lp.value > kQwWellConditioned) continue;
        EXPECT_NEAR(ours, lp.value, kQwRelTol * std::max(1.0, lp.value))
            << "grasp " << g << " disturbance " << k;
        ++compared_q_w;
      }
    }
    if (::testing::Test::HasFailure()) return;
  }
  // The cases must exercise what they claim to.
  EXPECT_GT(compared_q_w, 6 * c.grasps);
  if (c.max_contacts >= 3 && c.model.kind != ContactModelKind::frictionless) {
    EXPECT_GT(compared_facets, c.grasps / 2);
    EXPECT_GT(force_closure, 0);
  }
  std::printf(
      "%s: %d grasps, %d facet counts and %d Q_w compared, %d force closure, %d not "
      "full-dimensional\n",
      c.name, c.grasps, compared_facets, compared_q_w, force_closure, not_full);
}

const ContactModel kPcwf4{ContactModelKind::pcwf, 4, 0.0, SfcSampling::parametric};
const ContactModel kPcwf8{ContactModelKind::pcwf, 8, 0.0, SfcSampling::parametric};
const ContactModel kPcwf16{ContactModelKind::pcwf, 16, 0.0, SfcSampling::parametric};
const ContactModel kSfc{ContactModelKind::sfc, 8, 5.0, SfcSampling::parametric};
const ContactModel kSfcGraspit{ContactModelKind::sfc, 8, 5.0, SfcSampling::graspit};
const ContactModel kFrictionless{ContactModelKind::frictionless, 1, 0.0, SfcSampling::parametric};

TEST(GraspQualityOracle, Pcwf8In6DAgainstQhullAndLp) {
  run_case({"pcwf8-6d", kPcwf8, 3, 5, Space{}, 600}, 11);
}
TEST(GraspQualityOracle, Pcwf4In6D) { run_case({"pcwf4-6d", kPcwf4, 2, 5, Space{}, 400}, 12); }
TEST(GraspQualityOracle, Pcwf16In6D) { run_case({"pcwf16-6d", kPcwf16, 3, 4, Space{}, 150}, 13); }
TEST(GraspQualityOracle, SoftFingersIn6D) { run_case({"sfc-6d", kSfc, 3, 3, Space{}, 100}, 14); }
TEST(GraspQualityOracle, SoftFingersGraspitSamplingIn6D) {
  run_case({"sfc-graspit-6d", kSfcGraspit, 2, 3, Space{}, 60}, 15);
}
TEST(GraspQualityOracle, FrictionlessIn6D) {
  run_case({"frictionless-6d", kFrictionless, 4, 12, Space{}, 200}, 16);
}
TEST(GraspQualityOracle, Pcwf8Projection) {
  run_case({"pcwf8-projection", kPcwf8, 2, 5, projection_space(), 1500}, 17);
}
TEST(GraspQualityOracle, Pcwf8Slice) {
  run_case({"pcwf8-slice", kPcwf8, 3, 4, slice_space(), 300}, 18);
}
// Small 6-D hulls, whose slices' dual hulls have at most 64 points (SmallHull3's size), and the
// 3-D projection of soft-finger sets (48 to 60 wrenches, also SmallHull3's).
TEST(GraspQualityOracle, Pcwf4Slice) {
  run_case({"pcwf4-slice", kPcwf4, 3, 4, slice_space(), 300}, 20);
}
TEST(GraspQualityOracle, SoftFingersProjection) {
  run_case({"sfc-projection", kSfc, 3, 3, projection_space(), 400}, 21);
}
TEST(GraspQualityOracle, TwoContactsAndMuZero) {
  run_case({"pcwf8-2contacts", kPcwf8, 2, 2, Space{}, 300}, 19);
}

}  // namespace
}  // namespace gwsweep
