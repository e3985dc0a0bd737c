// End-to-end tests of `gwsweep eval --disturbance-set` (docs/cli.md, docs/semantics.md section
// 11): a set's three columns are the reduction of its members' Q_w, which the same run prints as
// plain --disturbance columns, bit for bit, in both norms; the object file's sets and sites; and
// one error line (exit status 2, nothing written) for each kind of bad set.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "tests/support/cli_test_support.hpp"

namespace {

using namespace gwsweep::cli_test;

const std::string kSource = GWSWEEP_SOURCE_DIR;
const std::string kGrasps = kSource + "/examples/grasps/tripod_sphere.csv";
const std::string kApparatus = kSource + "/examples/objects/reference_apparatus.toml";
const std::string kMarkers = kSource + "/examples/markers/tripod_markers_sphere.csv";
const std::string kWeight = "0,0,-1.962,0,0,0", kTwist = "0,0,0,0,0,50",
                  kPush = "1,0.5,-0.5,0,10,0";

class EvalSetsCli : public TempDirTest {
 protected:
  Result run(const std::string& args) { return run_gwsweep(args, dir_); }
};

// max, finite share and 1 / max of the row's plain Q_w columns `first`.. `first + n - 1`.
void expect_set_columns(const std::map<std::string, std::string>& row, const std::string& q_w,
                        int first, int n, const std::string& set, const std::string& infix) {
  double worst = 0;
  int resisted = 0;
  for (int k = first; k < first + n; ++k) {
    const double q = number(row.at(q_w + std::to_string(k)));
    worst = std::max(worst, q);
    resisted += std::isfinite(q);
  }
  EXPECT_EQ(number(row.at("q_w_worst" + infix + set)), worst) << row.at("grasp");
  EXPECT_EQ(number(row.at("resisted_fraction" + infix + set)), double(resisted) / n);
  EXPECT_EQ(number(row.at("tws_scale" + infix + set)), std::isinf(worst) ? 0.0 : 1.0 / worst);
}

TEST_F(EvalSetsCli, SetColumnsReduceTheMembersQwInBothNorms) {
  for (const std::string norm : {"l1", "linf"}) {
    const std::string q_w = norm == "l1" ? "q_w_" : "q_w_linf_";
    const std::string infix = norm == "l1" ? "_" : "_linf_";
    const Result r =
        run("eval " + quoted(kGrasps) + " --torque-scale 40 --norm " + norm + " --disturbance " +
            kWeight + " --disturbance " + kTwist + " --disturbance " + kPush +
            " --disturbance-set 'list:" + kWeight + ";" + kTwist +
            "' --disturbance-set 'polytope:" + kWeight + ";" + kTwist + ";" + kPush + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string header = lines_of(r.out).at(0);
    EXPECT_NE(header.find(q_w + "2,q_w_worst" + infix + "0,resisted_fraction" + infix +
                          "0,tws_scale" + infix + "0,q_w_worst" + infix + "1"),
              std::string::npos)
        << header;
    const auto rows = table_of(r.out);
    ASSERT_EQ(rows.size(), 3u);
    for (const auto& row : rows) {
      expect_set_columns(row, q_w, 0, 2, "0", infix);
      expect_set_columns(row, q_w, 0, 3, "1", infix);
    }
    // The equatorial tripod resists both (worst: the weight, 3.924 N in L1); the tripod at
    // latitude 30 degrees cannot lift, so its scale is 0.
    EXPECT_EQ(rows[0].at("resisted_fraction" + infix + "0"), "1");
    EXPECT_EQ(rows[1].at("tws_scale" + infix + "1"), "0");
    if (norm == "l1") {
      EXPECT_NEAR(number(rows[0].at("q_w_worst_0")), 3.924, 1e-12);
    }
  }
}

TEST_F(EvalSetsCli, ObjectSetsAndCombinationsOfItsSites) {
  const std::string object =
      write("object.toml", file_bytes(kApparatus) +
                               "\n[disturbance_sets.pairs]\nkind = \"combinations\"\n"
                               "sites = [\"bin0\", \"bin1\", \"bin5\"]\ncount = 2\nmass_g = 100\n");
  // The three pairs as separate disturbances: bins 0+1 is the object's D1, 0+5 is D4.
  const std::string extra =
      write("extra.toml", file_bytes(object) +
                              "\n[disturbances.P15]\nmasses = [{site = \"bin1\", mass_g = 100}, "
                              "{site = \"bin5\", mass_g = 100}]\n");
  const Result r =
      run("eval --object " + quoted(extra) + " --markers " + quoted(kMarkers) +
          " --disturbance D1 --disturbance D4 --disturbance P15"
          " --disturbance-set pairs --disturbance-set combinations:2:100:bin0,bin1,bin5");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = table_of(r.out);
  ASSERT_GE(rows.size(), 2u);
  for (const auto& row : rows) {
    double worst = 0;
    int resisted = 0;
    for (const char* d : {"q_w_D1", "q_w_D4", "q_w_P15"}) {
      worst = std::max(worst, number(row.at(d)));
      resisted += std::isfinite(number(row.at(d)));
    }
    for (const std::string set : {"pairs", "1"}) {
      EXPECT_EQ(number(row.at("q_w_worst_" + set)), worst) << row.at("grasp") << " " << set;
      EXPECT_EQ(number(row.at("resisted_fraction_" + set)), resisted / 3.0);
    }
  }
}

TEST_F(EvalSetsCli, BadSetsAreOneUsageError) {
  const std::string base = quoted(kGrasps) + " --torque-scale 40 --disturbance-set ";
  expect_eval_failure(base + "list:", kExitUsage,
                      ".*--disturbance-set 'list:': the set is empty: give at least one wrench");
  expect_eval_failure(base + "'list:0,0,-1,0,0,0;0,0,nan,0,0,0'", kExitUsage,
                      ".*--disturbance-set .*: member 1 '0,0,nan,0,0,0' is not 6 finite numbers.*");
  expect_eval_failure(base + "polytope:0,0,-1,0,0", kExitUsage,
                      ".*member 0 '0,0,-1,0,0' is not 6 finite numbers.*");
  expect_eval_failure(base + "polytope:0,0,-1,0,0,2e12", kExitUsage,
                      ".*member 0: component 5 must be within \\+-1e\\+12");
  expect_eval_failure(base + "cone:0,0,-1,0,0,0", kExitUsage, ".*unknown kind 'cone'.*");
  expect_eval_failure(base + "pairs", kExitUsage,
                      ".*'pairs': names of the object's disturbance sets need --object.*");
  expect_eval_failure(base + "combinations:1:100:bin0", kExitUsage,
                      ".*combinations of sites need --object OBJECT.toml");
  std::string big = "list:0,0,-1,0,0,0";
  for (int i = 0; i < 4096; ++i) big += ";0,0,-1,0,0,0";
  expect_eval_failure(base + gwsweep::cli_test::quoted(big), kExitUsage,
                      ".*: 4097 members, more than 4096 \\(the most a set may have\\)");
}

TEST_F(EvalSetsCli, BadSitesAndCountsNameTheObject) {
  const std::string base =
      "--object " + quoted(kApparatus) + " --markers " + quoted(kMarkers) + " --disturbance-set ";
  expect_eval_failure(base + "combinations:3:100:bin0,bin1", kExitUsage,
                      ".*COUNT must be in \\[1, 2\\] \\(the number of sites\\), got 3");
  expect_eval_failure(base + "combinations:1:100:bin0,bin42", kExitUsage,
                      ".*unknown site 'bin42' in .*reference_apparatus.toml");
  expect_eval_failure(base + "combinations:1:0:bin0", kExitUsage,
                      ".*MASS_G must be in \\(0, 1e\\+09\\] g");
  expect_eval_failure(base + "nosuchset", kExitUsage,
                      ".*'nosuchset': no such set in .*reference_apparatus.toml \\(known: two_weights\\)");
}

}  // namespace
