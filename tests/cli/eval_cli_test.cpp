// End-to-end tests of `gwsweep eval`: the built program runs on temporary files. Bad input of
// every kind must give a non-zero exit status, exactly one stderr line that names the file, line
// and field (or the option), and no output file. The bundled example must give physically
// meaningful values.

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gwsweep::cli_test;

const std::string kExample = std::string(GWSWEEP_SOURCE_DIR) + "/examples/grasps/tripod_sphere.csv";
// The bundled example's own command (examples/grasps/README.md): a 200 g mass under gravity.
const std::string kExampleOptions = "--torque-scale 40 --disturbance 0,0,-1.962,0,0,0";
constexpr const char* kHeader = "grasp,x,y,z,nx,ny,nz\n";
constexpr const char* kGoodRow = "g,40,0,0,-1,0,0\n";

// Q_w of the example's weight on the equator tripod and on the antipodal pair: each unit normal
// force buys at most mu = 0.5 N of vertical friction (the 8-edge cone has a vertical edge for these
// horizontal normals), and both grasps can push up with zero net torque, so Q_w = 1.962 / 0.5.
constexpr double kExampleWeightQw = 1.962 / 0.5;
// The kernel's tolerances are 1e-9 relative (kernels/tolerances.hpp); allow a little more.
constexpr double kQwRelativeTolerance = 1e-8;

class EvalCli : public TempDirTest {
 protected:
  std::string write_grasps(const std::string& name, const std::string& text) {
    return write(name, text);
  }

  // Runs `gwsweep ARGS` (ARGS already shell-quoted) and captures its exit status and output.
  Result run(const std::string& args) { return run_gwsweep(args, dir_); }

  // Runs `gwsweep eval GRASPS OPTIONS --out OUT` and checks the failure contract (see
  // TempDirTest::expect_eval_failure).
  void expect_failure(const std::string& grasps, const std::string& options, int status,
                      const std::string& message_regex) {
    expect_eval_failure(quoted(grasps) + " " + options, status, message_regex);
  }

  // A bad grasps file: exit status 1 and an error naming FILE:LINE: field 'FIELD'.
  void expect_data_error(const std::string& text, const std::string& location_and_field) {
    const std::string grasps = write_grasps("grasps.csv", text);
    expect_failure(grasps, "--torque-scale 40", kExitInputData,
                   literal(grasps) + literal(location_and_field) + ".*");
  }

  // A bad command line: exit status 2 and an error matching `message_regex`.
  void expect_usage_error(const std::string& options, const std::string& message_regex) {
    expect_failure(kExample, options, kExitUsage, message_regex);
  }
};

// ---- The bundled example --------------------------------------------------------------------

TEST_F(EvalCli, ExamplePrintsOneRowPerGraspWithTheHeader) {
  const Result r = run("eval " + quoted(kExample) + " " + kExampleOptions);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 4u) << r.out;
  EXPECT_EQ(lines[0], "grasp,force_closure,q_eps,q_eps_signed,n_facets,q_w_0");
  EXPECT_EQ(lines[1].rfind("equator_tripod,", 0), 0u);
  EXPECT_EQ(lines[2].rfind("lat30_tripod,", 0), 0u);
  EXPECT_EQ(lines[3].rfind("antipodal_pair,", 0), 0u);
}

TEST_F(EvalCli, OneQwColumnPerDisturbanceInOrder) {
  const Result r =
      run("eval " + quoted(kExample) +
          " --torque-scale 40 --disturbance 0,0,-1.962,0,0,0 --disturbance=0,0,0,0,0,0 "
          "--disturbance -1,0,0,0,0,0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines_of(r.out).at(0),
            "grasp,force_closure,q_eps,q_eps_signed,n_facets,q_w_0,q_w_1,q_w_2");
  for (const auto& row : table_of(r.out)) EXPECT_EQ(row.at("q_w_1"), "0") << "Q_w = 0 for w = 0";
}

