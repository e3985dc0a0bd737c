// The linearised contact models (kernels/contact_models.hpp, docs/semantics.md section 2): how
// many wrenches each model gives, the tangent frame rule, the pcwf cone edges
// n + mu (cos t t1 + sin t t2) with the first edge along t1, the sfc model's 20 directions and its
// torsion about n, mu = 0 collapsing every model to the normal, and the torque frame.
#include "kernels/contact_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>

namespace gwsweep {
namespace {

constexpr double kTol = 1e-13;

ContactModel frictionless() { return {.kind = ContactModelKind::frictionless}; }
ContactModel pcwf(int edges) { return {.kind = ContactModelKind::pcwf, .edges = edges}; }
ContactModel sfc(double e, SfcSampling sampling = SfcSampling::parametric) {
  return {.kind = ContactModelKind::sfc, .torsion_length = e, .sampling = sampling};
}

std::vector<Wrench> wrenches(const Contact& c, const ContactModel& m,
                             const TorqueFrame& frame = {}) {
  std::vector<Wrench> out(static_cast<std::size_t>(wrenches_per_contact(m)));
  contact_wrenches(c, m, frame, out);
  return out;
}

void expect_vec_near(const Vec3& a, const Vec3& b, double tol = kTol) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol)
      << "got (" << a.transpose() << "), want (" << b.transpose() << ")";
}

Vec3 random_unit(std::mt19937_64& random) {
  std::normal_distribution<double> g;
  return Vec3(g(random), g(random), g(random)).normalized();
}

TEST(ContactModels, WrenchesPerContact) {
  EXPECT_EQ(wrenches_per_contact(frictionless()), 1);
  for (int edges : {3, 4, 8, 16, kMaxFrictionEdges})
    EXPECT_EQ(wrenches_per_contact(pcwf(edges)), edges);
  EXPECT_EQ(wrenches_per_contact(sfc(0.0)), 20);
  EXPECT_EQ(wrenches_per_contact(sfc(5.0)), 20);
  EXPECT_EQ(wrenches_per_contact(sfc(5.0, SfcSampling::graspit)), 20);
}

TEST(ContactModels, TangentFrameOnTheAxes) {
  Vec3 t1, t2;
  // n = e_z: t1 = e_z x e_x = e_y, t2 = n x t1 = -e_x.
  tangent_frame(Vec3::UnitZ(), t1, t2);
  expect_vec_near(t1, Vec3::UnitY());
  expect_vec_near(t2, -Vec3::UnitX());
  // n = e_x (|n . e_x| > 0.9): t1 = e_x x e_z = -e_y, t2 = e_x x -e_y = -e_z.
  tangent_frame(Vec3::UnitX(), t1, t2);
  expect_vec_near(t1, -Vec3::UnitY());
  expect_vec_near(t2, -Vec3::UnitZ());
  tangent_frame(-Vec3::UnitX(), t1, t2);
  expect_vec_near(t1, Vec3::UnitY());
  // n = e_y: t1 = e_y x e_x = -e_z.
  tangent_frame(Vec3::UnitY(), t1, t2);
  expect_vec_near(t1, -Vec3::UnitZ());
}

TEST(ContactModels, TangentFrameSwitchesHelperAboveNineTenths) {
  Vec3 t1, t2;
  const auto normal_with_x = [](double x) { return Vec3(x, std::sqrt(1.0 - x * x), 0.0); };
  // |n . e_x| = 0.9 exactly still uses e_x; just above uses e_z.
  const Vec3 at = normal_with_x(0.9);
  tangent_frame(at, t1, t2);
  expect_vec_near(t1, at.cross(Vec3::UnitX()).normalized());
  const Vec3 above = normal_with_x(0.9000001);
  tangent_frame(above, t1, t2);
  expect_vec_near(t1, above.cross(Vec3::UnitZ()).normalized());
  const Vec3 negative = normal_with_x(-0.95);
  tangent_frame(negative, t1, t2);
  expect_vec_near(t1, negative.cross(Vec3::UnitZ()).normalized());
}

TEST(ContactModels, TangentFrameIsRightHandedOrthonormal) {
  std::mt19937_64 random(3);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 n = random_unit(random);
    Vec3 t1, t2;
    tangent_frame(n, t1, t2);
    EXPECT_NEAR(t1.norm(), 1.0, kTol);
    EXPECT_NEAR(t2.norm(), 1.0, kTol);
    EXPECT_NEAR(t1.dot(n), 0.0, kTol);
    EXPECT_NEAR(t2.dot(n), 0.0, kTol);
    EXPECT_NEAR(t1.dot(t2), 0.0, kTol);
    expect_vec_near(t1.cross(t2), n);
    const Vec3 helper = std::abs(n.x()) > 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
    EXPECT_NEAR(t1.dot(helper), 0.0, kTol);  // t1 is n x helper: perpendicular to the helper
  }
}

