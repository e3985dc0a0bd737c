// End-to-end tests of `gwsweep eval --object OBJECT.toml --markers MARKERS.csv` on the bundled
// reference apparatus (analytic sphere) and rounded box (Embree mesh): named disturbances and
// their columns, the torque frame taken from the object file, the torque-free configuration, the
// projected contact columns against the closed form (docs/semantics.md sections 6 and 7), and every
// kind of bad input: one stderr line naming the file, line and field (or the option), a non-zero
// exit status, and nothing written to --out.

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gwsweep::cli_test;

const std::string kSource = GWSWEEP_SOURCE_DIR;
const std::string kApparatus = kSource + "/examples/objects/reference_apparatus.toml";
const std::string kSphereMarkers = kSource + "/examples/markers/tripod_markers_sphere.csv";
const std::string kBox = kSource + "/examples/objects/rounded_box.toml";
const std::string kBoxMarkers = kSource + "/examples/markers/tripod_markers_box.csv";

// The apparatus (examples/objects/reference_apparatus.toml): sphere centre and radius, the
// torque reference (centre of the base) and the default torque scale |c - s| + r.
const double kSphereRadius = 40.0;
const double kDefaultApparatusRho = 100.0;
// Two 100 g weights: 0.2 kg * 9.81 m/s^2, straight down.
const std::string kTwoWeightsAtReference = "0,0,-1.962,0,0,0";
// The box's mass (examples/objects/rounded_box.toml), g.
const double kBoxMass = 70.0;
const std::vector<std::string> kFingers = {"thumb", "index", "middle"};
const std::vector<std::string> kContactSuffixes = {
    "x", "y", "z", "nx", "ny", "nz", "marker_distance"};

// Q_w agreement between two routes to the same wrench: the kernel's tolerances are 1e-9
// relative (kernels/tolerances.hpp); the routes differ by rounding only, so 1e-9 is ample.
constexpr double kQwRelativeTolerance = 1e-9;
// Projected coordinates are printed with 17 digits; the sphere's closed form recomputed here
// differs by rounding only.
constexpr double kClosedFormTolerance = 1e-12;
// The box's flat faces are at exact coordinates in rounded_box.obj (6 decimals); Embree's
// closest point is refined in double precision on the original vertices.
constexpr double kMeshTolerance = 1e-9;

