// Mesh loading and mass properties against closed forms: a box (exact volume and centroid),
// icospheres (volume converging to 4/3 pi r^3 within proven bounds), the bundled rounded box;
// closedness and orientation checks; OBJ triangulation, welding, scale and bad files.

#include "engine/geometry/mesh_mass_properties.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/formats/input_error.hpp"
#include "tests/support/test_meshes.hpp"

namespace gwsweep {
namespace {

using testing::make_box;
using testing::make_icosphere;

constexpr double kExactRel = 1e-12;  // closed forms a box reproduces up to rounding

TEST(MeshMassProperties, BoxVolumeAndCentroid) {
  const TriangleMesh box = make_box(Vec3(1, -2, 5), Vec3(4, 3, 6));
  EXPECT_FALSE(closure_defect(box).has_value());
  const MeshMassProperties p = mass_properties(box);
  EXPECT_NEAR(p.volume, 3.0 * 5.0 * 1.0, kExactRel * 15.0);
  EXPECT_LE((p.centroid - Vec3(2.5, 0.5, 5.5)).norm(), kExactRel * 10.0);
}

TEST(MeshMassProperties, FarFromOriginKeepsPrecision) {
  const Vec3 far(1e6, -2e6, 3e6);
  const MeshMassProperties p = mass_properties(make_box(far, far + Vec3(2, 3, 4)));
  EXPECT_NEAR(p.volume, 24.0, 1e-6);
  EXPECT_LE((p.centroid - (far + Vec3(1, 1.5, 2))).norm(), 1e-6);
}

TEST(MeshMassProperties, InwardMeshHasNegativeVolumeAndIsFlipped) {
  TriangleMesh box = make_box(Vec3(0, 0, 0), Vec3(2, 2, 2));
  flip_orientation(box);
  EXPECT_FALSE(closure_defect(box).has_value());  // still closed, consistently inward
  EXPECT_NEAR(mass_properties(box).volume, -8.0, kExactRel * 8.0);
  const MeshMassProperties p = orient_outward(box);
  EXPECT_NEAR(p.volume, 8.0, kExactRel * 8.0);
  EXPECT_NEAR(mass_properties(box).volume, 8.0, kExactRel * 8.0);
  EXPECT_LE((p.centroid - Vec3(1, 1, 1)).norm(), kExactRel * 4.0);
}

TEST(MeshMassProperties, ClosureDefects) {
  TriangleMesh holed = make_box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  holed.triangles.pop_back();
  const auto hole = closure_defect(holed);
  ASSERT_TRUE(hole.has_value());
  EXPECT_NE(hole->find("only one triangle"), std::string::npos) << *hole;

  EXPECT_FALSE(orientation_defect(holed).has_value());  // open, but consistently wound

  TriangleMesh twisted = make_box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  std::swap(twisted.triangles[3][1], twisted.triangles[3][2]);  // one triangle wound wrongly
  for (const auto& defect : {closure_defect(twisted), orientation_defect(twisted)}) {
    ASSERT_TRUE(defect.has_value());
    EXPECT_NE(defect->find("same direction"), std::string::npos) << *defect;
  }
}

TEST(MeshMassProperties, IcosphereVolumeConvergesToBall) {
  // Vertices lie on the sphere and the polyhedron is star-shaped about the centre, so it holds
  // the ball of radius r - h (h = r - smallest distance from the centre to a face plane) and
  // lies inside the ball of radius r.
  const Vec3 center(3, -1, 2);
  const double r = 40.0;
  const double ball = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  double previous_error = ball;
  for (int level = 0; level <= 5; ++level) {
    const TriangleMesh mesh = make_icosphere(center, r, level);
    ASSERT_FALSE(closure_defect(mesh).has_value());
    double min_plane = r;
    for (int f = 0; f < static_cast<int>(mesh.triangles.size()); ++f) {
      const Vec3 n = triangle_area_vector(mesh, f).normalized();
      min_plane = std::min(min_plane, (mesh.vertices[mesh.triangles[f][0]] - center).dot(n));
    }
    const double inner = 4.0 / 3.0 * std::numbers::pi * std::pow(min_plane, 3);
    const MeshMassProperties p = mass_properties(mesh);
    EXPECT_GE(p.volume, inner * (1 - kExactRel)) << "level " << level;
    EXPECT_LE(p.volume, ball) << "level " << level;
    EXPECT_LT(ball - p.volume, previous_error) << "level " << level;
    previous_error = ball - p.volume;
    EXPECT_LE((p.centroid - center).norm(), 1e-9 * r) << "level " << level;
  }
  EXPECT_LT(previous_error / ball, 1e-3);  // level 5: 20480 faces
}

TEST(MeshMassProperties, BundledRoundedBoxIsClosedAndCentred) {
  TriangleMesh mesh = load_obj_mesh(testing::source_path("examples/objects/rounded_box.obj"));
  ASSERT_FALSE(closure_defect(mesh).has_value());
  const MeshMassProperties p = orient_outward(mesh);
  EXPECT_NEAR(mass_properties(mesh).volume, p.volume, 0.0);  // already outward: not flipped
  // Inscribed in the exact rounded box (inner box 44 x 24 x 14 swept by a ball of radius 8).
  const double a = 44, b = 24, c = 14, rho = 8;
  const double exact = a * b * c + 2 * rho * (a * b + b * c + c * a) +
                       std::numbers::pi * rho * rho * (a + b + c) +
                       4.0 / 3.0 * std::numbers::pi * rho * rho * rho;
  EXPECT_LT(p.volume, exact);
  EXPECT_GT(p.volume, 0.995 * exact);
  EXPECT_LE(p.centroid.norm(), 1e-6);  // symmetric about the origin (coordinates printed %.6f)
}

TEST(ObjLoader, TriangulatesQuadsWeldsDuplicatesAndScales) {
  // A unit cube written with quads and with every face's corners repeated as new vertices.
  const std::filesystem::path dir = testing::scratch_dir();
  const TriangleMesh box = make_box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  std::string obj;
  int next = 1;
  for (std::size_t f = 0; f < box.triangles.size(); f += 2) {
    const auto& t0 = box.triangles[f];
    const auto& t1 = box.triangles[f + 1];  // (q0, q2, q3) after (q0, q1, q2)
    for (int v : {t0[0], t0[1], t0[2], t1[2]}) {
      const Vec3& p = box.vertices[v];
      obj += "v " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
             std::to_string(p.z()) + "\n";
    }
    obj += "f " + std::to_string(next) + " " + std::to_string(next + 1) + " " +
           std::to_string(next + 2) + " " + std::to_string(next + 3) + "\n";
    next += 4;
  }
  const auto path = testing::write_file(dir, "cube.obj", obj);
  const TriangleMesh mesh = load_obj_mesh(path, 2.0);
  EXPECT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_FALSE(closure_defect(mesh).has_value());
  EXPECT_NEAR(mass_properties(mesh).volume, 8.0, kExactRel * 8.0);
}

TEST(ObjLoader, BadFilesNameTheFile) {
  const std::filesystem::path dir = testing::scratch_dir();
  auto message = [](const std::filesystem::path& p) {
    try {
      load_obj_mesh(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing = message(dir / "missing.obj");
  EXPECT_NE(missing.find("missing.obj"), std::string::npos) << missing;
  EXPECT_NE(missing.find("cannot open mesh file"), std::string::npos) << missing;

  const std::string empty = message(testing::write_file(dir, "empty.obj", "# nothing\nv 0 0 0\n"));
  EXPECT_NE(empty.find("empty.obj"), std::string::npos) << empty;
  EXPECT_NE(empty.find("no triangle"), std::string::npos) << empty;

  const std::string range =
      message(testing::write_file(dir, "range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"));
  EXPECT_NE(range.find("range.obj"), std::string::npos) << range;
}

}  // namespace
}  // namespace gwsweep
