// Projecting marker files into grasps on the bundled sphere and box objects.

#include "engine/evaluation/marker_grasps.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/formats/input_error.hpp"
#include "engine/formats/object_loader.hpp"
#include "tests/support/test_meshes.hpp"

namespace gwsweep {
namespace {

constexpr double kExact = 1e-12;
constexpr double kMu = 0.5;  // skin on thermoplastic, as in the reference paper

TEST(MarkerGrasps, SphereMarkersProjectRadially) {
  const ObjectSpec object =
      load_object_spec(testing::source_path("examples/objects/reference_apparatus.toml"));
  const std::vector<MarkerGrasp> grasps = load_marker_grasps(
      testing::source_path("examples/markers/tripod_markers_sphere.csv"), object.surface, kMu);
  ASSERT_EQ(grasps.size(), 4u);
  EXPECT_EQ(grasps[0].name, "g01");
  for (const MarkerGrasp& g : grasps) {
    ASSERT_EQ(g.contacts.size(), 3u);
    ASSERT_EQ(g.provenance.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const Contact& c = g.contacts[i];
      const ContactProvenance& p = g.provenance[i];
      EXPECT_NEAR(c.point.norm(), 40.0, kExact);              // on the sphere
      EXPECT_LE((c.normal + c.point / 40.0).norm(), kExact);  // inward radial
      EXPECT_LE((c.point.normalized() - p.marker.normalized()).norm(), kExact);
      EXPECT_NEAR(p.marker_distance, std::abs(p.marker.norm() - 40.0), kExact);
      EXPECT_GT(p.marker_distance, 0.5);  // markers 1-6 mm off the surface
      EXPECT_LT(p.marker_distance, 6.5);
      EXPECT_EQ(c.mu, kMu);
      EXPECT_EQ(p.face, kNoFace);
    }
  }
  EXPECT_EQ(grasps[3].provenance[2].finger, "middle");
  EXPECT_NEAR(grasps[3].provenance[2].marker_distance, 1.0, 2e-3);  // the marker 1 mm inside
}

TEST(MarkerGrasps, BoxMarkersProjectOntoFaces) {
  const ObjectSpec object =
      load_object_spec(testing::source_path("examples/objects/rounded_box.toml"));
  const std::vector<MarkerGrasp> grasps = load_marker_grasps(
      testing::source_path("examples/markers/tripod_markers_box.csv"), object.surface, kMu);
  ASSERT_EQ(grasps.size(), 4u);
  // b01's thumb faces the flat -y face (y = -20): straight projection, inward normal +y.
  const Contact& thumb = grasps[0].contacts[0];
  EXPECT_LE((thumb.point - Vec3(0, -20, 3)).norm(), 1e-6);
  EXPECT_LE((thumb.normal - Vec3(0, 1, 0)).norm(), kExact);
  EXPECT_NEAR(grasps[0].provenance[0].marker_distance, 4.0, 1e-6);
  // b03 is across the x faces: thumb on -x, index and middle on +x.
  EXPECT_LE((grasps[2].contacts[0].normal - Vec3(1, 0, 0)).norm(), kExact);
  EXPECT_LE((grasps[2].contacts[1].normal - Vec3(-1, 0, 0)).norm(), kExact);
  for (const MarkerGrasp& g : grasps)
    for (std::size_t i = 0; i < g.contacts.size(); ++i) {
      EXPECT_NEAR(g.contacts[i].normal.norm(), 1.0, kExact);
      EXPECT_GE(g.provenance[i].face, 0);
      // Outside markers: the normal points from the marker's side into the box.
      EXPECT_GT(g.contacts[i].normal.dot(g.contacts[i].point - g.provenance[i].marker), 0.0);
    }
}

TEST(MarkerGrasps, MarkerAtSphereCentreNamesTheLine) {
  const std::filesystem::path dir = testing::scratch_dir();
  const auto markers = testing::write_file(dir, "m.csv",
                                           "grasp,finger,mx,my,mz\n"
                                           "g1,thumb,50,0,0\n"
                                           "g1,index,0,0,0\n");
  const GraspableSurface sphere(SphereSurface{Vec3::Zero(), 40.0});
  try {
    load_marker_grasps(markers, sphere, kMu);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("m.csv:3: field 'mx'"), std::string::npos) << what;
    EXPECT_NE(what.find("finger 'index' in grasp 'g1' is at the sphere centre"), std::string::npos)
        << what;
  }
}

TEST(MarkerGrasps, RejectsBadFriction) {
  const GraspableSurface sphere(SphereSurface{Vec3::Zero(), 40.0});
  MarkerFile empty;
  EXPECT_THROW(project_marker_grasps(empty, sphere, -0.1), std::invalid_argument);
  EXPECT_THROW(project_marker_grasps(empty, sphere, std::nan("")), std::invalid_argument);
  EXPECT_TRUE(project_marker_grasps(empty, sphere, 0.0).empty());
}

}  // namespace
}  // namespace gwsweep