std::string g17(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

void expect_qw_equal(const std::string& a, const std::string& b, const std::string& what) {
  if (a == "inf" || b == "inf") {
    EXPECT_EQ(a, b) << what;
    return;
  }
  const double x = number(a), y = number(b);
  EXPECT_NEAR(x, y, kQwRelativeTolerance * std::max(std::abs(x), std::abs(y))) << what;
}

struct Marker {
  std::string grasp, finger;
  double m[3];
};

// The markers of a marker file, read independently of the engine (comments and header skipped).
std::vector<Marker> read_markers(const std::string& path) {
  std::vector<Marker> markers;
  for (const std::string& line : lines_of(file_bytes(path))) {
    if (line.empty() || line[0] == '#' || line.rfind("grasp,", 0) == 0) continue;
    const std::vector<std::string> f = fields_of(line);
    markers.push_back({f.at(0), f.at(1), {number(f.at(2)), number(f.at(3)), number(f.at(4))}});
  }
  return markers;
}

class EvalObjectCli : public TempDirTest {
 protected:
  Result run(const std::string& args) { return run_gwsweep(args, dir_); }

  // `gwsweep eval --object OBJECT --markers MARKERS OPTIONS`, which must succeed quietly.
  std::string eval_ok(const std::string& object, const std::string& markers,
                      const std::string& options) {
    const Result r =
        run("eval --object " + quoted(object) + " --markers " + quoted(markers) + " " + options);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    return r.out;
  }

  // Runs `gwsweep eval ARGS --out OUT` and checks the failure contract (see
  // TempDirTest::expect_eval_failure).
  void expect_failure(const std::string& args, int status, const std::string& message_regex) {
    expect_eval_failure(args, status, message_regex);
  }

  // The object and markers given as paths, plus OPTIONS.
  static std::string object_args(const std::string& object, const std::string& markers,
                                 const std::string& options = "") {
    return "--object " + quoted(object) + " --markers " + quoted(markers) + " " + options;
  }
};

// ---- Named disturbances and their columns -----------------------------------------------------

TEST_F(EvalObjectCli, ColumnsAreMetricsThenQwThenContactsPerFinger) {
  const std::string out =
      eval_ok(kApparatus, kSphereMarkers,
              "--disturbance D1 --disturbance " + kTwoWeightsAtReference + " --disturbance D3");
  const std::vector<std::string> lines = lines_of(out);
  ASSERT_EQ(lines.size(), 5u) << out;
  std::string expected = "grasp,force_closure,q_eps,q_eps_signed,n_facets,q_w_D1,q_w_1,q_w_D3";
  for (const std::string& finger : kFingers)
    for (const std::string& suffix : kContactSuffixes) expected += "," + finger + "_" + suffix;
  EXPECT_EQ(lines[0], expected);
  for (std::size_t i = 1; i < lines.size(); ++i)
    EXPECT_EQ(fields_of(lines[i]).size(), fields_of(lines[0]).size()) << lines[i];
  const auto rows = table_of(out);
  EXPECT_EQ(rows[0].at("grasp"), "g01");
  EXPECT_EQ(rows[3].at("grasp"), "g04");
}

TEST_F(EvalObjectCli, AllIsEverySetInFileOrderWithTheSameValuesAsByName) {
  const auto all = table_of(eval_ok(kApparatus, kSphereMarkers, "--disturbance all"));
  const auto named = table_of(eval_ok(kApparatus, kSphereMarkers,
                                      "--disturbance D4 --disturbance D2 --disturbance D1 "
                                      "--disturbance D3"));
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(lines_of(eval_ok(kApparatus, kSphereMarkers, "--disturbance all"))
                .at(0)
                .find("n_facets,q_w_D1,q_w_D2,q_w_D3,q_w_D4,thumb_x"),
            std::string("grasp,force_closure,q_eps,q_eps_signed,").size());
  for (std::size_t i = 0; i < all.size(); ++i)
    for (const char* d : {"q_w_D1", "q_w_D2", "q_w_D3", "q_w_D4"})
      EXPECT_EQ(all[i].at(d), named[i].at(d)) << d;
}

TEST_F(EvalObjectCli, NumericDisturbancesAloneKeepIndexColumns) {
  const std::string out =
      eval_ok(kApparatus, kSphereMarkers,
              "--disturbance " + kTwoWeightsAtReference + " --disturbance 0,0,0,0,0,0");
  EXPECT_EQ(lines_of(out).at(0).find("n_facets,q_w_0,q_w_1,thumb_x"),
            std::string("grasp,force_closure,q_eps,q_eps_signed,").size());
  for (const auto& row : table_of(out)) EXPECT_EQ(row.at("q_w_1"), "0") << "Q_w = 0 for w = 0";
}

// D1 (bins 0 and 1) by hand: each 100 g weighs 0.981 N along -z at a bin q, torque about the base
// centre c = (0, 0, -60) is (q - c) x f = (-0.981 (q_y - c_y), 0.981 (q_x - c_x), 0). The named set
// and the same wrench typed as numbers must give the same Q_w.
TEST_F(EvalObjectCli, NamedDisturbanceIsTheHandComputedWrenchAboutTheBaseCentre) {
  const double f = 0.1 * 9.81;
  const double bin0[2] = {50, 0}, bin1[2] = {40.45085, 29.389263};
  const double tx = -f * bin0[1] - f * bin1[1];
  const double ty = f * bin0[0] + f * bin1[0];
  const std::string numeric = "0,0," + g17(-2 * f) + "," + g17(tx) + "," + g17(ty) + ",0";
  const auto rows =
      table_of(eval_ok(kApparatus, kSphereMarkers, "--disturbance D1 --disturbance " + numeric));
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) expect_qw_equal(row.at("q_w_D1"), row.at("q_w_1"), row.at("grasp"));
  EXPECT_TRUE(std::isfinite(number(rows[0].at("q_w_D1"))));
}

// D4 puts the two weights in opposite bins: zero net torque about the base centre, so it must be
// the same disturbance as the same 200 g placed at the base centre itself.
TEST_F(EvalObjectCli, TorqueFreeConfigurationEqualsTheWeightAtTheBaseCentre) {
  const auto rows = table_of(
      eval_ok(kApparatus, kSphereMarkers,
              "--disturbance D4 --disturbance " + kTwoWeightsAtReference + " --disturbance D1"));
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) expect_qw_equal(row.at("q_w_D4"), row.at("q_w_1"), row.at("grasp"));
  // The three lower grasps hold it; g04 (30-35 degrees above the equator) cannot lift it.
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(rows[i].at("force_closure"), "1");
    EXPECT_TRUE(std::isfinite(number(rows[i].at("q_w_D4")))) << rows[i].at("grasp");
    // The torque of D1 costs extra force: it is a different, harder disturbance.
    EXPECT_GT(number(rows[i].at("q_w_D1")), number(rows[i].at("q_w_D4"))) << rows[i].at("grasp");
  }
  EXPECT_EQ(rows[3].at("q_w_D4"), "inf");
}

