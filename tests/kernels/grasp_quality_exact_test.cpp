// Exact answers on hand-built grasps and the documented values on degenerate grasps.

#include "kernels/grasp_quality.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "kernels/contact_models.hpp"
#include "testing/oracles/random_grasps.hpp"

namespace gwsweep {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kExact = 1e-12;  // closed forms are met to rounding

ContactModel pcwf(int edges = 8) {
  return {ContactModelKind::pcwf, edges, 0.0, SfcSampling::parametric};
}
ContactModel frictionless() {
  return {ContactModelKind::frictionless, 1, 0.0, SfcSampling::parametric};
}

Contact on_sphere(const Vec3& direction, double radius, double mu) {
  const Vec3 u = direction.normalized();
  return {radius * u, -u, mu};
}

struct Evaluated {
  QualityResult r;
  std::vector<double> q_w;
};

Evaluated evaluate(const std::vector<Contact>& contacts, const ContactModel& model,
                   const TorqueFrame& frame, const std::vector<Wrench>& disturbances,
                   Space space = {}) {
  const auto w = oracle::grasp_wrenches(contacts, model, frame);
  QualityWorkspace ws;
  Evaluated e;
  e.q_w.assign(disturbances.size(), -1.0);
  e.r = evaluate_quality(w, disturbances, space, ws, e.q_w);
  return e;
}

Space force_projection() {
  Space s;
  s.kind = SpaceKind::projection;
  s.free = {kFx, kFy, kFz};
  return s;
}

// Three contacts 120 degrees apart on the equator hold a weight F by friction alone: the
// horizontal normal forces cancel, each vertical friction edge carries mu per unit normal force,
// and the torques cancel by symmetry, so the minimum total normal force is exactly F / mu.
TEST(GraspQualityExact, EquatorialTripodHoldsAWeightWithTotalForceWeightOverMu) {
  const double r = 40.0, mu = 0.5, weight = 1.962;
  std::vector<Contact> tripod;
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * std::numbers::pi * k / 3;
    tripod.push_back(on_sphere(Vec3(std::cos(a), std::sin(a), 0), r, mu));
  }
  const TorqueFrame frame{Vec3::Zero(), r};
  const Wrench down = to_wrench(Vec3(0, 0, -weight), Vec3::Zero(), frame);
  const Wrench up = -down;
  const Evaluated e = evaluate(tripod, pcwf(8), frame, {down, up, Wrench::Zero()});
  EXPECT_EQ(e.r.status, QualityStatus::ok);
  EXPECT_TRUE(e.r.full_dimensional);
  EXPECT_TRUE(e.r.force_closure);
  EXPECT_GT(e.r.q_eps, 0.0);
  EXPECT_EQ(e.r.q_eps, e.r.q_eps_signed);
  EXPECT_NEAR(e.q_w[0], weight / mu, kExact);
  EXPECT_NEAR(e.q_w[1], weight / mu, kExact);
  EXPECT_EQ(e.q_w[2], 0.0);
}

// Two antipodal pcwf contacts span at most 5 dimensions: no 6-D force closure, q = 0, but a
// tangential push is resisted by squeezing: total normal force F / mu (docs/semantics.md 4: the LP is
// the definition also without full dimension). Torsion about the grasp axis needs soft fingers.
TEST(GraspQualityExact, AntipodalPairResistsTangentialForceButNotTorsion) {
  const double r = 30.0, mu = 0.5, push = 1.0, twist = 10.0;
  const std::vector<Contact> pair = {on_sphere(Vec3(1, 0, 0), r, mu),
                                     on_sphere(Vec3(-1, 0, 0), r, mu)};
  const TorqueFrame frame{Vec3::Zero(), r};
  const Wrench sideways = to_wrench(Vec3(0, -push, 0), Vec3::Zero(), frame);
  const Wrench torsion = to_wrench(Vec3::Zero(), Vec3(twist, 0, 0), frame);
  const Evaluated e = evaluate(pair, pcwf(8), frame, {sideways, torsion});
  EXPECT_EQ(e.r.status, QualityStatus::not_full_dimensional);
  EXPECT_FALSE(e.r.full_dimensional);
  EXPECT_FALSE(e.r.force_closure);
  EXPECT_EQ(e.r.q_eps, 0.0);
  EXPECT_EQ(e.r.q_eps_signed, 0.0);
  EXPECT_EQ(e.r.n_facets, 0);
  EXPECT_LE(e.r.affine_dim, 5);
  EXPECT_NEAR(e.q_w[0], push / mu, kExact);
  EXPECT_EQ(e.q_w[1], kInf);

  // Soft fingers: two antipodal soft contacts are force closure (torsion supplies the missing
  // torque about the grasp axis). Each contact gives at most mu * e torsion per unit normal force
  // (the poles of the limit surface) and tangential forces have no moment about the axis, so the
  // total normal force is twist / (mu e).
  const double e_len = 8.0 * 5.0 / 15.0;
  const ContactModel soft{ContactModelKind::sfc, 8, e_len, SfcSampling::parametric};
  const Evaluated s = evaluate(pair, soft, frame, {sideways, torsion});
  EXPECT_TRUE(s.r.force_closure);
  EXPECT_NEAR(s.q_w[0], push / mu, kExact);
  EXPECT_NEAR(s.q_w[1], twist / (mu * e_len), kExact);
}

