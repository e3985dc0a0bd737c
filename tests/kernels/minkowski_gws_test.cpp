// The L-infinity metrics (kernels/minkowski_gws) against closed forms and two independent oracles:
// the Minkowski sum enumerated point by point and hulled by Qhull, and the L-infinity LP solved by
// GLPK's exact simplex; the relations with the L1 metrics; degenerate grasps; no allocation.

#include "kernels/minkowski_gws.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "kernels/contact_models.hpp"
#include "kernels/grasp_quality.hpp"
#include "kernels/tolerances.hpp"
#include "testing/oracles/allocation_counter.hpp"
#include "testing/oracles/minkowski_oracle.hpp"
#include "testing/oracles/qhull_oracle.hpp"
#include "testing/oracles/random_grasps.hpp"

namespace gwsweep {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kQwRelTol = 1e-7;
constexpr double kQwWellConditioned = 1e4;  // larger Q_w means a ray grazing the cone
constexpr double kEpsRelTol = 1e-8;         // q_eps, relative to the sum's scale

const ContactModel kPcwf8{ContactModelKind::pcwf, 8, 0.0, SfcSampling::parametric};
const ContactModel kPcwf4{ContactModelKind::pcwf, 4, 0.0, SfcSampling::parametric};
const ContactModel kFrictionless{ContactModelKind::frictionless, 8, 0.0, SfcSampling::parametric};
const ContactModel kSfc{ContactModelKind::sfc, 8, 5.0, SfcSampling::parametric};

Space space_of(SpaceKind kind) {
  Space s;
  s.kind = kind;
  return s;
}

// examples/grasps/tripod_sphere.csv, equator_tripod: three fingers 120 degrees apart on the equator
// of a sphere of radius 40 mm, torque about the centre, rho = 40 mm.
std::vector<Contact> equator_tripod(double mu) {
  std::vector<Contact> c;
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * M_PI * k / 3.0;
    const Vec3 out(std::cos(a), std::sin(a), 0.0);
    c.push_back({40.0 * out, -out, mu});
  }
  return c;
}

struct Evaluated {
  QualityResult r;
  std::vector<double> q_w;
};

Evaluated linf(const std::vector<Wrench>& wrenches, const ContactModel& model,
               const std::vector<Wrench>& disturbances, const Space& space, LinfWorkspace& ws) {
  Evaluated e{{}, std::vector<double>(disturbances.size())};
  e.r =
      evaluate_quality_linf(wrenches, wrenches_per_contact(model), disturbances, space, ws, e.q_w);
  return e;
}

Evaluated l1(const std::vector<Wrench>& wrenches, const std::vector<Wrench>& disturbances,
             const Space& space) {
  QualityWorkspace ws;
  Evaluated e{{}, std::vector<double>(disturbances.size())};
  e.r = evaluate_quality(wrenches, disturbances, space, ws, e.q_w);
  return e;
}

// The closed form of the issue: a vertical weight W on the equatorial tripod. Each finger's
// friction lifts at most mu times its normal force, so any resisting forces have sum f_i >= W/mu
// (the L1 value, reached) and max f_i >= W/(3 mu); equal normal forces W/(3 mu) balance (the
// horizontal normals at 120 degrees cancel, and so do their torques), so L-inf = L1 / 3 exactly.
// In general L-inf >= L1 / k, with equality exactly when some L1-optimal force distribution has
// equal normal forces. The 50 N*mm twist about z is the same: tangential forces mu f at 40 mm.
TEST(LinfClosedForm, EquatorTripodUnderAWeightIsOneThirdOfL1) {
  const TorqueFrame frame{Vec3::Zero(), 40.0};
  const double mu = 0.5;
  const auto wrenches = oracle::grasp_wrenches(equator_tripod(mu), kPcwf8, frame);
  const std::vector<Wrench> disturbances = {
      to_wrench(Vec3(0, 0, -1.962), Vec3::Zero(), frame),  // a 200 g weight
      to_wrench(Vec3::Zero(), Vec3(0, 0, 50.0), frame)};   // a 50 N*mm twist
  for (SpaceKind kind : {SpaceKind::full6d, SpaceKind::slice}) {
    LinfWorkspace ws;
    const Evaluated ours = linf(wrenches, kPcwf8, disturbances, space_of(kind), ws);
    const Evaluated ref = l1(wrenches, disturbances, space_of(kind));
    EXPECT_NEAR(ref.q_w[0], 1.962 / mu, 1e-12);
    EXPECT_NEAR(ours.q_w[0], 1.962 / (3 * mu), 1e-12);
    EXPECT_NEAR(ours.q_w[0], ref.q_w[0] / 3, 1e-12);
    EXPECT_NEAR(ours.q_w[1], 50.0 / (40.0 * mu) / 3, 1e-12);
    EXPECT_TRUE(ours.r.force_closure);
  }
}

