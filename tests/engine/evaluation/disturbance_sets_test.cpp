// Disturbance sets (docs/semantics.md section 11): the reduction of the members' Q_w, the k-of-n
// combinations of weights, and the two claims the metrics rest on, each against an independent
// check in both norms: (1) over a polytope the worst Q_w is at a vertex (a dense sampling of its
// interior and faces never exceeds the vertices' maximum and comes close to it); (2) the largest
// s with s * (-set) inside the GWS is 1 / max vertex Q_w (bisection on s with membership tests
// against Qhull's hull of the wrenches, or of their enumerated Minkowski sum for L-infinity).

#include "engine/evaluation/disturbance_sets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "engine/evaluation/mass_disturbances.hpp"
#include "engine/formats/disturbance_set_toml.hpp"
#include "engine/formats/object_loader.hpp"
#include "testing/oracles/allocation_counter.hpp"
#include "testing/oracles/minkowski_oracle.hpp"
#include "testing/oracles/qhull_oracle.hpp"
#include "testing/oracles/random_grasps.hpp"

namespace gwsweep {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(SetMetrics, ReduceTheMembersQw) {
  const std::vector<double> all = {1.0, 4.0, 2.0};
  const SetMetrics a = set_metrics(all);
  EXPECT_EQ(a.q_w_worst, 4.0);
  EXPECT_EQ(a.resisted_fraction, 1.0);
  EXPECT_EQ(a.tws_scale, 0.25);
  const std::vector<double> one_not = {1.0, kInf, 2.0, 3.0};
  const SetMetrics b = set_metrics(one_not);
  EXPECT_EQ(b.q_w_worst, kInf);
  EXPECT_EQ(b.resisted_fraction, 0.75);
  EXPECT_EQ(b.tws_scale, 0.0);
  const std::vector<double> zero = {0.0, 0.0};
  const SetMetrics c = set_metrics(zero);
  EXPECT_EQ(c.q_w_worst, 0.0);
  EXPECT_EQ(c.tws_scale, kInf);
}

TEST(DisturbanceSet, CombinationsAreEveryChoiceOfSitesInOrder) {
  const ObjectSpec object = load_object_spec(std::string(GWSWEEP_SOURCE_DIR) +
                                             "/examples/objects/reference_apparatus.toml");
  DisturbanceSetSpec spec;
  spec.name = "two";
  spec.kind = DisturbanceSetKind::combinations;
  for (int i = 0; i < 10; ++i) {
    const std::string name = "bin" + std::to_string(i);
    const auto site = std::find_if(object.sites.begin(), object.sites.end(),
                                   [&](const NamedSite& s) { return s.name == name; });
    ASSERT_NE(site, object.sites.end()) << name;
    spec.sites.push_back(*site);
  }
  spec.count = 2;
  spec.mass_g = 100;
  const DisturbanceSet set = make_disturbance_set(spec, object);
  ASSERT_EQ(set.members.size(), 45u);  // the paper's 45 ways to put 2 weights in 10 bins
  // Member 0 is bins 0 and 1, member 9 bins 1 and 2, the last bins 8 and 9.
  const auto expected = [&](int i, int j) {
    const Vec3 f = weight_force(100, object.gravity);
    const Vec3& c = object.torque_frame.reference;
    const Vec3 force = 2 * f;  // Vec3, not an Eigen expression over the local f
    const Vec3 torque =
        (spec.sites[i].position - c).cross(f) + (spec.sites[j].position - c).cross(f);
    return std::pair<Vec3, Vec3>{force, torque};
  };
  for (const auto& [member, i, j] : {std::tuple{0, 0, 1}, {9, 1, 2}, {44, 8, 9}}) {
    const auto [force, torque] = expected(i, j);
    EXPECT_TRUE(set.members[member].force.isApprox(force, 1e-14)) << member;
    EXPECT_TRUE((set.members[member].torque - torque).norm() < 1e-12 * (1 + torque.norm()))
        << member << ": " << set.members[member].torque.transpose() << " vs " << torque.transpose();
  }
  EXPECT_EQ(set.members[44].name, "two/44");
  EXPECT_EQ(capped_combinations(10, 2), 45u);
  EXPECT_EQ(capped_combinations(64, 32), kMaxDisturbanceSetMembers + 1);
  EXPECT_EQ(capped_combinations(4096, 1), 4096u);
}

// A four-finger grasp in force closure (pcwf, 4 edges, so that the Minkowski sum has only 5^4
// candidate points for Qhull) and a tripod that cannot lift: at latitude 30 degrees on the
// sphere, atan(0.5) < 30 degrees.
std::vector<Contact> four_fingers() {
  std::vector<Contact> c;
  const Vec3 at[4] = {{40, 0, 5}, {-20, 34.6, -8}, {-20, -34.6, 3}, {0, 0, -40}};
  for (const Vec3& p : at) c.push_back({p, -p.normalized(), 0.6});
  return c;
}

std::vector<Contact> lat30_tripod() {
  std::vector<Contact> c;
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * M_PI * k / 3, lat = M_PI / 6;
    const Vec3 out(std::cos(lat) * std::cos(a), std::cos(lat) * std::sin(a), std::sin(lat));
    c.push_back({40 * out, -out, 0.5});
  }
  return c;
}