// Frictionless contacts along the vertices of regular solids, in the force projection: the
// hull is the solid of normals, with known inradius and facet count.
TEST(GraspQualityExact, FrictionlessPlatonicGraspsInForceSpace) {
  const TorqueFrame frame{Vec3::Zero(), 10.0};
  std::vector<Contact> tetra, octa, cube;
  for (const Vec3& v : {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)})
    tetra.push_back(on_sphere(-v, 10, 0.0));  // inward normal n = v / |v|
  for (int c = 0; c < 3; ++c) {
    octa.push_back(on_sphere(Vec3::Unit(c), 10, 0.0));
    octa.push_back(on_sphere(-Vec3::Unit(c), 10, 0.0));
  }
  for (int i = 0; i < 8; ++i)
    cube.push_back(on_sphere(Vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1), 10, 0.0));

  const Wrench lift = to_wrench(Vec3(0, 0, -1), Vec3::Zero(), frame);
  const Evaluated t = evaluate(tetra, frictionless(), frame, {lift}, force_projection());
  EXPECT_TRUE(t.r.force_closure);
  EXPECT_NEAR(t.r.q_eps, 1.0 / 3.0, kExact);
  EXPECT_EQ(t.r.n_facets, 4);

  const Evaluated o = evaluate(octa, frictionless(), frame, {lift}, force_projection());
  EXPECT_NEAR(o.r.q_eps, 1.0 / std::sqrt(3.0), kExact);
  EXPECT_EQ(o.r.n_facets, 8);
  EXPECT_NEAR(o.q_w[0], 1.0, kExact);  // the contact below pushes straight up

  const Evaluated c = evaluate(cube, frictionless(), frame, {lift}, force_projection());
  EXPECT_NEAR(c.r.q_eps, 1.0 / std::sqrt(3.0), kExact);
  EXPECT_EQ(c.r.n_facets, 6);  // 12 triangles merged into the cube's faces
  // Lifting 1 N with four contacts whose normals have vertical part 1/sqrt(3) each: sqrt(3).
  EXPECT_NEAR(c.q_w[0], std::sqrt(3.0), kExact);
}

// Frictionless contacts on a sphere push through its centre: they can never produce a torque
// about it, so they never reach 6-D force closure however many there are.
TEST(GraspQualityDegenerate, FrictionlessSphereGraspsNeverReachForceClosure) {
  std::mt19937_64 rng(7);
  const auto contacts = oracle::random_sphere_grasp(rng, 12, 25.0, 0.5);
  const TorqueFrame frame{Vec3::Zero(), 25.0};
  const Wrench torque = to_wrench(Vec3::Zero(), Vec3(0, 0, 1), frame);
  const Evaluated e = evaluate(contacts, frictionless(), frame, {torque});
  EXPECT_FALSE(e.r.force_closure);
  EXPECT_EQ(e.r.q_eps, 0.0);
  EXPECT_EQ(e.r.affine_dim, 3);
  EXPECT_EQ(e.q_w[0], kInf);
}

// mu = 0 is legal: the friction edges coincide with the normal, so pcwf equals frictionless.
TEST(GraspQualityDegenerate, ZeroFrictionEqualsFrictionless) {
  std::mt19937_64 rng(8);
  const auto contacts = oracle::random_sphere_grasp(rng, 6, 20.0, 0.0);
  const TorqueFrame frame{Vec3(1, 2, 3), 20.0};
  const Wrench d = to_wrench(Vec3(0.3, -0.2, -1.0), Vec3(0, 0, 0), frame);
  for (Space space : {Space{}, force_projection()}) {
    const Evaluated a = evaluate(contacts, pcwf(8), frame, {d}, space);
    const Evaluated b = evaluate(contacts, frictionless(), frame, {d}, space);
    EXPECT_EQ(a.r.force_closure, b.r.force_closure);
    EXPECT_NEAR(a.r.q_eps_signed, b.r.q_eps_signed, kExact);
    EXPECT_EQ(a.r.n_facets, b.r.n_facets);
    EXPECT_EQ(a.r.affine_dim, b.r.affine_dim);
    if (std::isinf(b.q_w[0]))
      EXPECT_EQ(a.q_w[0], kInf);
    else
      EXPECT_NEAR(a.q_w[0], b.q_w[0], 1e-9 * b.q_w[0]);
  }
}