TEST_F(EvalCli, OutFileHoldsExactlyWhatStdoutGets) {
  const Result to_stdout = run("eval " + quoted(kExample) + " " + kExampleOptions);
  const fs::path out = dir_ / "result.csv";
  const Result to_file =
      run("eval " + quoted(kExample) + " " + kExampleOptions + " --out " + quoted(out.string()));
  ASSERT_EQ(to_file.status, 0) << to_file.err;
  EXPECT_EQ(to_file.out, "");
  EXPECT_EQ(to_file.err, "");
  EXPECT_EQ(file_bytes(out), to_stdout.out);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1)
      << "no temporary file is left next to --out";
}

// `-` reads the grasps CSV from standard input, e.g. a pipe from another program: the same rows
// as from the file; its errors name "standard input" with the line; a grasp id that reappears
// is caught in a pipe too (by its hash: the pipe cannot be read again).
TEST_F(EvalCli, DashReadsAPipe) {
  const Result from_file = run("eval " + quoted(kExample) + " " + kExampleOptions);
  const Result from_pipe = gwsweep::testing_support::run_command(
      "cat " + quoted(kExample) + " | " + quoted(GWSWEEP_BINARY) + " eval - " + kExampleOptions +
          " --threads 2",
      dir_);
  ASSERT_EQ(from_pipe.status, 0) << from_pipe.err;
  EXPECT_EQ(from_pipe.out, from_file.out);

  const std::string repeated = write_grasps(
      "repeated.csv", std::string(kHeader) + "a,40,0,0,-1,0,0\nb,40,0,0,-1,0,0\na,0,40,0,0,-1,0\n");
  const Result bad = gwsweep::testing_support::run_command(
      "cat " + quoted(repeated) + " | " + quoted(GWSWEEP_BINARY) + " eval - --torque-scale 40",
      dir_);
  EXPECT_EQ(bad.status, kExitInputData);
  EXPECT_TRUE(std::regex_search(bad.err, std::regex("^gwsweep: error: standard input:4: .*'a'")))
      << bad.err;
  const Result empty = gwsweep::testing_support::run_command(
      quoted(GWSWEEP_BINARY) + " eval - --torque-scale 40 </dev/null", dir_);
  EXPECT_EQ(empty.status, kExitInputData);
  EXPECT_NE(empty.err.find("standard input: empty file"), std::string::npos) << empty.err;
}

TEST_F(EvalCli, EveryModelAndSpaceRuns) {
  for (const std::string options :
       {"--model frictionless", "--model pcwf --edges 4 --mu 0.3", "--model sfc --torsion-length 2",
        "--model sfc --torsion-length 2 --sampling graspit", "--space slice",
        "--space slice --free fx,fy,fz --slice-at 0,0,0.01", "--space projection --free fx,fy,fz",
        "--ref 0,0,-40"}) {
    const Result r = run("eval " + quoted(kExample) + " " + kExampleOptions + " " + options);
    EXPECT_EQ(r.status, 0) << options << ": " << r.err;
    EXPECT_EQ(lines_of(r.out).size(), 4u) << options;
  }
}