TEST(ContactModels, FrictionlessIsTheNormalForce) {
  const Contact c{.point = Vec3(1.0, 2.0, 3.0), .normal = Vec3(0.0, 0.6, 0.8), .mu = 0.7};
  const std::vector<Wrench> w = wrenches(c, frictionless());
  ASSERT_EQ(w.size(), 1u);
  expect_vec_near(w[0].head<3>(), c.normal);
  expect_vec_near(w[0].tail<3>(), c.point.cross(c.normal));
}

TEST(ContactModels, PcwfEdgesAreTheInscribedConePolygonFirstAlongT1) {
  std::mt19937_64 random(11);
  for (int edges : {3, 4, 7, 8, 16}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Contact c{
          .point = Vec3::Zero(), .normal = random_unit(random), .mu = 0.1 + 0.1 * trial};
      Vec3 t1, t2;
      tangent_frame(c.normal, t1, t2);
      const std::vector<Wrench> w = wrenches(c, pcwf(edges));
      ASSERT_EQ(w.size(), static_cast<std::size_t>(edges));
      expect_vec_near(w[0].head<3>(), c.normal + c.mu * t1);
      for (int j = 0; j < edges; ++j) {
        const double th = 2.0 * std::numbers::pi * j / edges;
        const Vec3 f = w[static_cast<std::size_t>(j)].head<3>();
        expect_vec_near(f, c.normal + c.mu * (std::cos(th) * t1 + std::sin(th) * t2));
        EXPECT_NEAR(f.dot(c.normal), 1.0, kTol);         // unit normal force
        EXPECT_NEAR((f - c.normal).norm(), c.mu, kTol);  // on the cone's rim
        expect_vec_near(w[static_cast<std::size_t>(j)].tail<3>(), Vec3::Zero());  // point at c
      }
    }
  }
}

// The pcwf edge directions come from a per-thread table of cos/sin (contact_models.cpp): the
// wrenches must be bit for bit those of the direct formula, whatever edge counts are mixed (the
// table is refilled on a change) and above the input limit too (computed directly there).
TEST(ContactModels, PcwfEdgeTableGivesTheDirectFormulasBits) {
  std::mt19937_64 random(5);
  for (int edges : {8, 3, 8, 256, 5, 300, 8, 257, 16}) {
    const Contact c{.point = Vec3(3.0, -2.0, 7.0), .normal = random_unit(random), .mu = 0.6};
    Vec3 t1, t2;
    tangent_frame(c.normal, t1, t2);
    const std::vector<Wrench> w = wrenches(c, pcwf(edges));
    ASSERT_EQ(w.size(), static_cast<std::size_t>(edges));
    for (int j = 0; j < edges; ++j) {
      const double th = 2.0 * std::numbers::pi * j / edges;
      const Vec3 f = c.normal + c.mu * (std::cos(th) * t1 + std::sin(th) * t2);
      const Wrench& got = w[static_cast<std::size_t>(j)];
      for (int k = 0; k < 3; ++k) ASSERT_EQ(got[k], f[k]) << edges << " edges, edge " << j;
    }
  }
}

TEST(ContactModels, TorqueIsAboutTheReferenceDividedByTheScale) {
  const Contact c{.point = Vec3(10.0, -4.0, 2.0), .normal = Vec3::UnitZ(), .mu = 0.5};
  const TorqueFrame frame{.reference = Vec3(1.0, 1.0, 1.0), .torque_scale = 25.0};
  for (const ContactModel& m : {frictionless(), pcwf(8), sfc(0.0)}) {
    for (const Wrench& w : wrenches(c, m, frame)) {
      const Vec3 f = w.head<3>();
      expect_vec_near(w.tail<3>(), (c.point - frame.reference).cross(f) / frame.torque_scale);
    }
  }
}