// Every contact at the same point: the wrenches of one friction cone (affine dimension 2). A push
// along the inward normal is resisted by exactly the pushed force; a pull is not.
TEST(GraspQualityDegenerate, CoincidentContactsFormOneCone) {
  const Contact c = on_sphere(Vec3(0, 0, -1), 40.0, 0.5);  // bottom of the sphere, pushing up
  const std::vector<Contact> same(4, c);
  const TorqueFrame frame{Vec3::Zero(), 40.0};
  const Wrench weight = to_wrench(Vec3(0, 0, -2.0), Vec3::Zero(), frame);
  const Evaluated e = evaluate(same, pcwf(8), frame, {weight, -weight});
  EXPECT_FALSE(e.r.force_closure);
  EXPECT_EQ(e.r.affine_dim, 2);
  EXPECT_EQ(e.r.n_facets, 0);
  EXPECT_NEAR(e.q_w[0], 2.0, kExact);
  EXPECT_EQ(e.q_w[1], kInf);
}

TEST(GraspQualityDegenerate, NoContactsResistOnlyTheZeroDisturbance) {
  QualityWorkspace ws;
  std::vector<double> q_w(2, -1.0);
  const std::vector<Wrench> d = {Wrench::Zero(), Wrench::Unit(2)};
  const QualityResult r = evaluate_quality({}, d, Space{}, ws, q_w);
  EXPECT_EQ(r.status, QualityStatus::no_wrenches);
  EXPECT_FALSE(r.force_closure);
  EXPECT_EQ(r.affine_dim, -1);
  EXPECT_EQ(q_w[0], 0.0);
  EXPECT_EQ(q_w[1], kInf);
}

// A NaN or infinite coordinate has no hull: reported as such, never as force closure (the hull
// build would otherwise skip the point, since NaN compares false: a cube with a NaN vertex used
// to report force closure).
TEST(GraspQualityDegenerate, NonFiniteWrenchesAreReportedNotDropped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Wrench> cross;  // the 6-D cross-polytope: force closure with q_eps = 1/sqrt(6)
  for (int i = 0; i < 6; ++i) {
    cross.push_back(Wrench::Unit(i));
    cross.push_back(-Wrench::Unit(i));
  }
  const std::vector<Wrench> d = {Wrench::Unit(2), Wrench::Zero()};
  QualityWorkspace ws;
  std::vector<double> q_w(2, -1.0);
  ASSERT_TRUE(evaluate_quality(cross, d, Space{}, ws, q_w).force_closure);
  for (const double bad : {nan, kInf, -kInf, 1e200}) {
    for (const SpaceKind kind : {SpaceKind::full6d, SpaceKind::slice, SpaceKind::projection}) {
      std::vector<Wrench> w = cross;
      w.push_back(Wrench::Constant(0.5));
      w.back()[kFz] = bad;  // fz is free in every space's default
      Space space;
      space.kind = kind;
      for (const bool count : {true, false}) {
        q_w.assign(2, -1.0);
        const QualityResult r = evaluate_quality(w, d, space, ws, q_w, QualityOptions{count});
        EXPECT_EQ(r.status, QualityStatus::non_finite_input) << bad;
        EXPECT_FALSE(r.force_closure);
        EXPECT_EQ(r.q_eps, 0.0);
        EXPECT_EQ(r.q_eps_signed, 0.0);
        EXPECT_EQ(r.n_facets, 0);
        EXPECT_EQ(q_w[0], kInf);
        EXPECT_EQ(q_w[1], kInf);
      }
    }
  }
}

// Contacts all on one great circle with friction: planar in force but not in wrench space.
TEST(GraspQualityDegenerate, GreatCircleGraspsReachForceClosureWithFriction) {
  std::vector<Contact> ring;
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * std::numbers::pi * k / 5;
    ring.push_back(on_sphere(Vec3(std::cos(a), std::sin(a), 0), 30, 0.5));
  }
  const TorqueFrame frame{Vec3::Zero(), 30.0};
  EXPECT_TRUE(evaluate(ring, pcwf(8), frame, {}).r.force_closure);
  const Evaluated f = evaluate(ring, frictionless(), frame, {});
  EXPECT_FALSE(f.r.force_closure);
  EXPECT_EQ(f.r.affine_dim, 2);
}

}  // namespace
}  // namespace gwsweep
