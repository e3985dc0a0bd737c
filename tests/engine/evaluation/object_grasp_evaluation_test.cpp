// End to end through the engine, as `gwsweep eval --object --markers` will do it: load the
// reference apparatus, project the bundled tripod markers into grasps, evaluate Q_w for the
// named disturbances D1..D4. Checks properties that hold whatever the kernel's numbers are.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/evaluation/grasp_evaluation.hpp"
#include "engine/evaluation/marker_grasps.hpp"
#include "engine/evaluation/mass_disturbances.hpp"
#include "engine/formats/object_loader.hpp"
#include "tests/support/test_meshes.hpp"

namespace gwsweep {
namespace {

constexpr double kMu = 0.5;         // skin on thermoplastic, as in the reference paper
constexpr double kRelative = 1e-9;  // Q_w is an LP optimum: linear in the disturbance's size

TEST(ObjectGraspEvaluation, ReferenceApparatusTripodGrasps) {
  const ObjectSpec object =
      load_object_spec(testing::source_path("examples/objects/reference_apparatus.toml"));
  const std::vector<MarkerGrasp> grasps = load_marker_grasps(
      testing::source_path("examples/markers/tripod_markers_sphere.csv"), object.surface, kMu);

  // D1..D4, and D1 doubled: twice the disturbance needs twice the force.
  std::vector<Disturbance> disturbances;
  for (const char* name : {"D1", "D2", "D3", "D4"})
    disturbances.push_back(named_disturbance(object, name));
  Disturbance doubled = disturbances[0];
  doubled.force *= 2.0;
  doubled.torque *= 2.0;
  disturbances.push_back(doubled);

  GraspEvalOptions options;
  options.frame = object.torque_frame;
  options.space.kind = SpaceKind::slice;  // the paper's 3-D space: fz, tx, ty
  GraspEvaluator evaluator(options, disturbances);
  std::vector<double> q_w(disturbances.size());
  int resisted = 0;
  for (const MarkerGrasp& g : grasps) {
    evaluator.evaluate(g.contacts, q_w);
    for (double q : q_w) EXPECT_TRUE(q > 0.0) << g.name;  // a nonzero disturbance costs force
    if (std::isfinite(q_w[0])) {
      ++resisted;
      EXPECT_NEAR(q_w[4], 2.0 * q_w[0], kRelative * q_w[0]) << g.name;
    }
  }
  EXPECT_GT(resisted, 0);

  // g04 touches the sphere 30-35 degrees above its equator: every inward normal points down by
  // at least sin(30 deg) = 0.5 of its length, more than friction mu cos(30 deg) = 0.43 can lift,
  // so no contact force has an upward component and no weight can be resisted.
  ASSERT_EQ(grasps[3].name, "g04");
  evaluator.evaluate(grasps[3].contacts, q_w);
  for (double q : q_w) EXPECT_EQ(q, INFINITY);
}

}  // namespace
}  // namespace gwsweep
