// Proves that projecting markers does not allocate, for both surface kinds: this executable
// counts allocations through testing/oracles/allocation_counter (a counting global operator new).

#include <gtest/gtest.h>

#include <random>

#include "engine/geometry/graspable_surface.hpp"
#include "tests/support/test_meshes.hpp"
#include "testing/oracles/allocation_counter.hpp"

namespace gwsweep {
namespace {

long allocations_during_projection(const GraspableSurface& surface) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-60.0, 60.0);
  std::vector<Vec3> markers(2000);
  for (Vec3& m : markers) m = Vec3(u(rng), u(rng), u(rng));
  std::vector<SurfacePoint> out(markers.size());
  project_markers(surface, markers, out);  // warm-up: first queries may set up thread state

  const long before = test::heap_allocations();
  const std::size_t projected = project_markers(surface, markers, out);
  for (const Vec3& m : markers) (void)surface.project(m);
  const long after = test::heap_allocations();
  EXPECT_EQ(projected, markers.size());
  return after - before;
}

TEST(ProjectionAllocation, SphereDoesNotAllocate) {
  EXPECT_EQ(allocations_during_projection(GraspableSurface(SphereSurface{Vec3(1, 2, 3), 40.0})), 0);
}

TEST(ProjectionAllocation, MeshDoesNotAllocate) {
  const GraspableSurface surface(
      std::make_shared<const EmbreeMeshScene>(testing::make_icosphere(Vec3(0, 0, 0), 40.0, 4)));
  EXPECT_EQ(allocations_during_projection(surface), 0);
}

}  // namespace
}  // namespace gwsweep
