// End to end: `gwsweep eval --object O.toml --trials T.csv`. Each trial is one row with its id,
// its factors and q_w_applied; the metrics are exactly those of the same markers given as a
// markers file; bad input names the file, line and column.

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gwsweep::cli_test;

const std::string kSource = GWSWEEP_SOURCE_DIR;
const std::string kApparatus = kSource + "/examples/objects/reference_apparatus.toml";
const std::string kTrials = kSource + "/examples/trials/tiny_trials.csv";
const std::string kModel = "--model sfc --torsion-length 5 --space slice";

class EvalTrialsCli : public TempDirTest {
 protected:
  Result run(const std::string& args) { return run_gwsweep(args, dir_); }

  // The trials file rewritten as a markers file (grasp,finger,mx,my,mz): same markers, same ids.
  std::string as_markers_file() {
    std::ostringstream out;
    out << "grasp,finger,mx,my,mz\n";
    bool header = true;
    for (const std::string& line : lines_of(file_bytes(kTrials))) {
      if (line.empty() || line[0] == '#') continue;
      if (header) {
        header = false;
        continue;
      }
      const std::vector<std::string> f = fields_of(line);
      out << f[0] << ',' << f[1] << ',' << f[2] << ',' << f[3] << ',' << f[4] << '\n';
    }
    return write("markers.csv", out.str());
  }
};

TEST_F(EvalTrialsCli, MetricsEqualThoseOfTheSameMarkers) {
  const Result trials = run("eval --object " + quoted(kApparatus) + " --trials " + quoted(kTrials) +
                            " " + kModel + " --disturbance all");
  ASSERT_EQ(trials.status, 0) << trials.err;
  const Result markers = run("eval --object " + quoted(kApparatus) + " --markers " +
                             quoted(as_markers_file()) + " " + kModel + " --disturbance all");
  ASSERT_EQ(markers.status, 0) << markers.err;
  const auto t = table_of(trials.out);
  const auto m = table_of(markers.out);
  ASSERT_EQ(t.size(), 8u);
  ASSERT_EQ(m.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i].at("trial"), m[i].at("grasp"));
    // Every column the markers table has, except its id, is the same text (17 digits).
    for (const auto& [column, value] : m[i]) {
      if (column == "grasp") continue;
      EXPECT_EQ(t[i].at(column), value) << "trial " << t[i].at("trial") << " column " << column;
    }
  }
}

TEST_F(EvalTrialsCli, FactorsAndTheAppliedDisturbanceComeWithEachTrial) {
  const Result r = run("eval --object " + quoted(kApparatus) + " --trials " + quoted(kTrials) +
                       " " + kModel + " --disturbance all");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> header = fields_of(lines_of(r.out)[0]);
  const std::vector<std::string> expected_start = {
      "trial",       "subject",      "condition", "block", "position_in_block",
      "disturbance", "force_closure"};
  ASSERT_GE(header.size(), expected_start.size());
  EXPECT_EQ(std::vector<std::string>(header.begin(), header.begin() + 7), expected_start);
  const auto rows = table_of(r.out);
  EXPECT_EQ(rows[0].at("subject"), "S01");
  EXPECT_EQ(rows[2].at("condition"), "random");
  for (const auto& row : rows) {
    // q_w_applied is the Q_w column of the trial's own disturbance, digit for digit.
    EXPECT_EQ(row.at("q_w_applied"), row.at("q_w_" + row.at("disturbance"))) << row.at("trial");
  }
}

TEST_F(EvalTrialsCli, TheAppliedDisturbanceIsEvaluatedEvenWithoutItsColumn) {
  const Result all = run("eval --object " + quoted(kApparatus) + " --trials " + quoted(kTrials) +
                         " " + kModel + " --disturbance all");
  const Result one = run("eval --object " + quoted(kApparatus) + " --trials " + quoted(kTrials) +
                         " " + kModel + " --disturbance D2");
  ASSERT_EQ(one.status, 0) << one.err;
  const auto a = table_of(all.out);
  const auto o = table_of(one.out);
  ASSERT_EQ(a.size(), o.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(o[i].count("q_w_D1"), 0u);
    EXPECT_EQ(o[i].at("q_w_applied"), a[i].at("q_w_applied"));
    EXPECT_EQ(o[i].at("q_w_D2"), a[i].at("q_w_D2"));
  }
}

TEST_F(EvalTrialsCli, AnotherFactorCanNameTheAppliedDisturbance) {
  std::string text = file_bytes(kTrials);
  // Rename the column: without --applied there is then no q_w_applied.
  const std::size_t at = text.find(",disturbance\n");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 13, ",lifted\n");
  const std::string renamed = write("renamed.csv", text);
  Result r = run("eval --object " + quoted(kApparatus) + " --trials " + quoted(renamed));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(table_of(r.out)[0].count("q_w_applied"), 0u);
  r = run("eval --object " + quoted(kApparatus) + " --trials " + quoted(renamed) +
          " --applied lifted");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(table_of(r.out)[0].count("q_w_applied"), 1u);
}

TEST_F(EvalTrialsCli, BadInputNamesTheFileLineAndColumn) {
  const std::string unknown =
      write("unknown.csv",
            "trial,finger,mx,my,mz,disturbance\nt1,thumb,-44,0,-5,D9\nt1,index,22,38,-5,D9\n");
  Result r = run("eval --object " + quoted(kApparatus) + " --trials " + quoted(unknown));
  EXPECT_EQ(r.status, kExitInputData);
  EXPECT_NE(r.err.find(unknown + ":2: field 'disturbance': 'D9'"), std::string::npos) << r.err;

  const std::string missing = write("missing.csv",
                                    "trial,finger,mx,my,mz\nt1,thumb,-44,0,-5\nt1,index,22,38,-5\n"
                                    "t2,thumb,-44,0,-5\n");
  r = run("eval --object " + quoted(kApparatus) + " --trials " + quoted(missing));
  EXPECT_EQ(r.status, kExitInputData);
  EXPECT_NE(r.err.find(missing + ":4: field 'finger'"), std::string::npos) << r.err;

  r = run("eval --object " + quoted(kApparatus) + " --trials " + quoted(kTrials) +
          " --applied nope");
  EXPECT_EQ(r.status, kExitInputData);
  EXPECT_EQ(r.err,
            "gwsweep: error: " + kTrials + ": field 'nope': no such factor column (--applied)\n");
}

TEST_F(EvalTrialsCli, SourcesAreExclusive) {
  Result r = run("eval --object " + quoted(kApparatus) + " --trials " + quoted(kTrials) +
                 " --markers " + quoted(kTrials));
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_EQ(r.err, "gwsweep: error: give --markers or --trials, not both\n");
  r = run("eval --trials " + quoted(kTrials));
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_EQ(r.err,
            "gwsweep: error: --trials needs --object OBJECT.toml (the surface to project on)\n");
  r = run("eval --object " + quoted(kApparatus) + " --markers " + quoted(kTrials) + " --applied x");
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_EQ(r.err, "gwsweep: error: --applied needs --trials\n");
}

}  // namespace
