// The summary statistics on hand-built tables: infinite Q_w counted, never averaged (docs/semantics.md
// section 7); groups sorted by value; undefined statistics as nullopt, never NaN; comparisons;
// requests that do not fit the table rejected with messages that list what exists.

#include "stats/summary_stats.hpp"

#include <cmath>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "stats/summary_table.hpp"

namespace {

using namespace gwsweep;

constexpr double kInf = std::numeric_limits<double>::infinity();
// Means and sd computed by hand from a few decimal values: a few ulps apart at most.
constexpr double kExactTolerance = 1e-12;

// A small study: mu (double), grid (int32), force_closure, q_eps, q_w_A, status.
struct Table {
  TableSchema schema = {double_column("mu", "", ""),      int32_column("grid", "", ""),
                        bool_column("force_closure", ""), double_column("q_eps", "", ""),
                        double_column("q_w_A", "", ""),   string_column("status", "")};
  RowBatch rows = RowBatch::for_schema(schema);
  void add(double mu, std::int32_t grid, bool fc, double q_eps, double q_w) {
    rows.values<double>(0).push_back(mu);
    rows.values<std::int32_t>(1).push_back(grid);
    rows.values<bool>(2).push_back(fc);
    rows.values<double>(3).push_back(q_eps);
    rows.values<double>(4).push_back(q_w);
    rows.values<std::string>(5).push_back("ok");
  }
};

Table example() {
  Table t;
  // mu = 0.5 (grid 1): Q_w finite for 3 of 4.
  t.add(0.5, 1, true, 0.2, 1.0);
  t.add(0.5, 1, true, 0.4, 2.0);
  t.add(0.5, 1, false, 0.0, kInf);
  t.add(0.5, 1, true, 0.6, 3.0);
  // mu = 0.3 (grid 0): Q_w never finite.
  t.add(0.3, 0, false, 0.0, kInf);
  t.add(0.3, 0, true, 0.1, kInf);
  t.add(0.3, 0, false, 0.0, kInf);
  // mu = 0.7 (grid 2): a single sample.
  t.add(0.7, 2, true, 0.9, 4.0);
  return t;
}

SummaryRequest request(std::vector<std::string> by, std::vector<std::string> metrics = {}) {
  SummaryRequest r;
  r.by = std::move(by);
  r.metrics = std::move(metrics);
  r.bootstrap.resamples = 200;
  return r;
}

void expect_request_error(const Table& t, const SummaryRequest& r, const std::string& pattern) {
  try {
    summarize_table(t.schema, t.rows, r);
    ADD_FAILURE() << "no error; expected " << pattern;
  } catch (const SummaryRequestError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << e.what();
  }
}

TEST(DescribeValues, InfiniteValuesAreCountedNotAveraged) {
  const std::vector<double> v = {1.0, 2.0, kInf, 3.0, kInf};
  const MetricDescription d = describe_values(v);
  EXPECT_EQ(d.count, 5u);
  EXPECT_EQ(d.finite, 3u);
  EXPECT_NEAR(*d.mean, 2.0, kExactTolerance);
  EXPECT_NEAR(*d.sd, 1.0, kExactTolerance);
  EXPECT_EQ(*d.median, 3.0);  // over all five values: 1 2 3 inf inf
}

TEST(DescribeValues, UndefinedStatisticsAreNullopt) {
  const MetricDescription none = describe_values(std::vector<double>{kInf, kInf});
  EXPECT_FALSE(none.mean);
  EXPECT_FALSE(none.sd);
  EXPECT_EQ(*none.median, kInf);
  const MetricDescription one = describe_values(std::vector<double>{0.5});
  EXPECT_EQ(*one.mean, 0.5);
  EXPECT_FALSE(one.sd);
  EXPECT_FALSE(describe_values(std::vector<double>{}).median);
}

TEST(SummarizeTable, GroupsAreSortedAndCarryTheirStatistics) {
  const Table t = example();
  const Summary s = summarize_table(t.schema, t.rows, request({"mu"}));
  EXPECT_EQ(s.metrics, (std::vector<std::string>{"q_eps", "q_w_A"}));  // default: the q_* columns
  ASSERT_EQ(s.groups.size(), 3u);
  EXPECT_EQ(s.keys.values<double>(0), (std::vector<double>{0.3, 0.5, 0.7}));
  EXPECT_TRUE(s.has_force_closure);

  const GroupSummary& none = s.groups[0];  // mu = 0.3
  EXPECT_EQ(none.count, 3u);
  EXPECT_NEAR(*none.force_closure_fraction, 1.0 / 3.0, kExactTolerance);
  const MetricSummary& qw_none = none.metrics[1];
  EXPECT_EQ(qw_none.metric, "q_w_A");
  EXPECT_EQ(*qw_none.resisted_fraction, 0.0);
  EXPECT_FALSE(qw_none.description.mean);
  EXPECT_FALSE(qw_none.mean_ci);
  ASSERT_TRUE(qw_none.median_ci);
  EXPECT_EQ(qw_none.median_ci->estimate, kInf);
  EXPECT_EQ(qw_none.median_ci->percentile, (ConfidenceInterval{kInf, kInf}));
  EXPECT_FALSE(none.metrics[0].resisted_fraction);  // q_eps is not a Q_w metric

  const MetricSummary& qw = s.groups[1].metrics[1];  // mu = 0.5
  EXPECT_EQ(qw.description.finite, 3u);
  EXPECT_NEAR(*qw.resisted_fraction, 0.75, kExactTolerance);
  EXPECT_NEAR(*qw.description.mean, 2.0, kExactTolerance);  // over 1, 2, 3
  EXPECT_EQ(*qw.description.median, 2.5);                   // over 1, 2, 3, inf
  ASSERT_TRUE(qw.mean_ci);
  EXPECT_GE(qw.mean_ci->percentile.lower, 1.0);
  EXPECT_LE(qw.mean_ci->percentile.upper, 3.0);

  const MetricSummary& single = s.groups[2].metrics[0];  // mu = 0.7, one sample
  EXPECT_EQ(single.description.count, 1u);
  EXPECT_FALSE(single.description.sd);
  EXPECT_EQ(single.mean_ci->percentile, (ConfidenceInterval{0.9, 0.9}));
  EXPECT_EQ(single.mean_ci->bca_status, BcaStatus::degenerate);
}

TEST(SummarizeTable, NoGroupColumnsIsOneGroup) {
  const Table t = example();
  const Summary s = summarize_table(t.schema, t.rows, request({}, {"q_eps"}));
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_EQ(s.groups[0].count, 8u);
  EXPECT_TRUE(s.key_columns.empty());
}

TEST(SummarizeTable, AnEmptyFileHasNoGroups) {
  const Table t;  // schema, no rows
  const Summary s = summarize_table(t.schema, t.rows, request({"mu"}));
  EXPECT_TRUE(s.groups.empty());
  const std::string csv = format_summary_csv(summary_output_table(s), {});
  EXPECT_EQ(csv.rfind("mu,n,force_closure_fraction,metric,", 0), 0u) << csv;
  EXPECT_NE(format_summary_text(s, "empty.parquet").find("0 rows, 0 groups"), std::string::npos);
}

TEST(SummarizeTable, IntegerAndBooleanGroupColumns) {
  const Table t = example();
  const Summary s =
      summarize_table(t.schema, t.rows, request({"force_closure", "grid"}, {"q_eps"}));
  // (false, 0) (false, 1) (true, 0) (true, 1) (true, 2)
  ASSERT_EQ(s.groups.size(), 5u);
  EXPECT_EQ(s.keys.values<bool>(0), (std::vector<bool>{false, false, true, true, true}));
  EXPECT_EQ(s.keys.values<std::int32_t>(1), (std::vector<std::int32_t>{0, 1, 0, 1, 2}));
  EXPECT_EQ(s.groups[0].count, 2u);
}

TEST(SummarizeTable, CompareGivesBMinusAWithinEachGroup) {
  const Table t = example();
  SummaryRequest r = request({}, {"q_eps", "q_w_A"});
  r.compare = parse_compare_spec("mu=0.50,0.7");  // numbers match numerically
  const Summary s = summarize_table(t.schema, t.rows, r);
  ASSERT_EQ(s.comparisons.size(), 2u);
  EXPECT_NEAR(*s.comparisons[0].difference, 0.9 - 0.3, kExactTolerance);
  EXPECT_NEAR(*s.comparisons[1].difference, 4.0 - 2.0, kExactTolerance);
  ASSERT_TRUE(s.comparisons[1].difference_ci);
  // Summary groups: by the compare column.
  EXPECT_EQ(s.groups.size(), 3u);

  r.compare = parse_compare_spec("mu=0.3,0.5");  // mu = 0.3 never resists: no difference
  const Summary none = summarize_table(t.schema, t.rows, r);
  EXPECT_FALSE(none.comparisons[1].difference);
  EXPECT_FALSE(none.comparisons[1].difference_ci);
  EXPECT_TRUE(none.comparisons[0].difference);
}

TEST(SummarizeTable, RequestsThatDoNotFitAreRejected) {
  const Table t = example();
  expect_request_error(t, request({"nope"}),
                       "^--by: no column 'nope' in the file; columns: mu, grid, force_closure, "
                       "q_eps, q_w_A, status$");
  expect_request_error(t, request({}, {"q_w_B"}), "^--metrics: no column 'q_w_B'");
  expect_request_error(t, request({}, {"status"}),
                       "^--metrics: column 'status' is not numeric \\(BYTE_ARRAY\\); numeric "
                       "columns: mu, grid, q_eps, q_w_A$");
  expect_request_error(t, request({"mu", "mu"}), "named twice");
  SummaryRequest r = request({"grid"});
  r.compare = parse_compare_spec("mu=0.3,0.5");
  expect_request_error(t, r, "^--compare: no row has mu = 0.5 in the group grid=0$");
  r = request({});
  r.compare = parse_compare_spec("mu=0.3,0.4");
  expect_request_error(t, r, "^--compare: no row has mu = 0.4; values: 0.3, 0.5, 0.7$");
  r.compare = parse_compare_spec("status=ok,bad");
  expect_request_error(t, r, "no row has status = bad; values: ok$");
  r.compare = parse_compare_spec("mu=0.3,0.30");
  expect_request_error(t, r, "same value");
  Table no_q;
  no_q.schema = {double_column("x", "", "")};
  no_q.rows = RowBatch::for_schema(no_q.schema);
  no_q.rows.values<double>(0).push_back(1.0);
  expect_request_error(no_q, request({}), "no q_\\* columns.*numeric columns: x");
}

TEST(ParseCompareSpec, AcceptsColumnEqualsTwoValues) {
  const CompareSpec spec = parse_compare_spec("marker_sigma=0,1.5");
  EXPECT_EQ(spec.column, "marker_sigma");
  EXPECT_EQ(spec.a, "0");
  EXPECT_EQ(spec.b, "1.5");
  for (const char* bad :
       {"mu", "mu=", "mu=0.3", "=0.3,0.5", "mu=0.3,", "mu=,0.5", "mu=1,2,3", "mu=1,1"})
    EXPECT_THROW(parse_compare_spec(bad), SummaryRequestError) << bad;
}

TEST(SummaryTable, NoNanInTheCsvAndUndefinedCellsEmpty) {
  const Table t = example();
  const Summary s = summarize_table(t.schema, t.rows, request({"mu"}));
  const std::string csv =
      format_summary_csv(summary_output_table(s), summary_provenance(s, "x.parquet"));
  EXPECT_EQ(csv.find("nan"), std::string::npos) << csv;
  EXPECT_NE(csv.find("# gwsweep.summarize.resamples: 200\n"), std::string::npos);
  // mu = 0.3, q_w_A: n 3, no finite value: empty mean cells, median inf.
  EXPECT_NE(csv.find("\n0.3,3,0.3333333333333333,q_w_A,0,0,false,,,,,,,false,,inf,inf,inf,inf,inf,"
                     "degenerate\n"),
            std::string::npos)
      << csv;
  const std::string text = format_summary_text(s, "x.parquet");
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
}

TEST(FormatDouble, ShortestRoundTrip) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(format_double(kInf), "inf");
  EXPECT_EQ(format_double(-kInf), "-inf");
  EXPECT_EQ(format_double(0.0), "0");
  EXPECT_EQ(comparison_output_path("out/s.csv"), "out/s.compare.csv");
  EXPECT_EQ(comparison_output_path("s.parquet"), "s.compare.parquet");
}

}  // namespace