// ---- The torque frame comes from the object file --------------------------------------------------

TEST_F(EvalObjectCli, TorqueFrameOverridesThatRepeatTheFileChangeNothing) {
  const std::string base = eval_ok(kApparatus, kSphereMarkers, "--disturbance all");
  EXPECT_EQ(eval_ok(kApparatus, kSphereMarkers,
                    "--disturbance all --ref 0,0,-60 --torque-scale " + g17(kDefaultApparatusRho)),
            base);
}

// rho only rescales the torque coordinates: Q_eps changes, Q_w (a force in N) does not.
TEST_F(EvalObjectCli, TorqueScaleOverrideChangesQepsButNotQw) {
  const auto base = table_of(eval_ok(kApparatus, kSphereMarkers, "--disturbance all"));
  const auto half =
      table_of(eval_ok(kApparatus, kSphereMarkers, "--disturbance all --torque-scale 50"));
  ASSERT_EQ(base.size(), half.size());
  EXPECT_NE(base[0].at("q_eps"), half[0].at("q_eps"));
  for (std::size_t i = 0; i < base.size(); ++i)
    for (const char* d : {"q_w_D1", "q_w_D2", "q_w_D3", "q_w_D4"})
      expect_qw_equal(base[i].at(d), half[i].at(d), base[i].at("grasp") + " " + d);
}

// ---- Contact columns ------------------------------------------------------------------------------

// docs/semantics.md section 7: p = s + r (m - s)/|m - s|, n = (s - p)/r, distance = | |m - s| - r |,
// with s = 0 and r = 40 for the apparatus.
TEST_F(EvalObjectCli, SphereContactsAreTheClosedFormProjection) {
  const auto rows = table_of(eval_ok(kApparatus, kSphereMarkers, "--disturbance D4"));
  const std::vector<Marker> markers = read_markers(kSphereMarkers);
  ASSERT_EQ(markers.size(), 12u);
  std::map<std::string, const std::map<std::string, std::string>*> by_grasp;
  for (const auto& row : rows) by_grasp[row.at("grasp")] = &row;
  for (const Marker& m : markers) {
    SCOPED_TRACE(m.grasp + " " + m.finger);
    const auto& row = *by_grasp.at(m.grasp);
    const double norm = std::sqrt(m.m[0] * m.m[0] + m.m[1] * m.m[1] + m.m[2] * m.m[2]);
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      const double p = kSphereRadius * m.m[k] / norm;
      EXPECT_NEAR(number(row.at(m.finger + "_" + axes[k])), p,
                  kClosedFormTolerance * kSphereRadius);
      EXPECT_NEAR(number(row.at(m.finger + "_n" + axes[k])), -p / kSphereRadius,
                  kClosedFormTolerance);
    }
    EXPECT_NEAR(number(row.at(m.finger + "_marker_distance")), std::abs(norm - kSphereRadius),
                kClosedFormTolerance * kSphereRadius);
  }
}