TEST_F(EvalCli, PerContactMuColumnOverridesMuOption) {
  const std::string with_column = write_grasps("mu.csv",
                                               "grasp,x,y,z,nx,ny,nz,mu\n"
                                               "g,40,0,0,-1,0,0,0.5\n"
                                               "g,-40,0,0,1,0,0,0.5\n");
  const std::string without = write_grasps("nomu.csv",
                                           "grasp,x,y,z,nx,ny,nz\n"
                                           "g,40,0,0,-1,0,0\n"
                                           "g,-40,0,0,1,0,0\n");
  const Result a = run("eval " + quoted(with_column) + " --torque-scale 40 --mu 0.9");
  const Result b = run("eval " + quoted(without) + " --torque-scale 40 --mu 0.5");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

// ---- Physically meaningful values (docs/semantics.md section 4) ---------------------------------------

TEST_F(EvalCli, ExampleValuesMatchThePhysics) {
  const Result r = run("eval " + quoted(kExample) + " " + kExampleOptions);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = table_of(r.out);
  ASSERT_EQ(rows.size(), 3u);
  const auto& equator = rows[0];
  const auto& lat30 = rows[1];
  const auto& antipodal = rows[2];

  // (a) The equator tripod is in force closure and holds the weight with the minimum force.
  EXPECT_EQ(equator.at("force_closure"), "1");
  EXPECT_GT(number(equator.at("q_eps")), 0.0);
  EXPECT_EQ(equator.at("q_eps"), equator.at("q_eps_signed"));
  EXPECT_GT(number(equator.at("n_facets")), 0.0);
  const double qw_equator = number(equator.at("q_w_0"));
  EXPECT_TRUE(std::isfinite(qw_equator));
  EXPECT_NEAR(qw_equator, kExampleWeightQw, kQwRelativeTolerance * kExampleWeightQw);

  // (b) On the upper hemisphere every friction cone points down (30 deg below horizontal, and
  // atan(0.5) < 30 deg): the tripod cannot push up, so no force closure and the weight wins.
  EXPECT_EQ(lat30.at("force_closure"), "0");
  EXPECT_EQ(lat30.at("q_eps"), "0");
  EXPECT_LT(number(lat30.at("q_eps_signed")), 0.0);
  EXPECT_EQ(lat30.at("q_w_0"), "inf");

  // (c) Two point contacts with friction cannot resist torque about the line joining them: the
  // wrench set is not full-dimensional (q_eps = q_eps_signed = 0), yet Q_w for the weight is
  // finite, as the LP definition says.
  EXPECT_EQ(antipodal.at("force_closure"), "0");
  EXPECT_EQ(antipodal.at("q_eps"), "0");
  EXPECT_EQ(antipodal.at("q_eps_signed"), "0");
  EXPECT_EQ(antipodal.at("n_facets"), "0");
  EXPECT_NEAR(number(antipodal.at("q_w_0")), kExampleWeightQw,
              kQwRelativeTolerance * kExampleWeightQw);
}

// --no-facet-count: n_facets is -1 on full-dimensional hulls (0 stays 0), every other column the
// same up to rounding (only the facets the metrics read are built; within 1e-9 relative).
TEST_F(EvalCli, NoFacetCountChangesOnlyTheFacetColumn) {
  const Result counted = run("eval " + quoted(kExample) + " " + kExampleOptions);
  const Result uncounted =
      run("eval " + quoted(kExample) + " " + kExampleOptions + " --no-facet-count");
  ASSERT_EQ(counted.status, 0) << counted.err;
  ASSERT_EQ(uncounted.status, 0) << uncounted.err;
  const auto a = table_of(counted.out), b = table_of(uncounted.out);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (const auto& [column, value] : a[i]) {
      const std::string& other = b[i].at(column);
      if (column == "n_facets") {
        EXPECT_EQ(other, value == "0" ? "0" : "-1") << "row " << i;
      } else if (column == "grasp" || column == "force_closure" || value == "inf") {
        EXPECT_EQ(other, value) << column << " row " << i;
      } else {
        EXPECT_NEAR(number(other), number(value), 1e-9 * std::max(1.0, std::abs(number(value))))
            << column << " row " << i;
      }
    }
  }
  EXPECT_EQ(b[0].at("n_facets"), "-1");  // the equator tripod: full-dimensional, not counted
}

TEST_F(EvalCli, MoreFrictionLetsTheUpperTripodHoldTheWeight) {
  const Result r = run("eval " + quoted(kExample) + " " + kExampleOptions + " --mu 0.7");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lat30 = table_of(r.out).at(1);
  EXPECT_EQ(lat30.at("force_closure"), "1");
  EXPECT_GT(number(lat30.at("q_eps")), 0.0);
  EXPECT_TRUE(std::isfinite(number(lat30.at("q_w_0"))));
}

