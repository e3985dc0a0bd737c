// run_analyses on hand-made results tables: every number checked against a hand computation;
// grid points, groups and filters select the rows they should; missing columns are clear errors.
// parse_analysis_spec: every malformed [analysis] is an error naming file, line and key.

#include "stats/trial_analyses.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/formats/input_error.hpp"

namespace gwsweep {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A results table: grid_point, grid_mu, trial, subject, condition, position, q, thumb contact.
struct Row {
  int grid;
  double mu;
  std::string trial, subject, condition;
  int position;
  double q;
  double x, y, z;
};

struct Table {
  TableSchema schema;
  RowBatch batch;
};

Table make_table(const std::vector<Row>& rows) {
  Table t;
  t.schema = {int32_column("grid_point", "", ""), double_column("grid_mu", "", ""),
              string_column("trial", ""),         string_column("subject", ""),
              string_column("condition", ""),     int32_column("position", "", ""),
              double_column("q", "N", "")};
  for (const char* c : {"thumb_x", "thumb_y", "thumb_z", "thumb_nx", "thumb_ny", "thumb_nz"})
    t.schema.push_back(double_column(c, "", ""));
  t.batch = RowBatch::for_schema(t.schema);
  for (const Row& r : rows) {
    t.batch.values<std::int32_t>(0).push_back(r.grid);
    t.batch.values<double>(1).push_back(r.mu);
    t.batch.values<std::string>(2).push_back(r.trial);
    t.batch.values<std::string>(3).push_back(r.subject);
    t.batch.values<std::string>(4).push_back(r.condition);
    t.batch.values<std::int32_t>(5).push_back(r.position);
    t.batch.values<double>(6).push_back(r.q);
    t.batch.values<double>(7).push_back(r.x);
    t.batch.values<double>(8).push_back(r.y);
    t.batch.values<double>(9).push_back(r.z);
    t.batch.values<double>(10).push_back(1.0);
    t.batch.values<double>(11).push_back(0.0);
    t.batch.values<double>(12).push_back(0.0);
  }
  return t;
}

AnalysisSpec spec_of(const std::string& analysis_toml) {
  return parse_analysis_spec("[analysis]\nresamples = 1000\npermutations = 1000\n" + analysis_toml,
                             "study.toml");
}

// Two subjects, two conditions, two replicates per trial, two grid points (the second with
// every q doubled).
std::vector<Row> two_by_two() {
  std::vector<Row> rows;
  for (int g = 0; g < 2; ++g) {
    const double scale = g == 0 ? 1.0 : 2.0;
    const double mu = g == 0 ? 0.5 : 1.0;
    int n = 0;
    for (const char* subject : {"S1", "S2"}) {
      for (const char* condition : {"random", "blocked"}) {
        for (int t = 1; t <= 3; ++t) {
          const std::string id = std::string(subject) + condition + std::to_string(t);
          const double base = (std::string(condition) == "blocked" ? 2.0 : 4.0) + 0.1 * t;
          for (int r = 0; r < 2; ++r)
            rows.push_back({g, mu, id, subject, condition, t, scale * (base + 0.01 * r),
                            static_cast<double>(n % 3), 0.0, 0.0});
          ++n;
        }
      }
    }
  }
  return rows;
}

TEST(TrialAnalyses, CompareEstimatesArePooledOverTheLevelsReplicates) {
  const Table t = make_table(two_by_two());
  const AnalysisReport report = run_analyses(
      spec_of("[[analysis.compare]]\nname = \"c\"\nmetric = \"q\"\nstatistic = \"mean\"\n"
              "factor = \"condition\"\na = \"random\"\nb = \"blocked\"\n"),
      t.schema, t.batch, 1);
  ASSERT_EQ(report.rows.size(), 2u);  // one per grid point, one group
  // Grid point 0: random values 4.1..4.3 (+0, +0.01), blocked 2.1..2.3, both subjects.
  const double mean_random = (4.1 + 4.2 + 4.3) / 3 + 0.005;
  const double mean_blocked = (2.1 + 2.2 + 2.3) / 3 + 0.005;
  const CompareResult& c0 = report.rows[0].compare;
  EXPECT_EQ(c0.trials_a, 6u);
  EXPECT_EQ(c0.trials_b, 6u);
  EXPECT_EQ(c0.replicates_a, 12u);
  EXPECT_NEAR(*c0.estimate_a, mean_random, 1e-12);
  EXPECT_NEAR(*c0.estimate_b, mean_blocked, 1e-12);
  EXPECT_NEAR(*c0.difference, mean_blocked - mean_random, 1e-12);
  EXPECT_TRUE(c0.defined);
  EXPECT_LT(c0.ci_high, 0.0);
  EXPECT_EQ(c0.verdict(), "holds");
  // Grid point 1 doubles every value: the difference doubles.
  EXPECT_NEAR(*report.rows[1].compare.difference, 2 * (mean_blocked - mean_random), 1e-12);
  EXPECT_EQ(report.grid_columns, std::vector<std::string>{"grid_mu"});
  EXPECT_EQ(report.grid_points[1].values, std::vector<double>{1.0});
}

TEST(TrialAnalyses, MeanResistanceIsTheMeanOfOneOverQ) {
  std::vector<Row> rows = {{0, 0.5, "a1", "S", "random", 1, 2.0, 0, 0, 0},
                           {0, 0.5, "a1", "S", "random", 1, kInf, 0, 0, 0},
                           {0, 0.5, "a2", "S", "random", 2, 4.0, 0, 0, 0},
                           {0, 0.5, "b1", "S", "blocked", 1, 1.0, 0, 0, 0},
                           {0, 0.5, "b2", "S", "blocked", 2, 0.5, 0, 0, 0}};
  const Table t = make_table(rows);
  const AnalysisReport report =
      run_analyses(spec_of("[[analysis.compare]]\nname = \"c\"\nmetric = \"q\"\n"
                           "factor = \"condition\"\na = \"random\"\nb = \"blocked\"\n"),
                   t.schema, t.batch, 1);
  const CompareResult& c = report.rows.at(0).compare;
  EXPECT_NEAR(*c.estimate_a, (0.5 + 0.0 + 0.25) / 3, 1e-15);  // inf -> resistance 0
  EXPECT_NEAR(*c.estimate_b, (1.0 + 2.0) / 2, 1e-15);
}

TEST(TrialAnalyses, GroupsAndDerivedLevelsSelectTheirRows) {
  const Table t = make_table(two_by_two());
  // Within each subject: position 1 against the others, blocked trials only.
  const AnalysisReport report = run_analyses(
      spec_of("[[analysis.compare]]\nname = \"first\"\nmetric = \"q\"\nstatistic = \"median\"\n"
              "by = [\"subject\"]\nwhere = {condition = \"blocked\"}\n"
              "a = {position = 1}\nb = {position = {not = 1}}\n"),
      t.schema, t.batch, 1);
  ASSERT_EQ(report.rows.size(), 4u);  // 2 grid points x 2 subjects
  for (const AnalysisRow& row : report.rows) {
    EXPECT_EQ(row.compare.trials_a, 1u);
    EXPECT_EQ(row.compare.trials_b, 2u);
    const double scale = row.grid_index == 0 ? 1.0 : 2.0;
    // A: the blocked trial 1 (2.1, 2.11): median 2.105; B: trials 2 and 3 (2.2, 2.21, 2.3, 2.31).
    EXPECT_NEAR(*row.compare.estimate_a, scale * 2.105, 1e-12);
    EXPECT_NEAR(*row.compare.estimate_b, scale * (2.21 + 2.3) / 2, 1e-12);
  }
  EXPECT_EQ(report.rows[0].group, std::vector<std::string>{"S1"});
  EXPECT_EQ(report.rows[1].group, std::vector<std::string>{"S2"});
  const std::string text = format_analysis_text(report, "r.parquet");
  EXPECT_NE(text.find("B = position!=1"), std::string::npos) << text;
  EXPECT_NE(text.find("subject=S2"), std::string::npos);
}

TEST(TrialAnalyses, AListOfValuesIsAnyOfThem) {
  const Table t = make_table(two_by_two());
  const AnalysisReport report = run_analyses(
      spec_of("[[analysis.compare]]\nname = \"c\"\nmetric = \"q\"\nstatistic = \"mean\"\n"
              "where = {condition = \"blocked\"}\na = {position = [1, 2]}\nb = {position = 3}\n"),
      t.schema, t.batch, 1);
  EXPECT_EQ(report.rows.at(0).compare.trials_a, 4u);
  EXPECT_EQ(report.rows.at(0).compare.trials_b, 2u);
}

TEST(TrialAnalyses, SpreadIsTheRmsDistanceToTheFingersMeanContact) {
  // Thumb at x = 0, 1, 2 (cycling) over 12 rows per grid point: mean 1, RMS distance
  // sqrt((1 + 0 + 1) / 3); only x varies.
  const Table t = make_table(two_by_two());
  const AnalysisReport report = run_analyses(
      spec_of("[[analysis.spread]]\nname = \"s\"\nby = [\"subject\"]\n"), t.schema, t.batch, 1);
  ASSERT_EQ(report.rows.size(), 4u);
  EXPECT_EQ(report.fingers, std::vector<std::string>{"thumb"});
  for (const AnalysisRow& row : report.rows) {
    EXPECT_EQ(row.trials, 6u);
    EXPECT_EQ(row.observations, 12u);
    EXPECT_NEAR(row.spread.rms_3d, std::sqrt(2.0 / 3.0), 1e-12);
    EXPECT_NEAR(row.spread.rms_axis[0], std::sqrt(2.0 / 3.0), 1e-12);
    EXPECT_EQ(row.spread.rms_axis[1], 0.0);
  }
}

TEST(TrialAnalyses, TheCsvHasOneRowPerResult) {
  const Table t = make_table(two_by_two());
  const AnalysisReport report = run_analyses(
      spec_of("[[analysis.spread]]\nname = \"s\"\n[[analysis.compare]]\nname = \"c\"\n"
              "metric = \"q\"\nfactor = \"condition\"\na = \"random\"\nb = \"blocked\"\n"),
      t.schema, t.batch, 1);
  const std::string csv = format_analysis_csv(report, "r.parquet");
  std::size_t lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 2u + 1u + 4u);  // two comment lines, the header, 2 spreads + 2 compares
  EXPECT_NE(csv.find("\nc,compare,1,1,all,q,mean_resistance,random,blocked,6,6,"),
            std::string::npos)
      << csv;
}