// Markers over the box's flat faces (60 x 40 x 30 mm, 8 mm rounding) project straight onto them.
TEST_F(EvalObjectCli, BoxContactsOnFlatFacesAreExact) {
  const auto rows = table_of(eval_ok(kBox, kBoxMarkers, "--disturbance all"));
  ASSERT_EQ(rows.size(), 4u);
  struct Expected {
    std::size_t row;
    std::string finger;
    double p[3], n[3], distance;
  };
  const Expected cases[] = {
      {0, "thumb", {0, -20, 3}, {0, 1, 0}, 4},    // marker (0, -24, 3) over the -y face
      {0, "index", {-12, 20, 4}, {0, -1, 0}, 4},  // marker (-12, 24, 4) over the +y face
      {2, "thumb", {-30, 0, 2}, {1, 0, 0}, 4},    // marker (-34, 0, 2) over the -x face
      {2, "middle", {30, 9, 3}, {-1, 0, 0}, 4},   // marker (34, 9, 3) over the +x face
  };
  const char* axes[3] = {"x", "y", "z"};
  for (const Expected& e : cases) {
    SCOPED_TRACE(rows[e.row].at("grasp") + " " + e.finger);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(number(rows[e.row].at(e.finger + "_" + axes[k])), e.p[k], kMeshTolerance);
      EXPECT_NEAR(number(rows[e.row].at(e.finger + "_n" + axes[k])), e.n[k], kMeshTolerance);
    }
    EXPECT_NEAR(number(rows[e.row].at(e.finger + "_marker_distance")), e.distance, kMeshTolerance);
  }
  // Every contact: a unit inward normal and a contact inside the box's bounding box.
  for (const auto& row : rows)
    for (const std::string& finger : kFingers) {
      const double nx = number(row.at(finger + "_nx")), ny = number(row.at(finger + "_ny")),
                   nz = number(row.at(finger + "_nz"));
      EXPECT_NEAR(std::sqrt(nx * nx + ny * ny + nz * nz), 1.0, kMeshTolerance);
      EXPECT_LE(std::abs(number(row.at(finger + "_x"))), 30 + kMeshTolerance);
      EXPECT_LE(std::abs(number(row.at(finger + "_y"))), 20 + kMeshTolerance);
      EXPECT_LE(std::abs(number(row.at(finger + "_z"))), 15 + kMeshTolerance);
      EXPECT_GT(number(row.at(finger + "_marker_distance")), 0.0);
    }
}

// The box's torque reference defaults to its centre of mass, so its own weight has no torque.
TEST_F(EvalObjectCli, BoxOwnWeightIsAPureForceAboutItsCentreOfMass) {
  const auto rows =
      table_of(eval_ok(kBox, kBoxMarkers,
                       "--disturbance own_weight --disturbance 0,0," +
                           g17(-kBoxMass / 1000 * 9.81) + ",0,0,0 --disturbance hanging_100g"));
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("force_closure"), "1") << row.at("grasp");
    expect_qw_equal(row.at("q_w_own_weight"), row.at("q_w_1"), row.at("grasp"));
    // 100 g more on the hook directly below the centre of mass: more force, still no torque.
    EXPECT_GT(number(row.at("q_w_hanging_100g")), number(row.at("q_w_own_weight")));
  }
}

// Fingers are matched by name: a grasp may list them in another order.
TEST_F(EvalObjectCli, FingersInAnotherOrderFillTheSameColumns) {
  const std::string markers = write("m.csv",
                                    "grasp,finger,mx,my,mz\n"
                                    "a,thumb,-44,0,0\na,index,44,0,1\na,middle,44,0,-1\n"
                                    "b,middle,44,0,-1\nb,thumb,-44,0,0\nb,index,44,0,1\n");
  const auto rows = table_of(eval_ok(kApparatus, markers, "--disturbance D4"));
  ASSERT_EQ(rows.size(), 2u);
  // The contact columns are identical; the metrics see the contacts in another order, which
  // changes them by rounding only.
  for (const auto& [column, value] : rows[0]) {
    if (column == "grasp") continue;
    if (column.rfind("q_", 0) == 0)
      expect_qw_equal(rows[1].at(column), value, column);
    else
      EXPECT_EQ(rows[1].at(column), value) << column;
  }
  EXPECT_EQ(rows[1].at("thumb_x"), "-40");
  EXPECT_EQ(rows[1].at("thumb_nx"), "1");
  EXPECT_EQ(rows[1].at("thumb_ny"), "0") << "-0 prints as 0";
}

TEST_F(EvalObjectCli, OutFileHoldsExactlyWhatStdoutGets) {
  const std::string to_stdout = eval_ok(kBox, kBoxMarkers, "--disturbance all");
  const fs::path out = dir_ / "box.csv";
  EXPECT_EQ(eval_ok(kBox, kBoxMarkers, "--disturbance all --out " + quoted(out.string())), "");
  EXPECT_EQ(file_bytes(out), to_stdout);
}

// ---- Bad command lines: exit status 2 ------------------------------------------------------------

TEST_F(EvalObjectCli, UnknownDisturbanceNameListsTheKnownOnes) {
  expect_failure(object_args(kApparatus, kSphereMarkers, "--disturbance D9"), kExitUsage,
                 "--disturbance: unknown disturbance 'D9' in " + literal(kApparatus) +
                     " \\(known: D1, D2, D3, D4, or all\\)");
}