// ---- Bad grasps files: exit status 1, FILE:LINE: field 'NAME' ----------------------------------

TEST_F(EvalCli, MissingColumn) {
  expect_data_error("grasp,x,y,z,nx,ny\ng,40,0,0,-1,0\n", ":1: field 'nz': ");
}

TEST_F(EvalCli, UnknownColumn) {
  expect_data_error("grasp,x,y,z,nx,ny,nz,force\ng,40,0,0,-1,0,0,1\n",
                    ":1: field 'column 8': 'force' is an unknown column");
}

TEST_F(EvalCli, NonNumericField) {
  expect_data_error(std::string(kHeader) + kGoodRow + "g,40,zero,0,-1,0,0\n", ":3: field 'y': ");
}

TEST_F(EvalCli, NanField) {
  expect_data_error(std::string(kHeader) + "g,40,0,NaN,-1,0,0\n", ":2: field 'z': ");
}

TEST_F(EvalCli, ZeroNormal) {
  expect_data_error(std::string(kHeader) + "g,40,0,0,0,0,0\n", ":2: field 'nx,ny,nz': ");
}

TEST_F(EvalCli, NegativeMu) {
  expect_data_error("grasp,x,y,z,nx,ny,nz,mu\ng,40,0,0,-1,0,0,-0.5\n", ":2: field 'mu': ");
}

TEST_F(EvalCli, WrongFieldCount) {
  expect_data_error(std::string(kHeader) + "g,40,0,0,-1,0\n", ":2: field 'nz': ");
}

TEST_F(EvalCli, NonContiguousGrasp) {
  expect_data_error(std::string(kHeader) + kGoodRow + "h,40,0,0,-1,0,0\n" + kGoodRow,
                    ":4: field 'grasp': ");
}

// A grasp without contacts cannot be written in this format; the nearest case is no grasps.
TEST_F(EvalCli, EmptyFile) { expect_data_error("", ": empty file"); }

TEST_F(EvalCli, HeaderOnly) { expect_data_error(kHeader, ": no grasps"); }

TEST_F(EvalCli, MissingGraspsFile) {
  const std::string missing = (dir_ / "missing.csv").string();
  expect_failure(missing, "--torque-scale 40", kExitInputData,
                 literal(missing) + ": cannot open grasps file: no such file");
}

TEST_F(EvalCli, UnwritableOutIsAnError) {
  const std::string out = (dir_ / "no_such_dir" / "out.csv").string();
  const Result r =
      run("eval " + quoted(kExample) + " " + kExampleOptions + " --out " + quoted(out));
  EXPECT_EQ(r.status, kExitInputData);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("gwsweep: error: " + out + ": cannot write: ", 0), 0u) << r.err;
}

// ---- Bad command lines: exit status 2, the option named --------------------------------------

TEST_F(EvalCli, UnknownOption) { expect_usage_error("--torque-scale 40 --bogus 3", ".*--bogus.*"); }

TEST_F(EvalCli, MissingTorqueScaleIsExplained) {
  expect_usage_error("--mu 0.5", "--torque-scale is required: .*rho.*mm.*max radius.*");
}

TEST_F(EvalCli, MalformedDisturbance) {
  expect_usage_error("--torque-scale 40 --disturbance 0,0,-1.962,0,0",
                     "--disturbance: expected 6 .*");
  expect_usage_error("--torque-scale 40 --disturbance 0,0,-1.962,0,0,0,0",
                     "--disturbance: expected 6 .*");
  expect_usage_error("--torque-scale 40 --disturbance 0,0,heavy,0,0,0",
                     "--disturbance: .*'heavy' is not a number.*");
  expect_usage_error("--torque-scale 40 --disturbance 0,0,inf,0,0,0",
                     "--disturbance: .*not finite.*");
  expect_usage_error("--torque-scale 40 --disturbance 0,,0,0,0,0", "--disturbance: .*");
}