GraspEvalOptions options_for(GwsNorm norm) {
  GraspEvalOptions o;
  o.model = ContactModel{ContactModelKind::pcwf, 4, 0.0, SfcSampling::parametric};
  o.frame.torque_scale = 40;
  o.norm = norm;
  return o;
}

// A box of wrenches: the weight of up to 300 g with torques about x and y of up to 30 N*mm,
// off-centre so that its vertices differ. Its 8 vertices, and a point of it from coordinates t
// in [0, 1]^3.
Disturbance box_point(double a, double b, double c) {
  return {"", Vec3(0.2, 0, -(1.0 + 2.0 * a)), Vec3(-10 + 40 * b, -20 + 30 * c, 3)};
}

std::vector<Disturbance> box_vertices() {
  std::vector<Disturbance> v;
  for (int i = 0; i < 8; ++i) v.push_back(box_point(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  return v;
}

std::vector<double> q_w_of(const std::vector<Contact>& grasp, GwsNorm norm,
                           const std::vector<Disturbance>& disturbances) {
  GraspEvaluator evaluator(options_for(norm), disturbances);
  std::vector<double> q_w(disturbances.size());
  evaluator.evaluate(grasp, q_w);
  return q_w;
}

class SetClaims : public ::testing::TestWithParam<GwsNorm> {};

TEST_P(SetClaims, WorstQwOfAPolytopeIsAtAVertex) {
  const GwsNorm norm = GetParam();
  const SetMetrics vertices = set_metrics(q_w_of(four_fingers(), norm, box_vertices()));
  ASSERT_TRUE(std::isfinite(vertices.q_w_worst));
  ASSERT_GT(vertices.q_w_worst, 0.0);
  // Dense samples: uniform in the interior, and an 11 x 11 grid strictly inside each of the six
  // faces (never a vertex itself, so coming close is a real test).
  std::vector<Disturbance> samples;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 400; ++i) samples.push_back(box_point(u(rng), u(rng), u(rng)));
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {0.0, 1.0})
      for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j) {
          const double s = 0.005 + 0.099 * i, t = 0.005 + 0.099 * j;
          const double c[3] = {axis == 0 ? side : s, axis == 1 ? side : (axis == 0 ? s : t),
                               axis == 2 ? side : t};
          samples.push_back(box_point(c[0], c[1], c[2]));
        }
  const std::vector<double> q = q_w_of(four_fingers(), norm, samples);
  double largest = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_LE(q[i], vertices.q_w_worst * (1 + 1e-9)) << "sample " << i;
    largest = std::max(largest, q[i]);
  }
  EXPECT_GE(largest, vertices.q_w_worst * (1 - 0.02));
}

// Qhull's facets of the GWS (the hull of the wrenches for L1, of their enumerated Minkowski sum
// for L-infinity), and membership of a wrench with a tolerance relative to the hull's size.
struct HullOracle {
  oracle::QhullResult hull;
  double scale = 1.0;
  bool contains(const Eigen::VectorXd& x) const {
    for (std::size_t f = 0; f < hull.normals.size(); ++f)
      if (hull.normals[f].dot(x) + hull.offsets[f] > 1e-10 * scale) return false;
    return true;
  }
};

