// The GWS scene against the kernel and Qhull: the faces drawn are the hull's, the exit points
// lie on it where Q_w says, and the grasp that cannot hold the weight has none.
#include "viz/gws_scene.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "engine/formats/grasp_csv.hpp"
#include "testing/oracles/qhull_oracle.hpp"

namespace gwsweep::viz {
namespace {

constexpr double kTol = 1e-9;

std::vector<Contact> bundled_grasp(const std::string& id) {
  const auto path = std::filesystem::path(GWSWEEP_SOURCE_DIR) / "examples/grasps/tripod_sphere.csv";
  for (GraspRecord& g : read_grasps_csv(path, 0.5))
    if (g.id == id) return g.contacts;
  throw std::runtime_error("no grasp " + id);
}

GraspEvalOptions options_for(SpaceKind kind) {
  GraspEvalOptions o;
  o.frame.torque_scale = 40.0;
  o.space.kind = kind;  // free fz, tx, ty; a slice at fx = fy = tz = 0
  return o;
}

// A 200 g weight and a 10 g one (Q_w 3.924 N and 0.196 N for the equatorial tripod).
const std::vector<Disturbance> kWeights = {{"200g", Vec3(0, 0, -1.962), Vec3::Zero()},
                                           {"10g", Vec3(0, 0, -0.0981), Vec3::Zero()}};

// The largest signed distance of p from the scene's face planes (<= 0 inside).
double outside_by(const GwsScene& s, const Vec3& p) {
  double worst = -std::numeric_limits<double>::infinity();
  for (const GwsFace& f : s.faces) worst = std::max(worst, f.normal.dot(p) + f.offset);
  return worst;
}

std::vector<Wrench> wrenches_of(const std::vector<Contact>& contacts, const GraspEvalOptions& o) {
  std::vector<Wrench> w(contacts.size() * wrenches_per_contact(o.model));
  for (std::size_t i = 0; i < contacts.size(); ++i)
    contact_wrenches(contacts[i], o.model, o.frame,
                     std::span<Wrench>(w).subspan(i * wrenches_per_contact(o.model),
                                                  wrenches_per_contact(o.model)));
  return w;
}

void expect_metrics_are_the_evaluators(const GwsScene& s, const std::vector<Contact>& contacts,
                                       const GraspEvalOptions& o) {
  GraspEvaluator evaluator(o, kWeights);
  std::vector<double> q_w(kWeights.size());
  const QualityResult r = evaluator.evaluate(contacts, q_w);
  EXPECT_EQ(s.quality.force_closure, r.force_closure);
  EXPECT_EQ(s.quality.q_eps, r.q_eps);
  EXPECT_EQ(s.quality.n_facets, r.n_facets);
  for (std::size_t k = 0; k < q_w.size(); ++k) EXPECT_EQ(s.disturbances[k].q_w, q_w[k]);
}

// Every face is convex, counter-clockwise seen from outside, and its corners are on its plane;
// every vertex is inside every face's half-space.
void expect_well_formed(const GwsScene& s) {
  for (const GwsFace& f : s.faces) {
    ASSERT_GE(f.loop.size(), 3u);
    for (std::size_t i = 0; i < f.loop.size(); ++i) {
      const Vec3& a = s.vertices[f.loop[i]];
      const Vec3& b = s.vertices[f.loop[(i + 1) % f.loop.size()]];
      const Vec3& c = s.vertices[f.loop[(i + 2) % f.loop.size()]];
      EXPECT_NEAR(f.normal.dot(a) + f.offset, 0.0, kTol);
      EXPECT_GT((b - a).cross(c - b).dot(f.normal), -kTol) << "not counter-clockwise";
    }
  }
  for (const Vec3& v : s.vertices) EXPECT_LE(outside_by(s, v), kTol);
}

TEST(GwsScene, EquatorialTripodSliceHoldsTheWeightWithTheExitOnTheHull) {
  const auto contacts = bundled_grasp("equator_tripod");
  const GraspEvalOptions o = options_for(SpaceKind::slice);
  const GwsScene s = make_gws_scene("equator_tripod", contacts, o, kWeights);
  expect_metrics_are_the_evaluators(s, contacts, o);
  expect_well_formed(s);
  ASSERT_TRUE(s.quality.force_closure);
  EXPECT_GT(s.quality.q_eps, 0.0);
  // The faces are the slice's facets: as many as the kernel counts, and as Qhull's half-space
  // intersection keeps of the 6-D hull's facets cut to the slice.
  EXPECT_EQ(static_cast<int>(s.faces.size()), s.quality.n_facets);
  std::vector<Eigen::VectorXd> halfspaces;
  const auto hull = oracle::qhull_hull(
      [&] {
        std::vector<Eigen::VectorXd> pts;
        for (const Wrench& w : wrenches_of(contacts, o)) pts.push_back(w);
        return pts;
      }(),
      "Qt");
  ASSERT_TRUE(hull.ok) << hull.error;
  for (std::size_t f = 0; f < hull.normals.size(); ++f) {
    const Eigen::VectorXd& a = hull.normals[f];
    const Vec3 free(a[kFz], a[kTx], a[kTy]);
    if (free.norm() < 1e-9) continue;
    Eigen::VectorXd h(4);
    h << free, hull.offsets[f];
    halfspaces.push_back(h);
  }
  EXPECT_EQ(oracle::qhull_halfspace_facets(halfspaces), static_cast<int>(s.faces.size()));
  // Every Qhull half-space holds every drawn vertex, and each vertex is on three of them.
  for (const Vec3& v : s.vertices) {
    int on = 0;
    for (const Eigen::VectorXd& h : halfspaces) {
      const double d = h.head<3>().dot(v) + h[3];
      EXPECT_LE(d, 1e-7);
      if (std::abs(d) <= 1e-7) ++on;
    }
    EXPECT_GE(on, 3);
  }
  // The 200 g weight: resisted with Q_w = 1.962 / mu; the ray leaves the hull at -w / Q_w, at
  // distance |w| / Q_w from the origin, on a face; -w itself is outside (Q_w > 1).
  const GwsDisturbance& heavy = s.disturbances[0];
  EXPECT_NEAR(heavy.q_w, 3.924, 1e-9);
  ASSERT_TRUE(heavy.exit.has_value());
  EXPECT_NEAR(heavy.exit->norm(), 1.962 / heavy.q_w, 1e-12);
  EXPECT_NEAR(heavy.exit->normalized().dot(heavy.balancing.normalized()), 1.0, 1e-12);
  EXPECT_NEAR(outside_by(s, *heavy.exit), 0.0, 1e-9);
  EXPECT_FALSE(heavy.inside);
  EXPECT_GT(outside_by(s, heavy.balancing), 0.1);
  // The 10 g weight: Q_w < 1, so -w is inside the hull.
  const GwsDisturbance& light = s.disturbances[1];
  EXPECT_LT(light.q_w, 1.0);
  EXPECT_TRUE(light.inside);
  EXPECT_LT(outside_by(s, light.balancing), 0.0);
  ASSERT_TRUE(light.exit.has_value());
  EXPECT_NEAR(outside_by(s, *light.exit), 0.0, 1e-9);
  EXPECT_FALSE(light.off_slice);
}

TEST(GwsScene, ProjectionFacesAreTheKernelsHullAsQhullBuildsIt) {
  const auto contacts = bundled_grasp("equator_tripod");
  const GraspEvalOptions o = options_for(SpaceKind::projection);
  const GwsScene s = make_gws_scene("equator_tripod", contacts, o, kWeights);
  expect_metrics_are_the_evaluators(s, contacts, o);
  expect_well_formed(s);
  std::vector<Eigen::VectorXd> projected;
  for (const Wrench& w : wrenches_of(contacts, o))
    projected.push_back(Eigen::Vector3d(w[kFz], w[kTx], w[kTy]));
  const auto hull = oracle::qhull_hull(projected, "");  // Qhull's merged facets
  ASSERT_TRUE(hull.ok) << hull.error;
  EXPECT_EQ(static_cast<int>(s.faces.size()), hull.n_facets);
  EXPECT_EQ(static_cast<int>(s.faces.size()), s.quality.n_facets);
  // Each drawn vertex is one of the projected wrenches, exactly, and on three Qhull facets.
  for (const Vec3& v : s.vertices) {
    EXPECT_TRUE(std::any_of(projected.begin(), projected.end(),
                            [&](const Eigen::VectorXd& p) { return Vec3(p) == v; }));
    int on = 0;
    for (std::size_t f = 0; f < hull.normals.size(); ++f) {
      const double d = hull.normals[f].dot(Eigen::VectorXd(v)) + hull.offsets[f];
      EXPECT_LE(d, 1e-9);
      if (std::abs(d) <= 1e-9) ++on;
    }
    EXPECT_GE(on, 3);
  }
  // And every wrench is inside the drawn hull.
  for (const auto& p : projected) EXPECT_LE(outside_by(s, Vec3(p)), kTol);
  ASSERT_TRUE(s.disturbances[0].exit.has_value());
  EXPECT_NEAR(outside_by(s, *s.disturbances[0].exit), 0.0, 1e-9);
}

TEST(GwsScene, Latitude30TripodCannotHoldTheWeight) {
  const auto contacts = bundled_grasp("lat30_tripod");
  for (SpaceKind kind : {SpaceKind::slice, SpaceKind::projection}) {
    const GraspEvalOptions o = options_for(kind);
    const GwsScene s = make_gws_scene("lat30_tripod", contacts, o, kWeights);
    expect_metrics_are_the_evaluators(s, contacts, o);
    expect_well_formed(s);
    EXPECT_FALSE(s.quality.force_closure);
    for (const GwsDisturbance& d : s.disturbances) {
      EXPECT_EQ(d.q_w, std::numeric_limits<double>::infinity());
      EXPECT_FALSE(d.exit.has_value()) << "no exit point for a weight it cannot resist";
      EXPECT_FALSE(d.inside);
      if (!s.faces.empty()) {
        EXPECT_GT(outside_by(s, d.balancing), 0.0);
      }
    }
  }
  // In the projection the hull is drawn (the origin outside it, below: fz of every wrench is
  // negative, the fingers push down), so the weight's -w (up) is visibly outside.
  const GwsScene p =
      make_gws_scene("lat30_tripod", contacts, options_for(SpaceKind::projection), kWeights);
  ASSERT_FALSE(p.faces.empty());
  EXPECT_GT(outside_by(p, Vec3::Zero()), 0.0);
}

TEST(GwsScene, SixDimensionalSpaceCannotBeDrawn) {
  EXPECT_THROW(make_gws_scene("g", bundled_grasp("equator_tripod"), options_for(SpaceKind::full6d),
                              kWeights),
               std::invalid_argument);
}

TEST(GwsScene, FlatGraspHasNoFacesAndSaysWhy) {
  // The antipodal pair: its wrenches span fewer than 6 (slice) dimensions.
  const GwsScene s = make_gws_scene("antipodal_pair", bundled_grasp("antipodal_pair"),
                                    options_for(SpaceKind::slice), kWeights);
  EXPECT_TRUE(s.faces.empty());
  EXPECT_NE(s.hull_note.find("flat"), std::string::npos) << s.hull_note;
}

}  // namespace
}  // namespace gwsweep::viz