TEST_F(EvalCli, BadOptionValuesNameTheOption) {
  expect_usage_error("--torque-scale 0",
                     "--torque-scale: .*must be in \\[1e-06, 1e\\+06\\], got 0.*");
  expect_usage_error("--torque-scale -40", "--torque-scale: .*");
  expect_usage_error("--torque-scale forty", "--torque-scale: .*not a number.*");
  expect_usage_error("--torque-scale 40 --mu -0.1", "--mu: .*must be in \\[0, 1000\\], got -0.1.*");
  expect_usage_error("--torque-scale 40 --mu nan", "--mu: .*not finite.*");
  expect_usage_error("--torque-scale 40 --edges 2", "--edges: '2' must be in \\[3, 256\\]");
  expect_usage_error("--torque-scale 40 --edges 8.5", "--edges: .*not an integer.*");
  expect_usage_error("--torque-scale 40 --model soft", "--model: .*");
  expect_usage_error("--torque-scale 40 --model sfc --torsion-length -1", "--torsion-length: .*");
  expect_usage_error("--torque-scale 40 --model sfc --sampling exact", "--sampling: .*");
  expect_usage_error("--torque-scale 40 --ref 1,2", "--ref: expected 3 .*");
  expect_usage_error("--torque-scale 40 --space 3d", "--space: .*");
  expect_usage_error("--torque-scale 40 --space slice --free fx,fx,tz", "--free: .*differ.*");
  expect_usage_error("--torque-scale 40 --space slice --free fx,wz,tz", "--free: .*'wz'.*");
  expect_usage_error("--torque-scale 40 --space slice --slice-at 0,0", "--slice-at: expected 3 .*");
}

TEST_F(EvalCli, OptionsThatDoNotApplyAreRejected) {
  expect_usage_error("--torque-scale 40 --model sfc --edges 4", "--edges applies only to .*");
  expect_usage_error("--torque-scale 40 --torsion-length 2", "--torsion-length applies only to .*");
  expect_usage_error("--torque-scale 40 --sampling graspit", "--sampling applies only to .*");
  expect_usage_error("--torque-scale 40 --free fx,fy,fz", "--free applies only to .*");
  expect_usage_error("--torque-scale 40 --space projection --slice-at 1,0,0",
                     "--slice-at applies only to .*");
}

TEST_F(EvalCli, MissingGraspsArgument) {
  const Result r = run("eval --torque-scale 40");
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_EQ(r.err,
            "gwsweep: error: GRASPS.csv is required, or --object OBJECT.toml --markers "
            "MARKERS.csv instead\n");
}

TEST_F(EvalCli, NoSubcommand) {
  const Result r = run("");
  EXPECT_EQ(r.status, kExitUsage);
  ASSERT_EQ(lines_of(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("gwsweep: error: ", 0), 0u);
}

// ---- --version and --help --------------------------------------------------------------------

TEST_F(EvalCli, VersionPrintsTheProjectVersion) {
  const Result r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(std::regex_match(r.out, std::regex("gwsweep [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << r.out;
  EXPECT_EQ(r.err, "");
}

TEST_F(EvalCli, HelpListsTheSubcommandAndItsOptions) {
  const Result top = run("--help");
  EXPECT_EQ(top.status, 0);
  EXPECT_NE(top.out.find("eval"), std::string::npos);
  const Result eval = run("eval --help");
  EXPECT_EQ(eval.status, 0);
  for (const char* option :
       {"--model", "--mu", "--edges", "--torsion-length", "--sampling", "--ref", "--torque-scale",
        "--space", "--free", "--slice-at", "--disturbance", "--out"})
    EXPECT_NE(eval.out.find(option), std::string::npos) << option;
}

}  // namespace