HullOracle gws_hull(const std::vector<Contact>& grasp, GwsNorm norm) {
  const GraspEvalOptions o = options_for(norm);
  const auto points = oracle::to_dynamic(oracle::grasp_wrenches(grasp, o.model, o.frame));
  HullOracle h;
  h.hull = norm == GwsNorm::l1
               ? oracle::qhull_hull(points, "Qt")
               : oracle::qhull_hull(
                     oracle::minkowski_sum_points(points, wrenches_per_contact(o.model)), "Qt");
  EXPECT_TRUE(h.hull.ok) << h.hull.error;
  for (const Eigen::VectorXd& p : points) h.scale = std::max(h.scale, p.norm());
  return h;
}

// The largest s with s * (-v) in the hull for every vertex v, by bisection on membership: 0 when
// none is inside at s = 1e-9 of the set's own size.
double bisected_tws_scale(const HullOracle& h, const std::vector<Disturbance>& vertices,
                          const TorqueFrame& frame) {
  std::vector<Eigen::VectorXd> minus;
  for (const Disturbance& d : vertices)
    minus.push_back(
        -oracle::to_dynamic(std::vector<Wrench>{to_wrench(d.force, d.torque, frame)})[0]);
  const auto inside = [&](double s) {
    return std::all_of(minus.begin(), minus.end(),
                       [&](const Eigen::VectorXd& w) { return h.contains(s * w); });
  };
  if (!inside(1e-9)) return 0.0;
  double lo = 1e-9, hi = 1.0;
  while (inside(hi)) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (inside(mid) ? lo : hi) = mid;
  }
  return lo;
}

TEST_P(SetClaims, TwsScaleIsTheBisectedLargestScaleInsideQhullsHull) {
  const GwsNorm norm = GetParam();
  const TorqueFrame frame = options_for(norm).frame;
  const std::vector<Disturbance> box = box_vertices();
  const SetMetrics m = set_metrics(q_w_of(four_fingers(), norm, box));
  const double bisected = bisected_tws_scale(gws_hull(four_fingers(), norm), box, frame);
  ASSERT_GT(bisected, 0.0);
  EXPECT_NEAR(m.tws_scale, bisected, 1e-6 * bisected);
  // Not in force closure, and the weight cannot be lifted: nothing of the set is resisted at
  // any scale, in either check.
  const SetMetrics none = set_metrics(q_w_of(lat30_tripod(), norm, box));
  EXPECT_EQ(none.tws_scale, 0.0);
  EXPECT_EQ(none.q_w_worst, kInf);
  EXPECT_EQ(none.resisted_fraction, 0.0);
  EXPECT_EQ(bisected_tws_scale(gws_hull(lat30_tripod(), norm), box, frame), 0.0);
}

TEST_P(SetClaims, EvaluatingSetsAllocatesNothingAfterWarmUp) {
  std::vector<Disturbance> disturbances = {box_point(0.5, 0.5, 0.5)};
  const std::vector<DisturbanceSet> sets = {{"box", DisturbanceSetKind::polytope, box_vertices()}};
  const SetLayout layout = append_set_members(disturbances, sets);
  ASSERT_EQ(layout.first, (std::vector<std::size_t>{1, 9}));
  GraspEvaluator evaluator(options_for(GetParam()), disturbances);
  std::vector<double> q_w(disturbances.size());
  std::vector<SetMetrics> metrics(sets.size());
  const std::vector<Contact> grasp = four_fingers();
  evaluator.evaluate(grasp, q_w);
  reduce_sets(layout, q_w, metrics);
  const long before = test::heap_allocations();
  for (int i = 0; i < 5; ++i) {
    evaluator.evaluate(grasp, q_w);
    reduce_sets(layout, q_w, metrics);
  }
  EXPECT_EQ(test::heap_allocations(), before);
  EXPECT_EQ(metrics[0].q_w_worst, *std::max_element(q_w.begin() + 1, q_w.end()));
}

INSTANTIATE_TEST_SUITE_P(Norms, SetClaims, ::testing::Values(GwsNorm::l1, GwsNorm::linf),
                         [](const auto& info) {
                           return std::string(info.param == GwsNorm::l1 ? "l1" : "linf");
                         });

}  // namespace
}  // namespace gwsweep
