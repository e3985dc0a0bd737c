// Disturbances from point masses against hand computations (docs/semantics.md section 6), the
// reference apparatus's torque-free configuration, and lookup of named disturbances.

#include "engine/evaluation/mass_disturbances.hpp"

#include <gtest/gtest.h>

#include "engine/formats/input_error.hpp"
#include "engine/formats/object_loader.hpp"
#include "tests/support/test_meshes.hpp"

namespace gwsweep {
namespace {

constexpr double kExact = 1e-12;  // hand computations with a few roundings
constexpr double kTorqueFree = 1e-12;

void expect_vec(const Vec3& got, const Vec3& want, double tol) {
  EXPECT_LE((got - want).norm(), tol) << "got " << got.transpose() << " want " << want.transpose();
}

TEST(MassDisturbances, WeightOfOneMassAtAKnownSite) {
  // 100 g at (50, 0, -60) about the base centre (0, 0, -60), gravity -z, g = 9.81:
  // f = (0, 0, -0.981) N; tau = (50, 0, 0) x (0, 0, -0.981) = (0, 49.05, 0) N*mm.
  const PointMass bin{"bin0", Vec3(50, 0, -60), 100.0};
  const Disturbance d = disturbance_from_masses("one", {&bin, 1}, Gravity{}, Vec3(0, 0, -60));
  EXPECT_EQ(d.name, "one");
  expect_vec(d.force, Vec3(0, 0, -0.981), kExact);
  expect_vec(d.torque, Vec3(0, 49.05, 0), kExact);
}

TEST(MassDisturbances, SumsMassesUnderTiltedGravity) {
  // Gravity along +x with g = 10: 200 g at (0, 3, 4) and 50 g at (1, 0, -2), about (0, 0, 0).
  // f1 = (2, 0, 0), tau1 = (0, 3, 4) x (2, 0, 0) = (0, 8, -6);
  // f2 = (0.5, 0, 0), tau2 = (1, 0, -2) x (0.5, 0, 0) = (0, -1, 0).
  const PointMass masses[] = {{"", Vec3(0, 3, 4), 200.0}, {"", Vec3(1, 0, -2), 50.0}};
  const Disturbance d =
      disturbance_from_masses("tilted", masses, Gravity{Vec3::UnitX(), 10.0}, Vec3::Zero());
  expect_vec(d.force, Vec3(2.5, 0, 0), kExact);
  expect_vec(d.torque, Vec3(0, 7, -6), kExact);
}

TEST(MassDisturbances, EmptyListIsZero) {
  const Disturbance d = disturbance_from_masses("none", {}, Gravity{}, Vec3(1, 2, 3));
  EXPECT_EQ(d.force, Vec3::Zero());
  EXPECT_EQ(d.torque, Vec3::Zero());
}

TEST(MassDisturbances, ReferenceApparatusConfigurations) {
  const ObjectSpec object =
      load_object_spec(testing::source_path("examples/objects/reference_apparatus.toml"));
  ASSERT_EQ(object.disturbances.size(), 4u);
  const std::vector<Disturbance> all = object_disturbances(object);
  const char* names[] = {"D1", "D2", "D3", "D4"};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(all[k].name, names[k]);
    expect_vec(all[k].force, Vec3(0, 0, -2 * 0.981), kExact);  // two 100 g weights
    EXPECT_NEAR(all[k].torque.z(), 0.0, kExact);               // vertical gravity: no tz
  }
  // D4: opposite bins, zero net torque; the others are not torque-free.
  EXPECT_LE(all[3].torque.norm(), kTorqueFree);
  for (int k = 0; k < 3; ++k) EXPECT_GT(all[k].torque.norm(), 50.0);
  // D1 by hand: bins at 0 and 36 degrees, radius 50 mm (coordinates as in the file).
  expect_vec(all[0].torque, 0.981 * Vec3(-(0.0 + 29.389263), 50.0 + 40.45085, 0), kExact);

  // Every pair of opposite bins is torque-free too.
  for (int k = 0; k < 5; ++k) {
    const PointMass pair[] = {{"", object.sites[k].position, 100.0},
                              {"", object.sites[k + 5].position, 100.0}};
    const Disturbance d =
        disturbance_from_masses("pair", pair, object.gravity, object.torque_frame.reference);
    EXPECT_LE(d.torque.norm(), kTorqueFree) << object.sites[k].name;
  }
}

TEST(MassDisturbances, ObjectWeightActsAtCentreOfMass) {
  const std::filesystem::path dir = testing::scratch_dir();
  const auto path = testing::write_file(dir, "o.toml", R"(
mass_g = 300
center_of_mass = [0, 10, -35]
torque_reference = [0, 0, -60]
[surface]
type = "sphere"
center = [0, 0, 0]
radius = 40
[disturbances.self]
masses = []
include_object_weight = true
[disturbances.self_and_one]
masses = [{position = [50, 0, -60], mass_g = 100}]
include_object_weight = true
)");
  const ObjectSpec object = load_object_spec(path);
  // 300 g at (0, 10, 25) from the reference: f = (0, 0, -2.943); tau = (10 * -2.943, 0, 0).
  const Disturbance self = named_disturbance(object, "self");
  expect_vec(self.force, Vec3(0, 0, -2.943), kExact);
  expect_vec(self.torque, Vec3(-29.43, 0, 0), kExact);
  const Disturbance both = named_disturbance(object, "self_and_one");
  expect_vec(both.force, Vec3(0, 0, -2.943 - 0.981), kExact);
  expect_vec(both.torque, Vec3(-29.43, 49.05, 0), kExact);
}

TEST(MassDisturbances, UnknownNameListsKnownOnes) {
  const std::filesystem::path file =
      testing::source_path("examples/objects/reference_apparatus.toml");
  const ObjectSpec object = load_object_spec(file);
  try {
    named_disturbance(object, "D9");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("reference_apparatus.toml"), std::string::npos) << what;
    EXPECT_NE(what.find("unknown disturbance 'D9'"), std::string::npos) << what;
    EXPECT_NE(what.find("known: D1, D2, D3, D4"), std::string::npos) << what;
  }
}

TEST(MassDisturbances, WrenchCoordinatesUseTheObjectTorqueFrame) {
  const ObjectSpec object =
      load_object_spec(testing::source_path("examples/objects/reference_apparatus.toml"));
  ASSERT_NEAR(object.torque_frame.torque_scale, 100.0, kExact);  // |c - s| + r = 60 + 40
  const Disturbance d = named_disturbance(object, "D1");
  const Wrench w = to_wrench(d.force, d.torque, object.torque_frame);
  EXPECT_NEAR(w[kFz], -1.962, kExact);
  EXPECT_NEAR(w[kTx], d.torque.x() / 100.0, kExact);
  EXPECT_NEAR(w[kTy], d.torque.y() / 100.0, kExact);
}

}  // namespace
}  // namespace gwsweep
