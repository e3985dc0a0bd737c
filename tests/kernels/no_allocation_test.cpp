// The hot path does not allocate: once a workspace has seen a grasp of a given size, evaluating
// grasps of that size (6d, slice, projection; full-dimensional or not; with or without the facet
// count, i.e. the whole hull or only what the metrics need) makes no heap allocation.
// Counted by testing/oracles/allocation_counter (a counting global operator new).

#include <random>

#include <gtest/gtest.h>

#include "kernels/grasp_quality.hpp"
#include "testing/oracles/allocation_counter.hpp"
#include "testing/oracles/random_grasps.hpp"

namespace gwsweep {
namespace {

TEST(NoAllocation, SteadyStateEvaluationDoesNotAllocate) {
  std::mt19937_64 rng(21);
  const TorqueFrame frame{Vec3(0, 0, -10), 50};
  const ContactModel pcwf{ContactModelKind::pcwf, 8, 0.0, SfcSampling::parametric};
  // Grasps of one size: tripods (full-dimensional) and 3 coincident contacts (not).
  std::vector<std::vector<Wrench>> grasps;
  for (int g = 0; g < 20; ++g)
    grasps.push_back(oracle::grasp_wrenches(oracle::random_tripod(rng, 40, 0.5), pcwf, frame));
  const auto one = oracle::random_sphere_grasp(rng, 1, 40, 0.5);
  grasps.push_back(oracle::grasp_wrenches(std::vector<Contact>(3, one[0]), pcwf, frame));
  const std::vector<Wrench> disturbances = {Wrench::Unit(2), -Wrench::Unit(2), Wrench::Unit(3),
                                            Wrench::Zero()};
  std::vector<double> q_w(disturbances.size());

  Space slice, projection;
  slice.kind = SpaceKind::slice;
  projection.kind = SpaceKind::projection;
  for (const bool count_facets : {true, false}) {  // the whole hull, or only what the metrics need
    const QualityOptions options{.count_facets = count_facets};
    for (const Space& space : {Space{}, slice, projection}) {
      QualityWorkspace ws;
      // Warm-up: the workspace grows to the largest grasp. Twice, since the order of grasps
      // decides which buffers reach their high-water mark first.
      for (int pass = 0; pass < 2; ++pass)
        for (const auto& w : grasps) evaluate_quality(w, disturbances, space, ws, q_w, options);
      const long before = test::heap_allocations();
      EXPECT_GT(before, 0);  // the counting hook is live: the warm-up did allocate
      int closures = 0;
      for (const auto& w : grasps)
        closures += evaluate_quality(w, disturbances, space, ws, q_w, options).force_closure;
      EXPECT_EQ(test::heap_allocations() - before, 0)
          << "space " << static_cast<int>(space.kind) << " count_facets " << count_facets;
      EXPECT_GT(closures, 0);  // the loop did real work
    }
  }
}

}  // namespace
}  // namespace gwsweep