TEST_F(EvalObjectCli, DisturbanceNamesNeedAnObject) {
  const std::string grasps = kSource + "/examples/grasps/tripod_sphere.csv";
  expect_failure(quoted(grasps) + " --torque-scale 40 --disturbance D1", kExitUsage,
                 "--disturbance: 'D1' is not FX,FY,FZ,TX,TY,TZ; names .*need --object.*");
  expect_failure(quoted(grasps) + " --torque-scale 40 --disturbance all", kExitUsage,
                 "--disturbance: 'all' .*need --object.*");
}

TEST_F(EvalObjectCli, RepeatedDisturbanceIsRejected) {
  expect_failure(object_args(kApparatus, kSphereMarkers, "--disturbance D1 --disturbance D1"),
                 kExitUsage, "--disturbance: 'D1' is given more than once .*q_w_D1.*");
  expect_failure(object_args(kApparatus, kSphereMarkers, "--disturbance all --disturbance D2"),
                 kExitUsage, "--disturbance: 'D2' is given more than once .*");
}

TEST_F(EvalObjectCli, AllNeedsDisturbanceSets) {
  const std::string object = write("plain.toml",
                                   "mass_g = 10\n[surface]\ntype = \"sphere\"\n"
                                   "center = [0, 0, 0]\nradius = 40\n");
  expect_failure(object_args(object, kSphereMarkers, "--disturbance all"), kExitUsage,
                 "--disturbance all: " + literal(object) + " defines no disturbance sets");
  expect_failure(object_args(object, kSphereMarkers, "--disturbance D1"), kExitUsage,
                 ".*unknown disturbance 'D1' .*\\(known: none: the file has no \\[disturbances\\], "
                 "or all\\)");
}

TEST_F(EvalObjectCli, MalformedNumericDisturbanceStillNamesTheOption) {
  expect_failure(object_args(kApparatus, kSphereMarkers, "--disturbance 0,0,heavy,0,0,0"),
                 kExitUsage, "--disturbance: .*'heavy' is not a number.*");
  expect_failure(object_args(kApparatus, kSphereMarkers, "--disturbance 5"), kExitUsage,
                 "--disturbance: expected 6 .*");
}

TEST_F(EvalObjectCli, GraspSourcesAreExclusiveAndComplete) {
  const std::string grasps = kSource + "/examples/grasps/tripod_sphere.csv";
  expect_failure("--object " + quoted(kApparatus), kExitUsage, "--object needs --markers .*");
  expect_failure("--markers " + quoted(kSphereMarkers), kExitUsage, "--markers needs --object .*");
  expect_failure(quoted(grasps) + " " + object_args(kApparatus, kSphereMarkers), kExitUsage,
                 "GRASPS.csv cannot be combined with --object/--markers/--trials: .*");
  expect_failure(quoted(grasps) + " --markers " + quoted(kSphereMarkers), kExitUsage,
                 "GRASPS.csv cannot be combined .*");
  expect_failure("--disturbance D1", kExitUsage,
                 "GRASPS.csv is required, or --object OBJECT.toml --markers MARKERS.csv instead");
}

TEST_F(EvalObjectCli, BadOverridesNameTheOption) {
  expect_failure(object_args(kApparatus, kSphereMarkers, "--torque-scale 0"), kExitUsage,
                 "--torque-scale: .*must be in \\[1e-06, 1e\\+06\\], got 0.*");
  expect_failure(object_args(kApparatus, kSphereMarkers, "--ref 1,2"), kExitUsage,
                 "--ref: expected 3 .*");
}

// ---- Bad files: exit status 1, FILE:LINE: field 'NAME' -----------------------------------------

TEST_F(EvalObjectCli, MarkerAtTheSphereCentre) {
  const std::string markers = write("centre.csv",
                                    "grasp,finger,mx,my,mz\n"
                                    "g,thumb,-44,0,0\ng,index,0,0,0\n");
  expect_failure(object_args(kApparatus, markers), kExitInputData,
                 literal(markers) +
                     ":3: field 'mx': marker of finger 'index' in grasp 'g' is at "
                     "the sphere centre.*");
}