// Where the equal split is impossible L-inf is not L1 / 3: pushing the object along the first
// finger's normal, the other two fingers' normals point against it (-1/2) by more than their
// friction can make up (mu sqrt(3)/2 < 1/2 at mu = 0.5), so the first finger does it all alone:
// L-inf = L1 = the force.
TEST(LinfClosedForm, APushOnlyOneFingerCanResistGetsNoShare) {
  const TorqueFrame frame{Vec3::Zero(), 40.0};
  const auto contacts = equator_tripod(0.5);
  const auto wrenches = oracle::grasp_wrenches(contacts, kPcwf8, frame);
  const std::vector<Wrench> disturbances = {
      to_wrench(-2.0 * contacts[0].normal, Vec3::Zero(), frame)};
  LinfWorkspace ws;
  const Evaluated ours = linf(wrenches, kPcwf8, disturbances, Space{}, ws);
  const Evaluated ref = l1(wrenches, disturbances, Space{});
  EXPECT_NEAR(ref.q_w[0], 2.0, 1e-12);
  EXPECT_NEAR(ours.q_w[0], 2.0, 1e-12);
}

// Frictionless contacts on the six faces of a cube (normals +-x, +-y, +-z at the face centres):
// in the force coordinates each pair is a segment [-1, 1] along its axis, so the sum is the cube
// [-1, 1]^3 when all six are used and Q_w of a unit force along an axis is 1 (L1: also 1). The
// 6-D set is flat (no torques), so this is the projection onto the forces.
TEST(LinfClosedForm, FrictionlessCubeFacesSumToACube) {
  std::vector<Contact> contacts;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      Vec3 n = Vec3::Zero();
      n[axis] = sign;
      contacts.push_back({-10.0 * n, n, 0.0});
    }
  const TorqueFrame frame{Vec3::Zero(), 10.0};
  const auto wrenches = oracle::grasp_wrenches(contacts, kFrictionless, frame);
  Space forces;
  forces.kind = SpaceKind::projection;
  forces.free = {kFx, kFy, kFz};
  Wrench corner = Wrench::Zero();
  corner.head<3>() = Vec3(1, 1, 1);
  const std::vector<Wrench> d = {-Wrench::Unit(0), corner};
  LinfWorkspace ws;
  const Evaluated ours = linf(wrenches, kFrictionless, d, forces, ws);
  EXPECT_TRUE(ours.r.force_closure);
  EXPECT_NEAR(ours.r.q_eps, 1.0, 1e-12);  // the inscribed ball of the cube
  EXPECT_NEAR(ours.q_w[0], 1.0, 1e-12);
  EXPECT_NEAR(ours.q_w[1], 1.0, 1e-12);  // a corner: each axis pair pushes with 1
  const Evaluated ref = l1(wrenches, d, forces);
  EXPECT_NEAR(ref.q_w[1], 3.0, 1e-12);  // L1: the three forces add up
}