namespace {

// A group's intervals are named by its values, the metric and the role, not by its position
// among the groups or the metrics: the table cut down to the last group (mu = 0.7 becomes the
// only one), or asked for one metric, gives that group the same intervals to the last bit.
// With streams keyed by position (group index, metric index) the cut table's intervals differed.
TEST(SummarizeTable, IntervalsFollowTheGroupNotItsPosition) {
  Table t;
  for (int i = 0; i < 30; ++i) {
    t.add(0.3, 0, true, 0.01 * i, 1.0 + 0.1 * i);
    t.add(0.5, 1, true, 0.02 * i + 0.001 * (i % 7), 2.0 + 0.3 * (i % 5));
  }
  Table last;
  for (int i = 0; i < 30; ++i)
    last.add(0.5, 1, true, 0.02 * i + 0.001 * (i % 7), 2.0 + 0.3 * (i % 5));
  const Summary all = summarize_table(t.schema, t.rows, request({"mu"}, {"q_eps", "q_w_A"}));
  const Summary cut = summarize_table(last.schema, last.rows, request({"mu"}, {"q_w_A"}));
  ASSERT_EQ(all.groups.size(), 2u);
  ASSERT_EQ(cut.groups.size(), 1u);
  const MetricSummary& from_all = all.groups[1].metrics[1];
  const MetricSummary& from_cut = cut.groups[0].metrics[0];
  ASSERT_EQ(from_all.metric, "q_w_A");
  EXPECT_EQ(from_all.mean_ci->percentile, from_cut.mean_ci->percentile);
  EXPECT_EQ(from_all.mean_ci->bca, from_cut.mean_ci->bca);
  EXPECT_EQ(from_all.median_ci->percentile, from_cut.median_ci->percentile);
  // The guard that the data are not degenerate: the intervals have width.
  EXPECT_LT(from_cut.mean_ci->percentile.lower, from_cut.mean_ci->percentile.upper);
}

}  // namespace