TEST_F(EvalObjectCli, DifferentFingerSetsNameTheGraspAndLine) {
  const std::string extra = write("extra.csv",
                                  "grasp,finger,mx,my,mz\n"
                                  "a,thumb,-44,0,0\na,index,44,0,1\n"
                                  "b,thumb,-44,0,0\nb,ring,44,0,1\n");
  expect_failure(object_args(kApparatus, extra), kExitInputData,
                 literal(extra) +
                     ":5: field 'finger': grasp 'b' has finger 'ring': every grasp "
                     "needs the same fingers.*'a' has thumb, index\\)");
  const std::string missing = write("missing.csv",
                                    "grasp,finger,mx,my,mz\n"
                                    "a,thumb,-44,0,0\na,index,44,0,1\n"
                                    "# b lacks its index finger\n"
                                    "b,thumb,-44,0,0\n");
  expect_failure(object_args(kApparatus, missing), kExitInputData,
                 literal(missing) + ":5: field 'finger': grasp 'b' has no finger 'index': .*");
}

TEST_F(EvalObjectCli, BadMarkerFile) {
  const std::string header = write("header.csv", "grasp,finger,mx,my\ng,thumb,1,2\n");
  expect_failure(object_args(kApparatus, header), kExitInputData,
                 literal(header) + ":1: field 'mz': .*");
  const std::string text = write("text.csv", "grasp,finger,mx,my,mz\ng,thumb,1,two,3\n");
  expect_failure(object_args(kApparatus, text), kExitInputData,
                 literal(text) + ":2: field 'my': .*");
  const std::string absent = (dir_ / "absent.csv").string();
  expect_failure(object_args(kApparatus, absent), kExitInputData, literal(absent) + ": .*");
}

TEST_F(EvalObjectCli, MissingObjectFile) {
  const std::string absent = (dir_ / "absent.toml").string();
  expect_failure(object_args(absent, kSphereMarkers), kExitInputData,
                 literal(absent) + ": cannot open object file: no such file");
}

TEST_F(EvalObjectCli, UnreadableMesh) {
  const std::string object =
      write("nomesh.toml", "mass_g = 10\n[surface]\ntype = \"mesh\"\npath = \"missing.obj\"\n");
  expect_failure(
      object_args(object, kBoxMarkers), kExitInputData,
      literal(object) +
          ":4: field 'surface.path': .*missing\\.obj.*cannot open mesh file: no such file");
}

TEST_F(EvalObjectCli, OpenMeshWithoutCentreOfMass) {
  write("open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string object =
      write("open.toml", "mass_g = 10\n[surface]\ntype = \"mesh\"\npath = \"open.obj\"\n");
  expect_failure(object_args(object, kBoxMarkers), kExitInputData,
                 literal(object) + ":4: field 'surface.path': .*not closed.*center_of_mass");
}

TEST_F(EvalObjectCli, MalformedObjectKeys) {
  const std::string typo = write("typo.toml",
                                 "mass_g = 10\ntorque_scael = 40\n[surface]\ntype = \"sphere\"\n"
                                 "center = [0, 0, 0]\nradius = 40\n");
  expect_failure(object_args(typo, kSphereMarkers), kExitInputData,
                 literal(typo) + ":2: field 'torque_scael': .*");
  const std::string radius = write("radius.toml",
                                   "mass_g = 10\n[surface]\ntype = \"sphere\"\n"
                                   "center = [0, 0, 0]\nradius = -4\n");
  expect_failure(object_args(radius, kSphereMarkers), kExitInputData,
                 literal(radius) + ":5: field 'surface.radius': .*");
  const std::string site = write("site.toml",
                                 "mass_g = 10\n[surface]\ntype = \"sphere\"\n"
                                 "center = [0, 0, 0]\nradius = 40\n[sites]\nbin0 = [1, 0, 0]\n"
                                 "[disturbances.D1]\nmasses = [{site = \"bin9\", mass_g = 100}]\n");
  expect_failure(object_args(site, kSphereMarkers, "--disturbance D1"), kExitInputData,
                 literal(site) +
                     ":9: field 'disturbances.D1.masses\\[0\\].site': unknown site "
                     "'bin9' \\(known: bin0\\)");
  const std::string syntax = write("syntax.toml", "mass_g = = 10\n");
  expect_failure(object_args(syntax, kSphereMarkers), kExitInputData,
                 literal(syntax) + ":1: invalid TOML: .*");
}

TEST_F(EvalObjectCli, HelpListsTheObjectOptions) {
  const Result r = run("eval --help");
  EXPECT_EQ(r.status, 0);
  for (const char* text : {"--object", "--markers", "OBJECT.toml", "MARKERS.csv", "NAME", "all"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
}

}  // namespace