// Disturbances: minus a positive mix of all the wrenches (resistible), weights at random points
// of the sphere, a pure torque and a random wrench.
std::vector<Wrench> random_disturbances(std::mt19937_64& rng, const TorqueFrame& frame,
                                        double radius, const std::vector<Wrench>& wrenches) {
  std::uniform_real_distribution<double> weight(0.1, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Wrench> d;
  Wrench inside = Wrench::Zero();
  for (const Wrench& w : wrenches) inside += weight(rng) / wrenches.size() * w;
  d.push_back(-inside);
  for (int k = 0; k < 2; ++k) {
    const Vec3 at = radius * oracle::random_unit_vector(rng);
    const Vec3 f(0, 0, -0.981 * (1 + k));
    d.push_back(to_wrench(f, (at - frame.reference).cross(f), frame));
  }
  d.push_back(to_wrench(Vec3::Zero(), radius * Vec3(g(rng), g(rng), g(rng)), frame));
  Wrench w;
  for (int c = 0; c < 6; ++c) w[c] = g(rng);
  d.push_back(w);
  d.push_back(Wrench::Zero());
  return d;
}

// Q_eps of the slice from Qhull's 6-D facets: the nearest of the renormalised half-spaces.
double slice_q_eps(const oracle::QhullResult& q, const Space& space) {
  std::array<int, 3> fixed{};
  for (int c = 0, j = 0; c < 6; ++c)
    if (std::find(space.free.begin(), space.free.end(), c) == space.free.end()) fixed[j++] = c;
  double m = kInf;
  for (std::size_t f = 0; f < q.offsets.size(); ++f) {
    double len = 0;
    for (int c : space.free) len += q.normals[f][c] * q.normals[f][c];
    len = std::sqrt(len);
    if (len < tol::kSliceNormal) continue;
    double d = q.offsets[f];
    for (int j = 0; j < 3; ++j) d += q.normals[f][fixed[j]] * space.fixed_values[j];
    m = std::min(m, -d / len);
  }
  return m;
}

struct Case {
  const char* name;
  ContactModel model;
  int min_contacts, max_contacts;
  SpaceKind space;
  int grasps;
  bool qhull;  // the enumerated sum is small enough for Qhull
};

struct Tally {
  int qhull_eps = 0, qhull_q_w = 0, lp_q_w = 0, force_closure = 0, not_full = 0;
};

void run_case(const Case& c, unsigned seed, Tally& tally) {
  SCOPED_TRACE(c.name);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mu_dist(0.2, 1.0);
  std::uniform_int_distribution<int> contacts_dist(c.min_contacts, c.max_contacts);
  const double radius = 40.0;
  const TorqueFrame frame{Vec3(0, 0, -10.0), radius + 10.0};
  const Space space = space_of(c.space);
  const bool projected = c.space == SpaceKind::projection;
  const std::vector<int> coords = projected ? std::vector<int>(space.free.begin(), space.free.end())
                                            : std::vector<int>{0, 1, 2, 3, 4, 5};
  const int per = wrenches_per_contact(c.model);
  LinfWorkspace ws;
  for (int g = 0; g < c.grasps; ++g) {
    const int n = contacts_dist(rng);
    auto contacts = n == 3 && g % 2 == 0
                        ? oracle::random_tripod(rng, radius, mu_dist(rng))
                        : oracle::random_sphere_grasp(rng, n, radius, mu_dist(rng));
    // Frictionless normals through the sphere's centre have parallel torques (a set of dimension
    // 5 at most): tilt them, so that 6 or more contacts can be full-dimensional.
    if (c.model.kind == ContactModelKind::frictionless)
      for (Contact& ct : contacts)
        ct.normal = (ct.normal + 0.6 * oracle::random_unit_vector(rng)).normalized();
    const auto wrenches = oracle::grasp_wrenches(contacts, c.model, frame);
    const auto disturbances = random_disturbances(rng, frame, radius, wrenches);
    const Evaluated ours = linf(wrenches, c.model, disturbances, space, ws);
    const Evaluated ref = l1(wrenches, disturbances, space);
    const auto points = oracle::to_dynamic(wrenches, coords);
    double scale = 0;
    for (std::size_t i = 0; i < points.size(); i += per) {
      double largest = 0;
      for (int j = 0; j < per; ++j) largest = std::max(largest, points[i + j].norm());
      scale += largest;
    }
    const double eps = tol::kRelative * scale;

    // L1 GWS inside the L-inf GWS inside k times the L1 GWS.
    // S holds the origin, so its dimension is that of the wrenches' linear span, which may exceed
    // their affine span's (the L1 hull's): 6 frictionless wrenches span 6-D linearly, 5 affinely.
    if (ref.r.full_dimensional) {
      EXPECT_TRUE(ours.r.full_dimensional) << "grasp " << g;
    }
    if (ours.r.full_dimensional) {
      EXPECT_GE(ours.r.q_eps, ref.r.q_eps - eps) << "grasp " << g;
      EXPECT_LE(ours.r.q_eps, n * ref.r.q_eps + eps) << "grasp " << g;
      if (ref.r.force_closure) {
        EXPECT_TRUE(ours.r.force_closure) << "grasp " << g;
      }
    } else {
      ++tally.not_full;
      EXPECT_FALSE(ours.r.force_closure);
      EXPECT_EQ(ours.r.q_eps, 0.0);
    }
    tally.force_closure += ours.r.force_closure;

    if (c.qhull && ours.r.full_dimensional) {
      const auto sum = oracle::minkowski_sum_points(points, per);
      const oracle::QhullResult q = oracle::qhull_hull(sum, "Qt");
      EXPECT_TRUE(q.ok) << "grasp " << g << ": " << q.error;
      if (q.ok) {
        const double expected =
            std::max(0.0, c.space == SpaceKind::slice ? slice_q_eps(q, space)
                                                      : oracle::qhull_q_eps_signed(q));
        EXPECT_NEAR(ours.r.q_eps, expected, kEpsRelTol * scale) << "grasp " << g;
        ++tally.qhull_eps;
        for (std::size_t k = 0; k < disturbances.size(); ++k) {
          Eigen::VectorXd w(coords.size());
          for (std::size_t j = 0; j < coords.size(); ++j) w[j] = disturbances[k][coords[j]];
          const double expected_q_w = oracle::qhull_q_w(q, w, eps);
          if (std::isinf(expected_q_w) || expected_q_w > kQwWellConditioned) continue;
          EXPECT_NEAR(ours.q_w[k], expected_q_w, kQwRelTol * std::max(1.0, expected_q_w))
              << "grasp " << g << " disturbance " << k;
          ++tally.qhull_q_w;
        }
      }
    }

    for (std::size_t k = 0; k < disturbances.size(); ++k) {
      Eigen::VectorXd w(coords.size());
      for (std::size_t j = 0; j < coords.size(); ++j) w[j] = disturbances[k][coords[j]];
      const oracle::LpResult lp = oracle::lp_q_w_linf(points, per, w);
      const double v = ours.q_w[k];
      ++tally.lp_q_w;
      if (std::isinf(lp.value) || std::isinf(v)) {
        EXPECT_TRUE(std::isinf(lp.value) == std::isinf(v) ||
                    (std::isfinite(lp.value) && lp.value > kQwWellConditioned))
            << "grasp " << g << " disturbance " << k << " ours " << v << " lp " << lp.value;
      } else {
        EXPECT_NEAR(v, lp.value, kQwRelTol * std::max(1.0, lp.value))
            << "grasp " << g << " disturbance " << k;
      }
      // Q_w^inf <= Q_w^1 <= k Q_w^inf (L1 in 6-D for the slice too: Q_w is the 6-D value).
      const double one = ref.q_w[k];
      if (std::isfinite(one) && std::isfinite(v) && one < kQwWellConditioned) {
        EXPECT_LE(v, one * (1 + kQwRelTol)) << "grasp " << g << " disturbance " << k;
        EXPECT_LE(one, n * v * (1 + kQwRelTol)) << "grasp " << g << " disturbance " << k;
      }
    }
  }
}

Tally run_cases(std::initializer_list<Case> cases, unsigned seed) {
  Tally tally;
  for (const Case& c : cases) {
    const auto start = std::chrono::steady_clock::now();
    run_case(c, seed++, tally);
    std::printf("%-24s %6.2f s\n", c.name,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::printf(
      "compared: %d q_eps and %d Q_w with Qhull, %d Q_w with the LP; %d in force closure, %d "
      "not full-dimensional\n",
      tally.qhull_eps, tally.qhull_q_w, tally.lp_q_w, tally.force_closure, tally.not_full);
  return tally;
}

// One test per group, so that ctest runs them side by side (Qhull on a 6-D sum of 729 points
// takes about a second).
TEST(LinfOracles, RandomPcwf4GraspsOfTwoToSixContacts) {
  const Tally t = run_cases({{"pcwf4 6d 2-4", kPcwf4, 2, 4, SpaceKind::full6d, 20, true},
                             {"pcwf4 6d 5-6 (LP)", kPcwf4, 5, 6, SpaceKind::full6d, 20, false}},
                            1600);
  EXPECT_GT(t.qhull_eps, 8);
  EXPECT_GT(t.qhull_q_w, 30);
  EXPECT_GT(t.force_closure, 20);
  EXPECT_GT(t.not_full, 2);  // the two-contact grasps
}

TEST(LinfOracles, RandomPcwf8TripodsIn6d) {
  const Tally t = run_cases({{"pcwf8 6d tripods", kPcwf8, 3, 3, SpaceKind::full6d, 8, true}}, 1610);
  EXPECT_EQ(t.qhull_eps, 8);
  EXPECT_GT(t.qhull_q_w, 20);
  EXPECT_GT(t.force_closure, 0);
}

TEST(LinfOracles, RandomPcwf8TripodsInTheSlice) {
  const Tally t =
      run_cases({{"pcwf8 slice tripods", kPcwf8, 3, 3, SpaceKind::slice, 8, true}}, 1620);
  EXPECT_EQ(t.qhull_eps, 8);
  EXPECT_GT(t.qhull_q_w, 20);
}

TEST(LinfOracles, RandomProjectionsAndFrictionlessGrasps) {
  const Tally t =
      run_cases({{"pcwf8 projection 3-4", kPcwf8, 3, 4, SpaceKind::projection, 30, true},
                 {"sfc projection tripods", kSfc, 3, 3, SpaceKind::projection, 10, true},
                 {"frictionless 6d 3-8", kFrictionless, 3, 8, SpaceKind::full6d, 40, true}},
                1630);
  EXPECT_GT(t.qhull_eps, 50);
  EXPECT_GT(t.qhull_q_w, 150);
  EXPECT_GT(t.force_closure, 30);
  EXPECT_GT(t.not_full, 5);  // frictionless grasps of fewer than 6 contacts
}

TEST(LinfOracles, RandomSfcGrasps) {
  const Tally t = run_cases({{"sfc 6d tripods (LP)", kSfc, 3, 3, SpaceKind::full6d, 20, false},
                             {"sfc 6d pairs", kSfc, 2, 2, SpaceKind::full6d, 4, true}},
                            1640);
  EXPECT_GT(t.qhull_eps, 2);
  EXPECT_GT(t.lp_q_w, 100);
  EXPECT_GT(t.force_closure, 10);
}

// An sfc tripod's sum has 21^3 = 9261 candidate points: Qhull takes many seconds, so one grasp.
TEST(LinfOracles, AnSfcTripodMatchesQhullOnTheEnumeratedSum) {
  const Tally t = run_cases({{"sfc 6d tripod", kSfc, 3, 3, SpaceKind::full6d, 1, true}}, 1700);
  EXPECT_EQ(t.qhull_eps, 1);
  EXPECT_GT(t.qhull_q_w, 2);
}

// Two point contacts: no 6-D set (no torque about the line through them), yet they hold a weight
// between them; mu = 0 is the frictionless model; no contacts; non-finite input.
TEST(LinfDegenerate, TwoContactsZeroFrictionAndEmptyGrasps) {
  const TorqueFrame frame{Vec3::Zero(), 40.0};
  // Antipodal pair along x, squeezing: a force along -x... resisted by the finger at +x.
  const std::vector<Contact> pair = {{Vec3(40, 0, 0), Vec3(-1, 0, 0), 0.5},
                                     {Vec3(-40, 0, 0), Vec3(1, 0, 0), 0.5}};
  const auto wrenches = oracle::grasp_wrenches(pair, kPcwf8, frame);
  const std::vector<Wrench> d = {to_wrench(Vec3(0, 0, -1.0), Vec3::Zero(), frame),
                                 to_wrench(Vec3(2.0, 0, 0), Vec3::Zero(), frame),
                                 to_wrench(Vec3::Zero(), Vec3(1.0, 0, 0), frame), Wrench::Zero()};
  LinfWorkspace ws;
  const Evaluated ours = linf(wrenches, kPcwf8, d, Space{}, ws);
  EXPECT_EQ(ours.r.status, QualityStatus::not_full_dimensional);
  EXPECT_EQ(ours.r.affine_dim, 5);
  EXPECT_FALSE(ours.r.force_closure);
  EXPECT_EQ(ours.r.q_eps, 0.0);
  EXPECT_NEAR(ours.q_w[0], 1.0 / (2 * 0.5), 1e-12);  // both fingers lift 0.5 per unit force
  EXPECT_NEAR(ours.q_w[1], 2.0, 1e-12);              // the finger at +x alone pushes along -x
  EXPECT_EQ(ours.q_w[2], kInf);                      // no torque about the x axis
  EXPECT_EQ(ours.q_w[3], 0.0);
  for (std::size_t k = 0; k < d.size(); ++k) {
    const auto lp = oracle::lp_q_w_linf(oracle::to_dynamic(wrenches), 8, d[k]);
    if (std::isinf(lp.value))
      EXPECT_EQ(ours.q_w[k], kInf);
    else
      EXPECT_NEAR(ours.q_w[k], lp.value, 1e-9);
  }

  // mu = 0: the friction edges coincide with the normal, the same set as frictionless.
  std::mt19937_64 rng(5);
  const auto grasp = oracle::random_sphere_grasp(rng, 7, 40, 0.0);
  const auto edges = oracle::grasp_wrenches(grasp, kPcwf8, frame);
  const auto normals = oracle::grasp_wrenches(grasp, kFrictionless, frame);
  const auto dist = random_disturbances(rng, frame, 40, normals);
  const Evaluated a = linf(edges, kPcwf8, dist, Space{}, ws);
  const Evaluated b = linf(normals, kFrictionless, dist, Space{}, ws);
  EXPECT_EQ(a.r.full_dimensional, b.r.full_dimensional);
  EXPECT_NEAR(a.r.q_eps, b.r.q_eps, 1e-12);
  for (std::size_t k = 0; k < dist.size(); ++k) {
    if (std::isinf(b.q_w[k]))
      EXPECT_EQ(a.q_w[k], kInf);
    else
      EXPECT_NEAR(a.q_w[k], b.q_w[k], 1e-9 * std::max(1.0, b.q_w[k]));
  }

  // No contacts: only the zero disturbance is resisted.
  const Evaluated none = linf({}, kPcwf8, d, Space{}, ws);
  EXPECT_EQ(none.r.status, QualityStatus::no_wrenches);
  EXPECT_EQ(none.q_w[0], kInf);
  EXPECT_EQ(none.q_w[3], 0.0);

  // A NaN wrench: nothing certified, no NaN out.
  auto bad = wrenches;
  bad[3][2] = std::numeric_limits<double>::quiet_NaN();
  const Evaluated nan = linf(bad, kPcwf8, d, Space{}, ws);
  EXPECT_EQ(nan.r.status, QualityStatus::non_finite_input);
  EXPECT_FALSE(nan.r.force_closure);
  for (double v : nan.q_w) EXPECT_FALSE(std::isnan(v));
}

// Frictionless contacts on a sphere push through its centre, the torque reference: p x n = 0, so
// the set spans the forces only (dimension 3). A weight is held; a twist is not.
TEST(LinfDegenerate, RadialFrictionlessContactsSpanOnlyTheForces) {
  std::mt19937_64 rng(8);
  const TorqueFrame frame{Vec3::Zero(), 40.0};
  const auto grasp = oracle::random_sphere_grasp(rng, 6, 40, 0.0);
  const auto wrenches = oracle::grasp_wrenches(grasp, kFrictionless, frame);
  Wrench held = Wrench::Zero();  // minus a positive mix of the wrenches: resistible
  for (std::size_t i = 0; i < wrenches.size(); ++i) held -= (1.0 + i) * wrenches[i];
  const std::vector<Wrench> d = {held, to_wrench(Vec3::Zero(), Vec3(0, 0, 1), frame)};
  LinfWorkspace ws;
  const Evaluated ours = linf(wrenches, kFrictionless, d, Space{}, ws);
  EXPECT_EQ(ours.r.affine_dim, 3);
  EXPECT_FALSE(ours.r.force_closure);
  EXPECT_EQ(ours.q_w[1], kInf);
  const auto lp = oracle::lp_q_w_linf(oracle::to_dynamic(wrenches), 1, d[0]);
  ASSERT_TRUE(std::isfinite(lp.value));
  EXPECT_NEAR(ours.q_w[0], lp.value, 1e-9 * std::max(1.0, lp.value));
}

// The expansion stays small: a pcwf-8 tripod's sum has 729 candidate points, of which the metrics
// need only a few dozen (the whole point of not enumerating).
TEST(LinfExpansion, ATripodNeedsFewSupportPoints) {
  std::mt19937_64 rng(3);
  const TorqueFrame frame{Vec3(0, 0, -10), 50};
  LinfWorkspace ws;
  int most = 0;
  for (int g = 0; g < 20; ++g) {
    const auto wrenches =
        oracle::grasp_wrenches(oracle::random_tripod(rng, 40, 0.5), kPcwf8, frame);
    const auto d = random_disturbances(rng, frame, 40, wrenches);
    linf(wrenches, kPcwf8, d, Space{}, ws);
    EXPECT_GT(ws.last_points(), 7);  // at least a 6-D simplex and the origin
    most = std::max(most, ws.last_points());
  }
  EXPECT_LT(most, 729);
  std::printf("largest inner polytope over 20 pcwf-8 tripods: %d of 729 points\n", most);
}

// The inner polytope's hull grows by one quickhull step per support point, never rebuilt: the
// facets its build creates stay within a small multiple of the facets it ends with (about 2.3
// on these grasps; a rebuild per round created the final hull's facets once per round, 9 to 16
// rounds on average for such grasps, results/linf-benchmarks.md). Counted, not timed.
TEST(LinfExpansion, TheHullIsGrownNotRebuilt) {
  std::mt19937_64 rng(4);
  const TorqueFrame frame{Vec3(0, 0, -10), 50};
  LinfWorkspace ws;
  long created = 0, final_facets = 0;
  for (int g = 0; g < 20; ++g) {
    const auto wrenches =
        oracle::grasp_wrenches(oracle::random_tripod(rng, 40, 0.5), kPcwf8, frame);
    const auto d = random_disturbances(rng, frame, 40, wrenches);
    linf(wrenches, kPcwf8, d, Space{}, ws);
    ASSERT_GT(ws.last_hull_facets(), 0);
    EXPECT_GE(ws.last_facets_created(), ws.last_hull_facets());
    EXPECT_GE(ws.last_queries(), ws.last_rounds());  // every insertion answered a query
    created += ws.last_facets_created();
    final_facets += ws.last_hull_facets();
  }
  EXPECT_LT(created, 4 * final_facets);
}

// Q_w comes from the certified LP (kernels/ray_exit_lp.hpp) for almost every ray; the hull answers
// only those the LP leaves undecided. The oracle tests above then hold the LP's answers to Qhull
// and GLPK; were the LP to decline most rays, they would test the hull instead, so this fails.
TEST(LinfExpansion, TheLpAnswersAlmostEveryRay) {
  std::mt19937_64 rng(6);
  const TorqueFrame frame{Vec3(0, 0, -10), 50};
  LinfWorkspace ws;
  long by_lp = 0, by_hull = 0;
  for (int g = 0; g < 20; ++g) {
    const auto wrenches = oracle::grasp_wrenches(
        g % 2 ? oracle::random_tripod(rng, 40, 0.5) : oracle::random_sphere_grasp(rng, 4, 40, 0.5),
        kPcwf8, frame);
    const auto d = random_disturbances(rng, frame, 40, wrenches);
    linf(wrenches, kPcwf8, d, Space{}, ws);
    by_lp += ws.last_rays_by_lp();
    by_hull += ws.last_rays_by_hull();
  }
  std::printf("rays answered by the LP: %ld, by the hull: %ld\n", by_lp, by_hull);
  EXPECT_GT(by_lp, 80);
  EXPECT_LE(by_hull * 20, by_lp);
}

TEST(LinfNoAllocation, SteadyStateEvaluationDoesNotAllocate) {
  std::mt19937_64 rng(21);
  const TorqueFrame frame{Vec3(0, 0, -10), 50};
  std::vector<std::vector<Wrench>> grasps;
  for (int g = 0; g < 10; ++g)
    grasps.push_back(oracle::grasp_wrenches(oracle::random_tripod(rng, 40, 0.5), kPcwf8, frame));
  const auto one = oracle::random_sphere_grasp(rng, 1, 40, 0.5);
  grasps.push_back(oracle::grasp_wrenches(std::vector<Contact>(3, one[0]), kPcwf8, frame));
  // Other sizes, so that the rays' LP (kernels/ray_exit_lp.hpp) meets bases of 8 to 10 rows and
  // the span's coordinates (two contacts: a 5-D sum) after the largest grasp has been seen.
  for (int contacts : {4, 2})
    grasps.push_back(
        oracle::grasp_wrenches(oracle::random_sphere_grasp(rng, contacts, 40, 0.5), kPcwf8, frame));
  const std::vector<Wrench> disturbances = {Wrench::Unit(2), -Wrench::Unit(2), Wrench::Unit(3),
                                            Wrench::Zero()};
  std::vector<double> q_w(disturbances.size());
  for (SpaceKind kind : {SpaceKind::full6d, SpaceKind::slice, SpaceKind::projection}) {
    LinfWorkspace ws;
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& w : grasps)
        evaluate_quality_linf(w, 8, disturbances, space_of(kind), ws, q_w);
    const long before = test::heap_allocations();
    EXPECT_GT(before, 0);
    int closures = 0;
    for (const auto& w : grasps)
      closures += evaluate_quality_linf(w, 8, disturbances, space_of(kind), ws, q_w).force_closure;
    EXPECT_EQ(test::heap_allocations() - before, 0) << "space " << static_cast<int>(kind);
    EXPECT_GT(closures, 0);
  }
}

}  // namespace
}  // namespace gwsweep
