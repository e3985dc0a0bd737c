// End-to-end tests of inputs at the edges (hardening items 10 to 12): numbers beyond the
// documented limits (docs/input-limits.md) refused before any work with the option or the file,
// line and field; values at the limits giving finite, correct answers (never NaN); and paths
// that are not regular files (a directory, a symbolic link loop) refused with a message that
// names the path and says what it is.

#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gwsweep::cli_test;

const std::string kSource = GWSWEEP_SOURCE_DIR;
const std::string kTripods = kSource + "/examples/grasps/tripod_sphere.csv";
const std::string kApparatus = kSource + "/examples/objects/reference_apparatus.toml";
const std::string kSphereMarkers = kSource + "/examples/markers/tripod_markers_sphere.csv";

class InputEdgesCli : public TempDirTest {
 protected:
  // `eval` of the bundled tripods with a torque scale, plus `extra` (already shell-quoted).
  static std::string tripod_args(const std::string& extra) {
    return quoted(kTripods) + " --torque-scale 40 " + extra;
  }
  static std::string object_args(const std::string& object, const std::string& markers) {
    return "--object " + quoted(object) + " --markers " + quoted(markers);
  }
};

TEST_F(InputEdgesCli, MuBeyondItsLimitIsRefusedAsAnOption) {
  // mu >= ~1e154 used to report the equatorial tripod as not in force closure (mu^2 overflows).
  expect_eval_failure(tripod_args("--mu 1e154"), kExitUsage,
                      "--mu: '1e154' must be in \\[0, 1000\\], got 1e\\+154 .*");
}

TEST_F(InputEdgesCli, MuAtItsLimitKeepsTheEquatorialTripodInForceClosure) {
  const Result r = run_gwsweep("eval " + tripod_args("--mu 1000"), dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = table_of(r.out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].at("grasp"), "equator_tripod");
  EXPECT_EQ(rows[0].at("force_closure"), "1");
  EXPECT_GT(number(rows[0].at("q_eps")), 0.0);
}

TEST_F(InputEdgesCli, TinyTorqueScaleIsRefusedAsAnOption) {
  // 1e-320 made every grasp "not in force closure" (its reciprocal is infinite).
  expect_eval_failure(quoted(kTripods) + " --torque-scale 1e-320", kExitUsage,
                      "--torque-scale: '1e-320' must be in \\[1e-06, 1e\\+06\\].*");
}

TEST_F(InputEdgesCli, HugeDisturbanceIsRefusedAndTheLargestAllowedGivesAFiniteQw) {
  // 1e155 printed Q_w = nan.
  expect_eval_failure(tripod_args("--disturbance 1e155,0,0,0,0,0"), kExitUsage,
                      "--disturbance: number 1 of FX,FY,FZ,TX,TY,TZ: '1e155' must be in "
                      "\\[-1e\\+12, 1e\\+12\\].*");
  const Result r =
      run_gwsweep("eval " + tripod_args("--mu 0.5 --disturbance 0,0,-1e12,0,0,0"), dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  const auto rows = table_of(r.out);
  ASSERT_EQ(rows.size(), 3u);
  // The equatorial tripod holds a weight W with W / mu (README): exactly scaled up to 1e12 N.
  EXPECT_NEAR(number(rows[0].at("q_w_0")), 2e12, 2e12 * 1e-9);
}

TEST_F(InputEdgesCli, ReferencePointBeyondTheCoordinateLimitIsRefused) {
  expect_eval_failure(tripod_args("--ref 1e200,0,0"), kExitUsage,
                      "--ref: number 1 of X,Y,Z: '1e200' must be in \\[-1e\\+06, 1e\\+06\\].*");
}

TEST_F(InputEdgesCli, HugeSphereRadiusIsBlamedOnTheObjectFileNotTheMarkers) {
  const std::string object = write("huge.toml",
                                   "mass_g = 10\n[surface]\ntype = \"sphere\"\n"
                                   "center = [0, 0, 0]\nradius = 1e308\n");
  expect_eval_failure(object_args(object, kSphereMarkers), kExitInputData,
                      literal(object) +
                          ":5: field 'surface.radius': must be in \\[1e-06, "
                          "1e\\+06\\], got 1e\\+308 .*");
}

TEST_F(InputEdgesCli, FarMarkerIsRefusedWithItsLineAndColumn) {
  // A marker at 1e200 mm gave a contact at (0,0,0) with a zero normal.
  const std::string markers = write("far.csv", "grasp,finger,mx,my,mz\ng,thumb,1e200,0,0\n");
  expect_eval_failure(object_args(kApparatus, markers), kExitInputData,
                      literal(markers) +
                          ":2: field 'mx': coordinate '1e200' must be in "
                          "\\[-1e\\+06, 1e\\+06\\].*");
}

TEST_F(InputEdgesCli, DirectoryAsObjectOrMarkersIsNamedAsADirectory) {
  const fs::path sub = dir_ / "a_directory";
  fs::create_directory(sub);
  expect_eval_failure(object_args(sub.string(), kSphereMarkers), kExitInputData,
                      literal(sub.string()) +
                          ": cannot open object file: it is a directory, "
                          "not a file");
  expect_eval_failure(object_args(kApparatus, sub.string()), kExitInputData,
                      literal(sub.string()) +
                          ": cannot open marker file: it is a directory, "
                          "not a file");
}

TEST_F(InputEdgesCli, SymbolicLinkLoopIsNamedAsSuch) {
  const fs::path loop = dir_ / "loop.csv";
  fs::create_symlink(loop, loop);  // a link to itself
  expect_eval_failure(object_args(kApparatus, loop.string()), kExitInputData,
                      literal(loop.string()) +
                          ": cannot open marker file: too many levels of "
                          "symbolic links \\(a symbolic link loop\\?\\)");
}

TEST_F(InputEdgesCli, HugeUnknownHeaderIsEchoedShortAndEscaped) {
  std::string header = "grasp,finger,mx,my,mz,\x1b[31m";
  header += std::string(10 << 20, 'h');
  const std::string markers = write("wide.csv", header + "\ng,thumb,1,0,0,1\n");
  const Result r = run_gwsweep("eval " + object_args(kApparatus, markers), dir_);
  EXPECT_EQ(r.status, kExitInputData);
  EXPECT_LT(r.err.size(), 400u) << "the message must not echo the whole header";
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << "an escape byte reached the terminal";
  EXPECT_NE(r.err.find("field '\\x1B[31mhhh"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("...' (10485765 bytes): unknown column"), std::string::npos) << r.err;
}

TEST_F(InputEdgesCli, Utf16MarkersAreRefusedWithTheWholeMessage) {
  // UTF-16LE "grasp,...": every other byte is NUL, which used to cut the message short.
  std::string utf16 = "\xFF\xFE";
  for (char c : std::string("grasp,finger,mx,my,mz\ng,thumb,1,0,0\n")) {
    utf16 += c;
    utf16 += '\0';
  }
  const std::string markers = write("utf16.csv", utf16);
  expect_eval_failure(object_args(kApparatus, markers), kExitInputData,
                      literal(markers) +
                          ": marker file is UTF-16 \\(byte-order mark FF FE\\): "
                          "UTF-16 is not supported, save it as UTF-8");
}

}  // namespace