void expect_analysis_error(const std::vector<Row>& rows, const std::string& toml,
                           const std::string& message) {
  const Table t = make_table(rows);
  try {
    run_analyses(spec_of(toml), t.schema, t.batch, 1);
    ADD_FAILURE() << "no error for " << toml;
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

// Many comparisons are shared out over the threads one comparison each (run_compare_jobs), few
// are computed one after another with their resamples shared out: either way every number, and
// the error of the first failing comparison, are those of one thread.
TEST(TrialAnalyses, TheThreadsChangeNoNumberWhetherComparisonsOrResamplesAreShared) {
  const Table t = make_table(two_by_two());
  std::string many;
  for (const char* statistic : {"mean", "median", "mean_resistance"})
    many += std::string("[[analysis.compare]]\nname = \"c_") + statistic +
            "\"\nmetric = \"q\"\nstatistic = \"" + statistic +
            "\"\nby = [\"subject\"]\nfactor = \"condition\"\na = \"random\"\nb = \"blocked\"\n";
  many += "[[analysis.compare]]\nname = \"reversed\"\nmetric = \"q\"\nby = [\"subject\"]\n"
          "factor = \"condition\"\na = \"blocked\"\nb = \"random\"\n";
  // One level with a single trial: its estimates stay, its interval does not.
  many += "[[analysis.compare]]\nname = \"first\"\nmetric = \"q\"\nby = [\"subject\"]\n"
          "where = {condition = \"blocked\"}\na = {position = 1}\nb = {position = {not = 1}}\n";
  const AnalysisSpec spec = spec_of(many);
  const std::string one = format_analysis_csv(run_analyses(spec, t.schema, t.batch, 1), "r");
  EXPECT_EQ(run_analyses(spec, t.schema, t.batch, 1).rows.size(), 20u);  // 20 comparisons
  for (int threads : {2, 3, 8})
    EXPECT_EQ(format_analysis_csv(run_analyses(spec, t.schema, t.batch, threads), "r"), one)
        << threads << " threads";
  // A few comparisons (fewer than 4 per thread): the resamples are shared out instead.
  const AnalysisSpec few = spec_of(
      "[[analysis.compare]]\nname = \"c\"\nmetric = \"q\"\nfactor = \"condition\"\n"
      "a = \"random\"\nb = \"blocked\"\n");
  EXPECT_EQ(format_analysis_csv(run_analyses(few, t.schema, t.batch, 2), "r"),
            format_analysis_csv(run_analyses(few, t.schema, t.batch, 1), "r"));

  // A NaN in one trial's replicates: the same error with the comparisons shared out.
  std::vector<Row> rows = two_by_two();
  rows[5].q = std::numeric_limits<double>::quiet_NaN();
  const Table bad = make_table(rows);
  std::string message_one, message_two;
  try {
    (void)run_analyses(spec, bad.schema, bad.batch, 1);
  } catch (const std::exception& e) {
    message_one = e.what();
  }
  try {
    (void)run_analyses(spec, bad.schema, bad.batch, 2);
  } catch (const std::exception& e) {
    message_two = e.what();
  }
  EXPECT_NE(message_one.find("NaN"), std::string::npos) << message_one;
  EXPECT_EQ(message_two, message_one);
}

TEST(TrialAnalyses, ColumnsThatAreMissingOrOfTheWrongTypeAreNamed) {
  const std::vector<Row> rows = two_by_two();
  const std::string levels = "factor = \"condition\"\na = \"random\"\nb = \"blocked\"\n";
  expect_analysis_error(rows, "[[analysis.compare]]\nname = \"c\"\nmetric = \"q_w_D9\"\n" + levels,
                        "analysis 'c': the results have no metric column 'q_w_D9'");
  expect_analysis_error(rows, "[[analysis.compare]]\nname = \"c\"\nmetric = \"trial\"\n" + levels,
                        "analysis 'c': metric column 'trial' is not a floating-point column");
  expect_analysis_error(
      rows, "[[analysis.compare]]\nname = \"c\"\nmetric = \"q\"\nby = [\"hand\"]\n" + levels,
      "analysis 'c': the results have no column 'hand'");
  expect_analysis_error(
      rows, "[[analysis.compare]]\nname = \"c\"\nmetric = \"q\"\nwhere = {q = 1}\n" + levels,
      "analysis 'c': column 'q' is not a string or integer column (filters and "
      "groups compare text)");
}

TEST(TrialAnalyses, ALevelWithoutTrialsIsUndefinedNotAnError) {
  const Table t = make_table(two_by_two());
  const AnalysisReport report = run_analyses(
      spec_of("[[analysis.compare]]\nname = \"c\"\nmetric = \"q\"\nfactor = \"condition\"\n"
              "a = \"random\"\nb = \"nothing\"\n"),
      t.schema, t.batch, 1);
  EXPECT_FALSE(report.rows.at(0).compare.defined);
  EXPECT_EQ(report.rows.at(0).compare.reason, "no trial in level B");
  EXPECT_NE(format_analysis_text(report, "r").find("undefined"), std::string::npos);
}

void expect_spec_error(const std::string& toml, const std::string& message) {
  try {
    parse_analysis_spec(toml, "study.toml");
    ADD_FAILURE() << "no error for " << toml;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(AnalysisSpec, MalformedSectionsNameTheFileLineAndKey) {
  expect_spec_error("[analysis]\nbootstraps = 3\n",
                    "study.toml:2: field 'analysis.bootstraps': unknown key (expected one of: "
                    "resamples, permutations, level, seed, spread, compare)");
  expect_spec_error("[analysis]\nresamples = 10\n",
                    "study.toml:2: field 'analysis.resamples': must be in [100, 4294967295]");
  expect_spec_error("[analysis]\nlevel = 1.5\n",
                    "study.toml:2: field 'analysis.level': must be in (0, 1), e.g. 0.95");
  expect_spec_error("[[analysis.compare]]\nmetric = \"q\"\n",
                    "study.toml:1: field 'analysis.compare[0].name': missing required key");
  expect_spec_error("[[analysis.spread]]\nname = \"x\"\n[[analysis.spread]]\nname = \"x\"\n",
                    "study.toml:4: field 'analysis.spread[1].name': another analysis is named 'x'");
  expect_spec_error(
      "[[analysis.compare]]\nname = \"c\"\nmetric = \"q\"\nstatistic = \"mode\"\n"
      "factor = \"f\"\na = \"x\"\nb = \"y\"\n",
      "study.toml:4: field 'analysis.compare[0].statistic': must be mean, median or "
      "mean_resistance, not 'mode'");
  expect_spec_error("[[analysis.compare]]\nname = \"c\"\nmetric = \"q\"\na = \"x\"\nb = \"y\"\n",
                    "study.toml:4: field 'analysis.compare[0].a': without 'factor', a and b are "
                    "filters: {column = value, ...}");
  expect_spec_error(
      "[[analysis.compare]]\nname = \"c\"\nmetric = \"q\"\na = {p = 1.5}\nb = {p = 2}\n",
      "study.toml:4: field 'analysis.compare[0].a.p': must be a string or an integer");
}

TEST(AnalysisSpec, NoSectionIsAnEmptySpec) {
  EXPECT_TRUE(parse_analysis_spec("seed = 1\n", "s.toml").empty());
}

}  // namespace
}  // namespace gwsweep
