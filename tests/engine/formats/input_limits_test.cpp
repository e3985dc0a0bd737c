// Numbers at the edge of double in the engine's readers (hardening items 10 and 11): object files
// and markers CSV files refuse every value beyond its documented limit (docs/input-limits.md)
// at parse time, naming the file, line and field; values at the limits are accepted.

#include <gtest/gtest.h>

#include <string>

#include "engine/formats/input_error.hpp"
#include "engine/formats/marker_csv.hpp"
#include "engine/formats/object_loader.hpp"
#include "engine/geometry/triangle_mesh.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

using testing_support::TempDir;

// A sphere object file with `surface` lines in [surface] and `top` lines before it.
std::string sphere_object(const std::string& top, const std::string& surface) {
  return "mass_g = 100\n" + top + "[surface]\ntype = \"sphere\"\n" + surface;
}

// The message of loading `text` as o.toml (the path prefix removed), "" when it loads.
std::string object_error(const std::string& text) {
  TempDir dir;
  const std::filesystem::path path = dir.write("o.toml", text);
  try {
    load_object_spec(path);
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path.string(), 0), 0u) << what;
    return what.substr(path.string().size());
  }
  return "";
}

const std::string kSphere = "center = [0, 0, 0]\nradius = 40\n";

TEST(ObjectLimits, TheGoodSphereLoads) { EXPECT_EQ(object_error(sphere_object("", kSphere)), ""); }

TEST(ObjectLimits, FarCentreIsRefused) {
  // A centre at 1e200 mm gave contacts at (0,0,0) with a zero normal.
  EXPECT_EQ(object_error(sphere_object("", "center = [1e200, 0, 0]\nradius = 40\n")),
            ":4: field 'surface.center[0]': must be in [-1e+06, 1e+06], got 1e+200 "
            "(docs/input-limits.md)");
}

TEST(ObjectLimits, RadiusOutsideOneNanometreToOneKilometreIsRefused) {
  EXPECT_EQ(object_error(sphere_object("", "center = [0, 0, 0]\nradius = 1e308\n")),
            ":5: field 'surface.radius': must be in [1e-06, 1e+06], got 1e+308 "
            "(docs/input-limits.md)");
  EXPECT_NE(object_error(sphere_object("", "center = [0, 0, 0]\nradius = 1e-9\n"))
                .find("field 'surface.radius': must be in [1e-06, 1e+06]"),
            std::string::npos);
  EXPECT_EQ(object_error(sphere_object("", "center = [0, 0, 0]\nradius = 1e6\n")), "");
  EXPECT_EQ(object_error(sphere_object("", "center = [0, 0, 0]\nradius = 1e-6\n")), "");
}

TEST(ObjectLimits, DenormalTorqueScaleIsRefused) {
  // 1e-320 made every grasp "not in force closure".
  EXPECT_EQ(object_error(sphere_object("torque_scale = 1e-320\n", kSphere)),
            ":2: field 'torque_scale': must be in [1e-06, 1e+06], got 9.99989e-321 "
            "(docs/input-limits.md)");
}

TEST(ObjectLimits, MassesGravityAndSitesBeyondTheirLimitsAreRefused) {
  EXPECT_NE(object_error("mass_g = 1e300\n[surface]\ntype = \"sphere\"\n" + kSphere)
                .find(":1: field 'mass_g': must be in [0, 1e+09]"),
            std::string::npos);
  EXPECT_NE(object_error(sphere_object("g = 1e100\n", kSphere))
                .find(":2: field 'g': must be in [0, 10000]"),
            std::string::npos);
  EXPECT_NE(object_error(sphere_object("torque_reference = [0, 0, -1e7]\n", kSphere))
                .find(":2: field 'torque_reference[2]': must be in [-1e+06, 1e+06]"),
            std::string::npos);
  EXPECT_NE(object_error(sphere_object("", kSphere + "[sites]\nbin = [1e300, 0, 0]\n"))
                .find(":7: field 'sites.bin[0]': must be in [-1e+06, 1e+06]"),
            std::string::npos);
  EXPECT_NE(object_error(sphere_object("", kSphere + "[disturbances.D]\nmasses = [{position = "
                                                     "[0, 0, 0], mass_g = 1e300}]\n"))
                .find(":7: field 'disturbances.D.masses[0].mass_g': must be in [0, 1e+09]"),
            std::string::npos);
}

