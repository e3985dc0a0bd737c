// End-to-end tests of `gwsweep eval --norm`: the L-infinity columns and values on the bundled
// tripods (docs/semantics.md section 10), and the options that do not go with it.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/cli_test_support.hpp"

namespace {

using namespace gwsweep::cli_test;

const std::string kExample = std::string(GWSWEEP_SOURCE_DIR) + "/examples/grasps/tripod_sphere.csv";
// The README's command: a 200 g weight and a 50 N*mm twist about z.
const std::string kOptions =
    "--torque-scale 40 --disturbance 0,0,-1.962,0,0,0 --disturbance 0,0,0,0,0,50";

class EvalNormCli : public TempDirTest {
 protected:
  Result run(const std::string& args) { return run_gwsweep(args, dir_); }
};

TEST_F(EvalNormCli, LinfHasItsOwnColumns) {
  const Result r = run("eval " + quoted(kExample) + " " + kOptions + " --norm linf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(lines_of(r.out).at(0), "grasp,force_closure,q_eps_linf,q_w_linf_0,q_w_linf_1");
  // --norm l1 is the default, with the old columns.
  const Result l1 = run("eval " + quoted(kExample) + " " + kOptions + " --norm l1");
  const Result plain = run("eval " + quoted(kExample) + " " + kOptions);
  ASSERT_EQ(l1.status, 0) << l1.err;
  EXPECT_EQ(l1.out, plain.out);
  EXPECT_EQ(lines_of(l1.out).at(0), "grasp,force_closure,q_eps,q_eps_signed,n_facets,q_w_0,q_w_1");
}

// The equatorial tripod shares the weight and the twist equally between its three fingers, so
// the strongest finger pushes a third of the L1 total (1.962 / 0.5 / 3 and 50 / (40 * 0.5) / 3);
// the antipodal pair shares the weight between two; the tripod at latitude 30 degrees cannot push
// up at all under either norm.
TEST_F(EvalNormCli, TheExampleGraspsShareTheLoadAsThePhysicsSays) {
  const Result linf = run("eval " + quoted(kExample) + " " + kOptions + " --norm linf");
  const Result l1 = run("eval " + quoted(kExample) + " " + kOptions);
  ASSERT_EQ(linf.status, 0) << linf.err;
  ASSERT_EQ(l1.status, 0) << l1.err;
  const auto rows = table_of(linf.out);
  const auto ref = table_of(l1.out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].at("grasp"), "equator_tripod");
  EXPECT_EQ(rows[0].at("force_closure"), "1");
  EXPECT_NEAR(number(rows[0].at("q_w_linf_0")), 1.962 / 0.5 / 3, 1e-12);
  EXPECT_NEAR(number(rows[0].at("q_w_linf_0")), number(ref[0].at("q_w_0")) / 3, 1e-12);
  EXPECT_NEAR(number(rows[0].at("q_w_linf_1")), 50.0 / (40 * 0.5) / 3, 1e-12);
  // L1 GWS inside the L-infinity GWS inside 3 times the L1 GWS.
  const double q_eps = number(rows[0].at("q_eps_linf"));
  EXPECT_GE(q_eps, number(ref[0].at("q_eps")));
  EXPECT_LE(q_eps, 3 * number(ref[0].at("q_eps")));
  EXPECT_EQ(rows[1].at("grasp"), "lat30_tripod");
  EXPECT_EQ(rows[1].at("force_closure"), "0");
  EXPECT_EQ(rows[1].at("q_w_linf_0"), "inf");
  EXPECT_EQ(rows[2].at("grasp"), "antipodal_pair");
  EXPECT_EQ(rows[2].at("force_closure"), "0");
  EXPECT_EQ(rows[2].at("q_eps_linf"), "0");
  EXPECT_NEAR(number(rows[2].at("q_w_linf_0")), 1.962 / 0.5 / 2, 1e-12);
}

TEST_F(EvalNormCli, EverySpaceAndModelRunsUnderLinf) {
  for (const std::string options :
       {"--space slice", "--space projection", "--space projection --free fx,fy,fz",
        "--model frictionless", "--model sfc --torsion-length 2"}) {
    const Result r = run("eval " + quoted(kExample) + " " + kOptions + " --norm linf " + options);
    ASSERT_EQ(r.status, 0) << options << ": " << r.err;
    EXPECT_EQ(table_of(r.out).size(), 3u) << options;
  }
}

TEST_F(EvalNormCli, BadNormAndOptionsThatDoNotApplyAreRefused) {
  expect_eval_failure(quoted(kExample) + " " + kOptions + " --norm l2", kExitUsage, ".*--norm.*");
  expect_eval_failure(quoted(kExample) + " " + kOptions + " --norm linf --no-facet-count",
                      kExitUsage, ".*--no-facet-count applies only to --norm l1.*");
}

}  // namespace
