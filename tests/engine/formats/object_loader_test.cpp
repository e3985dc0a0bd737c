// The object TOML loader: the bundled examples, defaults, and every kind of bad input giving one
// line that names the file, the line and the key path.

#include "engine/formats/object_loader.hpp"

#include <gtest/gtest.h>

#include "engine/formats/input_error.hpp"
#include "engine/geometry/mesh_mass_properties.hpp"
#include "tests/support/test_meshes.hpp"

namespace gwsweep {
namespace {

constexpr double kExact = 1e-12;

// Starts with a newline: appended after one line, its [surface] header is line 3.
const char* const kSphereSurface = R"(
[surface]
type = "sphere"
center = [1, 2, 3]
radius = 40
)";

// Loads `text` written as o.toml (beside any files already in `dir`); returns the error message,
// or "" when it loaded.
std::string load_error(const std::filesystem::path& dir, const std::string& text) {
  const auto path = testing::write_file(dir, "o.toml", text);
  try {
    load_object_spec(path);
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
    EXPECT_NE(what.find((dir / "o.toml").string()), std::string::npos) << what;
    return what;
  }
  return "";
}

#define EXPECT_HAS(haystack, needle)                    \
  EXPECT_NE((haystack).find(needle), std::string::npos) \
      << "missing '" << (needle) << "' in: " << (haystack)

TEST(ObjectLoader, ReferenceApparatus) {
  const ObjectSpec o =
      load_object_spec(testing::source_path("examples/objects/reference_apparatus.toml"));
  ASSERT_EQ(o.surface.kind(), SurfaceKind::sphere);
  EXPECT_EQ(o.surface.sphere()->center, Vec3::Zero());
  EXPECT_EQ(o.surface.sphere()->radius, 40.0);
  EXPECT_EQ(o.mass_g, 300.0);
  EXPECT_EQ(o.center_of_mass, Vec3(0, 0, -35));
  EXPECT_EQ(o.torque_frame.reference, Vec3(0, 0, -60));
  EXPECT_NEAR(o.torque_frame.torque_scale, 100.0, kExact);
  EXPECT_EQ(o.gravity.direction, Vec3(0, 0, -1));
  EXPECT_EQ(o.gravity.g, 9.81);
  ASSERT_EQ(o.sites.size(), 10u);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(o.sites[k].name, "bin" + std::to_string(k));  // file order
    EXPECT_NEAR(o.sites[k].position.head<2>().norm(), 50.0, 1e-5);
    EXPECT_EQ(o.sites[k].position.z(), -60.0);
  }
  ASSERT_EQ(o.disturbances.size(), 4u);
  EXPECT_EQ(o.disturbances[3].name, "D4");
  EXPECT_EQ(o.disturbances[3].masses[1].site, "bin5");
  EXPECT_FALSE(o.disturbances[0].include_object_weight);
}

TEST(ObjectLoader, RoundedBoxMeshComputesCentreOfMass) {
  const ObjectSpec o = load_object_spec(testing::source_path("examples/objects/rounded_box.toml"));
  ASSERT_EQ(o.surface.kind(), SurfaceKind::mesh);
  EXPECT_EQ(o.mesh_path.filename(), "rounded_box.obj");
  EXPECT_LE(o.center_of_mass.norm(), 1e-6);
  EXPECT_EQ(o.torque_frame.reference, o.center_of_mass);
  EXPECT_NEAR(o.torque_frame.torque_scale,
              max_vertex_distance(o.surface.mesh_scene()->mesh(), o.center_of_mass), kExact);
  EXPECT_GT(o.torque_frame.torque_scale, 30.0);  // beyond the half length of the box
  EXPECT_LT(o.torque_frame.torque_scale, std::sqrt(30.0 * 30 + 20 * 20 + 15 * 15));
  ASSERT_EQ(o.disturbances.size(), 3u);
  EXPECT_TRUE(o.disturbances[0].include_object_weight);
}