TEST(ObjectLimits, MeshScaleAndScaledVerticesAreBounded) {
  TempDir dir;
  dir.write("tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::filesystem::path object = dir.write(
      "m.toml", "mass_g = 1\n[surface]\ntype = \"mesh\"\npath = \"tet.obj\"\nscale = 1e300\n");
  try {
    load_object_spec(object);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), object.string() +
                                         ":5: field 'surface.scale': must be in [1e-06, 1e+06], "
                                         "got 1e+300 (docs/input-limits.md)");
  }
  try {
    load_obj_mesh(dir.file("tet.obj"), 2e6);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.file("tet.obj").string() +
                                         ": vertex 2 is beyond +-1e6 mm after scaling "
                                         "(docs/input-limits.md)");
  }
}

std::string marker_error(const std::string& text) {
  TempDir dir;
  const std::filesystem::path path = dir.write("m.csv", text);
  try {
    read_marker_csv(path);
  } catch (const InputError& e) {
    return std::string(e.what()).substr(path.string().size());
  }
  return "";
}

TEST(MarkerLimits, FarMarkerIsRefusedWithLineAndField) {
  EXPECT_EQ(marker_error("grasp,finger,mx,my,mz\ng,thumb,0,-1e200,0\n"),
            ":2: field 'my': coordinate '-1e200' must be in [-1e+06, 1e+06], got -1e+200 "
            "(docs/input-limits.md)");
  EXPECT_EQ(marker_error("grasp,finger,mx,my,mz\ng,thumb,0,-1e6,0\n"), "");
}

TEST(MarkerLimits, AGraspOfMoreThan64MarkersIsRefused) {
  std::string text = "grasp,finger,mx,my,mz\n";
  for (int i = 0; i < 64; ++i) text += "g,f" + std::to_string(i) + ",1,0,0\n";
  EXPECT_EQ(marker_error(text), "");
  text += "g,f64,1,0,0\n";
  EXPECT_EQ(marker_error(text),
            ":66: field 'finger': grasp 'g' has more than 64 markers (the most contacts a grasp "
            "may have)");
}

TEST(MarkerLimits, DirectoryUtf16AndNulBytesAreNamed) {
  TempDir dir;
  try {
    read_marker_csv(dir.path());
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.path().string() + ": cannot open marker file: it is a directory, not a file");
  }
  EXPECT_EQ(marker_error(std::string("\xFE\xFF\0g\0r", 6)),
            ": marker file is UTF-16 (byte-order mark FE FF): UTF-16 is not supported, save it "
            "as UTF-8");
  EXPECT_EQ(marker_error(std::string("g\0r\0a\0", 6)),
            ":1: NUL byte at column 2: the file is binary or UTF-16 (save it as UTF-8 text)");
  // A UTF-8 byte-order mark is accepted.
  EXPECT_EQ(marker_error("\xEF\xBB\xBFgrasp,finger,mx,my,mz\ng,thumb,1,0,0\n"), "");
}

TEST(MarkerLimits, UnknownHeaderNamesAreQuotedEscapedAndCut) {
  EXPECT_EQ(marker_error("grasp,finger,mx,my,mz,\x1b[2J" + std::string(100, 'c') + "\n"),
            ":1: field '\\x1B[2J" + std::string(56, 'c') +
                "...' (104 bytes): unknown column (expected grasp,finger,mx,my,mz)");
}

}  // namespace
}  // namespace gwsweep