// The sfc parametric model: f = n + mu (u1 t1 + u2 t2), torque r x f / rho + mu e u3 n / rho.
TEST(ContactModels, SfcParametricHasTwentyDirectionsAndTorsionAboutN) {
  const Vec3 n = Vec3(1.0, 2.0, 2.0) / 3.0;
  const Contact c{.point = Vec3(3.0, -1.0, 4.0), .normal = n, .mu = 0.4};
  const TorqueFrame frame{.reference = Vec3(0.5, 0.0, 0.0), .torque_scale = 2.0};
  const double e = 6.0;
  Vec3 t1, t2;
  tangent_frame(n, t1, t2);
  const std::vector<Wrench> w = wrenches(c, sfc(e), frame);
  ASSERT_EQ(w.size(), 20u);
  std::map<long, int> per_latitude;  // round(1000 u3) -> directions
  std::vector<Vec3> directions;
  for (const Wrench& wi : w) {
    const Vec3 f = wi.head<3>();
    EXPECT_NEAR(f.dot(n), 1.0, kTol);
    const Vec3 torsion = wi.tail<3>() - (c.point - frame.reference).cross(f) / frame.torque_scale;
    expect_vec_near(torsion, torsion.dot(n) * n);  // the extra torque is about n only
    const Vec3 u((f - n).dot(t1) / c.mu, (f - n).dot(t2) / c.mu,
                 torsion.dot(n) * frame.torque_scale / (c.mu * e));
    EXPECT_NEAR(u.norm(), 1.0, 1e-12);
    ++per_latitude[std::lround(1000.0 * u.z())];
    for (const Vec3& v : directions) EXPECT_GT((u - v).norm(), 0.1) << "repeated direction";
    directions.push_back(u);
  }
  // Latitudes 90, 45, 0, -45, -90 degrees with 1, 5, 8, 5, 1 longitudes.
  const std::map<long, int> expected = {{1000, 1}, {707, 5}, {0, 8}, {-707, 5}, {-1000, 1}};
  EXPECT_EQ(per_latitude, expected);
  // The first direction is the pole: no tangential force, the most torsion.
  expect_vec_near(w[0].head<3>(), n);
}

TEST(ContactModels, SfcGraspitDirectionsLieOnTheEllipsoid) {
  const Contact c{.point = Vec3::Zero(), .normal = Vec3::UnitZ(), .mu = 0.5};
  Vec3 t1, t2;
  tangent_frame(c.normal, t1, t2);
  const double e = 3.0;
  const std::vector<Wrench> w = wrenches(c, sfc(e, SfcSampling::graspit));
  ASSERT_EQ(w.size(), 20u);
  for (const Wrench& wi : w) {
    const Vec3 ft = wi.head<3>() - c.normal;
    const double x = ft.dot(t1) / c.mu, y = ft.dot(t2) / c.mu;
    const double z = wi.tail<3>().dot(c.normal) / c.mu;  // torsion mu * u3'
    expect_vec_near(wi.tail<3>(), z * c.mu * c.normal);
    EXPECT_NEAR(x * x + y * y + z * z / (e * e), 1.0, 1e-12);
  }
  // Zero torsion length: no torsion; each tangential direction has unit length, and the two
  // poles give exactly the normal force (docs/semantics.md 2). The poles' directions have
  // tangential parts cos(pi/2) = 6e-17, which once became unit edges.
  int poles = 0;
  for (const Wrench& wi : wrenches(c, sfc(0.0, SfcSampling::graspit))) {
    expect_vec_near(wi.tail<3>(), Vec3::Zero());
    const double t = (wi.head<3>() - c.normal).norm() / c.mu;
    if (t == 0.0) {
      ++poles;
      EXPECT_EQ(wi.head<3>(), c.normal);
    } else {
      EXPECT_NEAR(t, 1.0, 1e-12);
    }
    EXPECT_NEAR((wi.head<3>() - c.normal).dot(c.normal), 0.0, kTol);
  }
  EXPECT_EQ(poles, 2);
}

TEST(ContactModels, SfcParametricWithZeroTorsionLengthHasNoTorsion) {
  const Contact c{.point = Vec3::Zero(), .normal = Vec3::UnitY(), .mu = 0.8};
  for (const Wrench& wi : wrenches(c, sfc(0.0))) expect_vec_near(wi.tail<3>(), Vec3::Zero());
}

TEST(ContactModels, ZeroFrictionGivesTheNormalForEveryModel) {
  const Contact c{.point = Vec3(2.0, 0.0, -1.0), .normal = Vec3(0.0, 0.0, -1.0), .mu = 0.0};
  const TorqueFrame frame{.reference = Vec3::Zero(), .torque_scale = 4.0};
  const Wrench normal = wrenches(c, frictionless(), frame)[0];
  for (const ContactModel& m :
       {pcwf(3), pcwf(8), sfc(0.0), sfc(5.0), sfc(5.0, SfcSampling::graspit)}) {
    for (const Wrench& wi : wrenches(c, m, frame)) {
      EXPECT_NEAR((wi - normal).norm(), 0.0, kTol);
    }
  }
}

}  // namespace
}  // namespace gwsweep