TEST(ObjectLoader, SphereDefaults) {
  const std::filesystem::path dir = testing::scratch_dir();
  const ObjectSpec o = load_object_spec(testing::write_file(
      dir, "o.toml",
      std::string("mass_g = 10\n") + "gravity = [0, 2, 0]\ng = 3.5\n" + kSphereSurface));
  EXPECT_EQ(o.center_of_mass, Vec3(1, 2, 3));
  EXPECT_EQ(o.torque_frame.reference, Vec3(1, 2, 3));
  EXPECT_EQ(o.torque_frame.torque_scale, 40.0);
  EXPECT_EQ(o.gravity.direction, Vec3(0, 1, 0));  // normalised
  EXPECT_EQ(o.gravity.g, 3.5);
  EXPECT_TRUE(o.sites.empty());
  EXPECT_TRUE(o.disturbances.empty());
}

TEST(ObjectLoader, InwardMeshIsFlippedOutward) {
  const std::filesystem::path dir = testing::scratch_dir();
  TriangleMesh box = testing::make_box(Vec3(-1, -1, -1), Vec3(3, 1, 1));
  flip_orientation(box);
  testing::write_file(dir, "inward.obj", testing::obj_text(box));
  const auto path = testing::write_file(dir, "o.toml",
                                        "mass_g = 1\n[surface]\ntype = \"mesh\"\n"
                                        "path = \"inward.obj\"\nscale = 2\n");
  const ObjectSpec o = load_object_spec(path);
  EXPECT_LE((o.center_of_mass - Vec3(2, 0, 0)).norm(), kExact);
  const SurfacePoint hit = *o.surface.project(Vec3(10, 0, 0));  // outside the +x face at x = 6
  EXPECT_LE((hit.point - Vec3(6, 0, 0)).norm(), kExact);
  EXPECT_LE((hit.inward_normal - Vec3(-1, 0, 0)).norm(), kExact);
}

TEST(ObjectLoader, OpenMeshNeedsExplicitCentreOfMass) {
  const std::filesystem::path dir = testing::scratch_dir();
  TriangleMesh open = testing::make_box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  open.triangles.resize(10);  // drop the +x face
  testing::write_file(dir, "open.obj", testing::obj_text(open));
  const std::string mesh = "mass_g = 1\n[surface]\ntype = \"mesh\"\npath = \"open.obj\"\n";
  const std::string e = load_error(dir, mesh);
  EXPECT_HAS(e, "o.toml:4: field 'surface.path'");
  EXPECT_HAS(e, "open.obj");
  EXPECT_HAS(e, "is not closed");
  EXPECT_HAS(e, "give center_of_mass");
  EXPECT_EQ(load_error(dir, "center_of_mass = [0.5, 0.5, 0.5]\n" + mesh), "");
}

TEST(ObjectLoader, InconsistentlyWoundMeshIsAlwaysAnError) {
  const std::filesystem::path dir = testing::scratch_dir();
  TriangleMesh twisted = testing::make_box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  std::swap(twisted.triangles[5][1], twisted.triangles[5][2]);
  testing::write_file(dir, "twisted.obj", testing::obj_text(twisted));
  // Even with the centre of mass given: some face normals would point outward.
  const std::string e = load_error(dir,
                                   "mass_g = 1\ncenter_of_mass = [0.5, 0.5, 0.5]\n[surface]\n"
                                   "type = \"mesh\"\npath = \"twisted.obj\"\n");
  EXPECT_HAS(e, "o.toml:5: field 'surface.path'");
  EXPECT_HAS(e, "twisted.obj' is not consistently oriented");
}

TEST(ObjectLoader, MissingOrBadMeshFile) {
  const std::filesystem::path dir = testing::scratch_dir();
  const std::string missing =
      load_error(dir, "mass_g = 1\n[surface]\ntype = \"mesh\"\npath = \"nowhere.obj\"\n");
  EXPECT_HAS(missing, "o.toml:4: field 'surface.path'");
  EXPECT_HAS(missing, "nowhere.obj");
  EXPECT_HAS(missing, "cannot open mesh file");

  testing::write_file(dir, "flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n");
  const std::string flat =
      load_error(dir, "mass_g = 1\n[surface]\ntype = \"mesh\"\npath = \"flat.obj\"\n");
  EXPECT_HAS(flat, "field 'surface.path'");
  EXPECT_HAS(flat, "flat.obj");
  EXPECT_HAS(flat, "encloses no volume");
}

TEST(ObjectLoader, UnreadableOrMalformedToml) {
  const std::filesystem::path dir = testing::scratch_dir();
  try {
    load_object_spec(dir / "absent.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_HAS(std::string(e.what()), "absent.toml: cannot open object file");
  }
  const std::string syntax = load_error(dir, "mass_g = 1\n\nradius = = 4\n");
  EXPECT_HAS(syntax, "o.toml:3: invalid TOML");
  const std::string duplicate = load_error(dir, "mass_g = 1\nmass_g = 2\n");
  EXPECT_HAS(duplicate, "o.toml:2: invalid TOML");
}

TEST(ObjectLoader, UnknownKeys) {
  const std::filesystem::path dir = testing::scratch_dir();
  const std::string top = load_error(dir, std::string("mass_g = 1\nmass = 2\n") + kSphereSurface);
  EXPECT_HAS(top, "o.toml:2: field 'mass': unknown key (expected one of: name, mass_g");
  const std::string nested =
      load_error(dir, "mass_g = 1\n[surface]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nraduis = 4\n");
  EXPECT_HAS(nested, "o.toml:5: field 'surface.raduis': unknown key");
  const std::string wrong_type_key =
      load_error(dir, std::string("mass_g = 1\n") + kSphereSurface + "path = \"x.obj\"\n");
  EXPECT_HAS(wrong_type_key,
             "field 'surface.path': unknown key (expected one of: type, center, radius)");
  const std::string in_mass = load_error(dir, std::string("mass_g = 1\n") + kSphereSurface +
                                                  "[disturbances.D1]\n"
                                                  "masses = [{position = [0, 0, 0], mass_g = 1, "
                                                  "colour = \"red\"}]\n");
  EXPECT_HAS(in_mass, "o.toml:8: field 'disturbances.D1.masses[0].colour': unknown key");
}

TEST(ObjectLoader, MissingAndInvalidValues) {
  const std::filesystem::path dir = testing::scratch_dir();
  struct Case {
    std::string text, expected;
  };
  const std::string s = kSphereSurface;
  const Case cases[] = {
      {s, "field 'mass_g': missing required key"},
      {"mass_g = 1\n", "field 'surface': missing required key"},
      {"mass_g = -1\n" + s, "o.toml:1: field 'mass_g': must be in [0, 1e+09], got -1"},
      {"mass_g = \"heavy\"\n" + s, "o.toml:1: field 'mass_g': must be a number, got a string"},
      {"mass_g = nan\n" + s, "o.toml:1: field 'mass_g': must be finite"},
      {"mass_g = 1\n[surface]\ntype = \"sphere\"\ncenter = [0, 0, 0]\n",
       "o.toml:2: field 'surface.radius': missing required key"},
      {"mass_g = 1\n[surface]\ntype = \"sphere\"\ncenter = [0, 0]\nradius = 1\n",
       "o.toml:4: field 'surface.center': must be an array of 3 numbers, got 2 element(s)"},
      {"mass_g = 1\n[surface]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 0\n",
       "o.toml:5: field 'surface.radius': must be in [1e-06, 1e+06], got 0"},
      {"mass_g = 1\n[surface]\ntype = \"sphere\"\ncenter = [0, \"a\", 0]\nradius = 1\n",
       "o.toml:4: field 'surface.center[1]': must be a number"},
      {"mass_g = 1\n[surface]\ntype = \"cube\"\n",
       "o.toml:3: field 'surface.type': must be \"sphere\" or \"mesh\", got \"cube\""},
      {"mass_g = 1\ngravity = [0, 0, 0]\n" + s,
       "o.toml:2: field 'gravity': direction must not be the zero vector"},
      {"mass_g = 1\ntorque_scale = -3\n" + s,
       "o.toml:2: field 'torque_scale': must be in [1e-06, 1e+06], got -3"},
      {"mass_g = 1\n" + s + "[sites]\nbin0 = 5\n",
       "o.toml:8: field 'sites.bin0': must be an array of 3 numbers, got an integer"},
      {"mass_g = 1\n" + s + "[disturbances.D1]\ninclude_object_weight = true\n",
       "field 'disturbances.D1.masses': missing required key"},
      {"mass_g = 1\n" + s + "[disturbances.D1]\nmasses = []\n",
       "o.toml:8: field 'disturbances.D1.masses': is empty and include_object_weight is false"},
      {"mass_g = 1\n" + s + "[disturbances.D1]\nmasses = [{position = [0, 0, 0]}]\n",
       "o.toml:8: field 'disturbances.D1.masses[0].mass_g': missing required key"},
      {"mass_g = 1\n" + s + "[disturbances.D1]\nmasses = [{position = [0, 0, 0], mass_g = 0}]\n",
       "field 'disturbances.D1.masses[0].mass_g': must be > 0"},
      {"mass_g = 1\n" + s +
           "[sites]\na = [0, 0, 0]\n[disturbances.D1]\n"
           "masses = [{site = \"a\", position = [0, 0, 0], mass_g = 1}]\n",
       "o.toml:10: field 'disturbances.D1.masses[0]': needs exactly one of 'site' or 'position'"},
      {"mass_g = 1\n" + s + "[disturbances.D1]\nmasses = [{mass_g = 1}]\n",
       "field 'disturbances.D1.masses[0]': needs exactly one of 'site' or 'position'"},
      {"mass_g = 1\n" + s +
           "[disturbances.D1]\nmasses = [{site = \"a\", mass_g = 1}]\n"
           "include_object_weight = \"yes\"\n",
       "o.toml:9: field 'disturbances.D1.include_object_weight': must be true or false"},
      {"mass_g = 1\n" + s + "[disturbances]\nD1 = 3\n",
       "o.toml:8: field 'disturbances.D1': must be a table, got an integer"},
  };
  for (const Case& c : cases) EXPECT_HAS(load_error(dir, c.text), c.expected);
}

TEST(ObjectLoader, UnknownSiteNamesKnownSites) {
  const std::filesystem::path dir = testing::scratch_dir();
  const std::string e = load_error(dir, std::string("mass_g = 1\n") + kSphereSurface +
                                            "[sites]\nbin0 = [1, 0, 0]\nbin1 = [0, 1, 0]\n"
                                            "[disturbances.D1]\nmasses = [\n"
                                            "  {site = \"bin0\", mass_g = 100},\n"
                                            "  {site = \"bin12\", mass_g = 100},\n]\n");
  EXPECT_HAS(e,
             "o.toml:13: field 'disturbances.D1.masses[1].site': unknown site 'bin12' "
             "(known: bin0, bin1)");
}

TEST(ObjectLoader, ArrayOfTablesSyntaxForMasses) {
  const std::filesystem::path dir = testing::scratch_dir();
  const auto path = testing::write_file(dir, "o.toml",
                                        std::string("mass_g = 1\n") + kSphereSurface +
                                            "[[disturbances.D1.masses]]\n"
                                            "position = [0, 0, 0]\nmass_g = 5\n"
                                            "[[disturbances.D1.masses]]\n"
                                            "position = [1, 0, 0]\nmass_g = 7\n");
  const ObjectSpec o = load_object_spec(path);
  ASSERT_EQ(o.disturbances.size(), 1u);
  ASSERT_EQ(o.disturbances[0].masses.size(), 2u);
  EXPECT_EQ(o.disturbances[0].masses[1].mass_g, 7.0);
  EXPECT_TRUE(o.disturbances[0].masses[1].site.empty());
}

}  // namespace
}  // namespace gwsweep
