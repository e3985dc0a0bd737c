// The report's data model on hand-built result tables: fractions, sensitivity statistics and
// histograms against hand computations and against summarize's own numbers, infinite Q_w
// counted beside the bins and never binned, the chosen samples, and the JSON the page reads.

#include "viz/report_data.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "stats/summary_table.hpp"
#include "tests/support/json_value.hpp"

namespace {

using namespace gwsweep;
using namespace gwsweep::viz;
using gwsweep::test::JsonValue;
using gwsweep::test::parse_json;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Table {
  TableSchema schema;
  RowBatch rows;
  std::vector<KeyValue> metadata;
  ReportInput input() const { return {"tiny.parquet", &schema, &rows, &metadata}; }
};

// Two grid points of three samples: mu = 0.5 (samples 0-2) and mu = 1 (samples 3-5).
Table tiny_table() {
  Table t;
  t.schema = {int64_column("sample", "", ""),   int32_column("grid_point", "", ""),
              double_column("grid_mu", "", ""), bool_column("force_closure", ""),
              double_column("q_eps", "N", ""),  double_column("q_eps_signed", "N", ""),
              double_column("q_w_D1", "N", "")};
  t.rows.columns = {
      std::vector<std::int64_t>{0, 1, 2, 3, 4, 5},
      std::vector<std::int32_t>{0, 0, 0, 1, 1, 1},
      std::vector<double>{0.5, 0.5, 0.5, 1.0, 1.0, 1.0},
      std::vector<bool>{true, false, true, true, true, true},
      std::vector<double>{0.2, 0.0, 0.4, 0.5, 0.3, 0.5},
      std::vector<double>{0.2, -0.1, 0.4, 0.5, 0.3, 0.5},
      std::vector<double>{2.0, kInf, 4.0, 1.0, 0.5, kInf},
  };
  t.metadata = {
      {"gwsweep.seed", "7"},
      {"gwsweep.contact_model", "pcwf"},
      {"gwsweep.eval_arguments", "--model pcwf --edges 8 --space slice --slice-at 0,0,0"}};
  return t;
}

ReportOptions quick_options() {
  ReportOptions options;
  options.bootstrap.resamples = 500;
  options.bootstrap.seed = 3;
  options.histogram_bins = 4;
  return options;
}

const MetricSummary& metric_of(const GroupSummary& group, const std::string& name) {
  for (const MetricSummary& m : group.metrics)
    if (m.metric == name) return m;
  throw std::runtime_error("no metric " + name);
}

const ReportHistogram& histogram_of(const ReportData& data, const std::string& metric) {
  for (const ReportHistogram& h : data.histograms)
    if (h.metric == metric) return h;
  throw std::runtime_error("no histogram " + metric);
}

TEST(ReportData, FractionsPerGridPointAreTheHandCountsWithIntervalsAroundThem) {
  const Table t = tiny_table();
  const ReportData data = build_report_data(t.input(), quick_options());
  ASSERT_EQ(data.axes, std::vector<std::string>{"grid_mu"});
  ASSERT_EQ(data.metrics, (std::vector<std::string>{"q_eps", "q_w_D1"}));
  ASSERT_EQ(data.fractions.groups.size(), 2u);
  const double expected_fc[] = {2.0 / 3.0, 1.0};
  const double expected_resisted[] = {2.0 / 3.0, 2.0 / 3.0};
  for (std::size_t g = 0; g < 2; ++g) {
    const MetricSummary& fc = metric_of(data.fractions.groups[g], "force_closure");
    const MetricSummary& resisted = metric_of(data.fractions.groups[g], "resisted_D1");
    EXPECT_DOUBLE_EQ(*fc.description.mean, expected_fc[g]);
    EXPECT_DOUBLE_EQ(*resisted.description.mean, expected_resisted[g]);
    // The fraction equals summarize's own force-closure and resisted fractions.
    EXPECT_EQ(*fc.description.mean, *data.by_grid_point.groups[g].force_closure_fraction);
    EXPECT_EQ(*resisted.description.mean,
              *metric_of(data.by_grid_point.groups[g], "q_w_D1").resisted_fraction);
    ASSERT_TRUE(resisted.mean_ci);
    EXPECT_LE(resisted.mean_ci->percentile.lower, expected_resisted[g]);
    EXPECT_GE(resisted.mean_ci->percentile.upper, expected_resisted[g]);
    EXPECT_GE(resisted.mean_ci->percentile.lower, 0.0);
    EXPECT_LE(resisted.mean_ci->percentile.upper, 1.0);
  }
  // All three closed at mu = 1: the interval is the single value.
  EXPECT_EQ(metric_of(data.fractions.groups[1], "force_closure").mean_ci->percentile.lower, 1.0);
}

TEST(ReportData, SensitivityCurvesAreSummarizeByEachAxisBitForBit) {
  const Table t = tiny_table();
  const ReportOptions options = quick_options();
  const ReportData data = build_report_data(t.input(), options);
  ASSERT_EQ(data.by_axis.size(), 1u);
  const Summary& curve = data.by_axis[0];
  // Hand values: means over finite values, medians over all (inf sorts last).
  EXPECT_DOUBLE_EQ(*metric_of(curve.groups[0], "q_eps").description.mean, 0.2);
  EXPECT_DOUBLE_EQ(*metric_of(curve.groups[1], "q_eps").description.mean, 1.3 / 3.0);
  EXPECT_DOUBLE_EQ(*metric_of(curve.groups[0], "q_w_D1").description.mean, 3.0);
  EXPECT_DOUBLE_EQ(*metric_of(curve.groups[1], "q_w_D1").description.mean, 0.75);
  EXPECT_EQ(*metric_of(curve.groups[0], "q_w_D1").description.median, 4.0);
  EXPECT_EQ(*metric_of(curve.groups[1], "q_w_D1").description.median, 1.0);

  // What summarize --by grid_mu --metrics q_eps,q_w_D1 writes, with the same bootstrap.
  SummaryRequest request;
  request.by = {"grid_mu"};
  request.metrics = {"q_eps", "q_w_D1"};
  request.bootstrap = options.bootstrap;
  const Summary expected = summarize_table(t.schema, t.rows, request);
  const std::vector<KeyValue> none;
  EXPECT_EQ(format_summary_csv(summary_output_table(curve), none),
            format_summary_csv(summary_output_table(expected), none));
}

TEST(ReportData, InfiniteQwIsCountedBesideTheBinsAndResistanceIsBinned) {
  const Table t = tiny_table();
  const ReportData data = build_report_data(t.input(), quick_options());
  const ReportHistogram& q_w = histogram_of(data, "q_w_D1");
  EXPECT_EQ(q_w.scale, "resistance");
  EXPECT_EQ(q_w.unit, "1/N");
  EXPECT_EQ(q_w.total, 6u);
  EXPECT_EQ(q_w.infinite, 2u);
  EXPECT_EQ(q_w.infinite_by_group, (std::vector<std::size_t>{1, 1}));
  // Resistances 1/2, 1/4, 1, 2 over [0.25, 2] in 4 bins of 0.4375: 0.25, 0.5 | 1 | - | 2.
  ASSERT_EQ(q_w.edges.size(), 5u);
  EXPECT_EQ(q_w.edges.front(), 0.25);
  EXPECT_EQ(q_w.edges.back(), 2.0);
  EXPECT_EQ(q_w.counts, (std::vector<std::size_t>{2, 1, 0, 1}));
  EXPECT_EQ(q_w.counts_by_group[0], (std::vector<std::size_t>{2, 0, 0, 0}));
  EXPECT_EQ(q_w.counts_by_group[1], (std::vector<std::size_t>{0, 1, 0, 1}));

  const ReportHistogram& q_eps = histogram_of(data, "q_eps");
  EXPECT_EQ(q_eps.scale, "q_eps");
  EXPECT_EQ(q_eps.infinite, 0u);
  EXPECT_EQ(q_eps.edges.front(), 0.0);
  EXPECT_EQ(q_eps.edges.back(), 0.5);
  EXPECT_EQ(q_eps.counts, (std::vector<std::size_t>{1, 1, 1, 3}));  // 0 | 0.2 | 0.3 | .4 .5 .5
}

TEST(ReportData, RandomTablesNeverBinAnInfiniteOrZeroQw) {
  std::mt19937_64 random(11);
  for (int round = 0; round < 20; ++round) {
    Table t = tiny_table();
    const std::size_t n = 50 + round * 13;
    std::vector<std::int64_t> sample(n);
    std::vector<std::int32_t> grid(n);
    std::vector<double> mu(n), q_eps(n), q_w(n);
    std::vector<bool> fc(n);
    std::size_t infinite = 0, zero = 0;
    for (std::size_t i = 0; i < n; ++i) {
      sample[i] = static_cast<std::int64_t>(i);
      grid[i] = static_cast<std::int32_t>(i % 3);
      mu[i] = 0.3 + 0.2 * static_cast<double>(i % 3);
      q_eps[i] = std::uniform_real_distribution<double>(0.0, 1.0)(random);
      fc[i] = q_eps[i] > 0.5;
      const int kind = static_cast<int>(random() % 5);
      q_w[i] = kind == 0   ? kInf
               : kind == 1 ? 0.0
                           : std::exp(std::normal_distribution<>(0, 3)(random));
      infinite += kind == 0;
      zero += kind == 1;
    }
    t.rows.columns = {sample, grid, mu, fc, q_eps, q_eps, q_w};
    const ReportData data = build_report_data(t.input(), quick_options());
    const ReportHistogram& h = histogram_of(data, "q_w_D1");
    std::size_t binned = 0;
    for (std::size_t c : h.counts) binned += c;
    EXPECT_EQ(h.infinite, infinite);
    EXPECT_EQ(h.zero, zero);
    EXPECT_EQ(binned + infinite + zero, n);
    for (double e : h.edges) EXPECT_TRUE(std::isfinite(e)) << e;
  }
}

TEST(ReportData, ChosenSamplesAreTheFirstTheBestAndTheWorstDeterministically) {
  const Table t = tiny_table();
  const ReportData data = build_report_data(t.input(), quick_options());
  ASSERT_EQ(data.samples.size(), 3u);
  EXPECT_EQ(data.samples[0].role, "nominal");
  EXPECT_EQ(data.samples[0].sample, 0);
  EXPECT_EQ(data.samples[1].role, "best");
  EXPECT_EQ(data.samples[1].sample, 3);  // q_eps 0.5 twice (samples 3, 5): the lower id
  EXPECT_EQ(data.samples[1].grid_point, 1);
  EXPECT_EQ(data.samples[2].role, "worst");
  EXPECT_EQ(data.samples[2].sample, 1);
  EXPECT_EQ(data.samples[2].q_eps, 0.0);
}

// A row whose markers did not project has q_eps = 0 and no grasp: it is never "the worst"
// (there would be no picture of it), the worst is the lowest q_eps among the rows that can be
// drawn, and the page says how many rows that left out. Only when no row can be drawn are
// the best and the worst chosen among every row.
TEST(ReportData, TheWorstSampleIsChosenAmongTheRowsThatCanBeDrawn) {
  Table t = tiny_table();
  t.schema.push_back(string_column("status", ""));
  t.rows.columns.push_back(std::vector<std::string>{"ok", "projection_failed", "ok", "ok", "ok",
                                                    "ok"});
  const ReportData data = build_report_data(t.input(), quick_options());
  ASSERT_EQ(data.samples.size(), 3u);
  EXPECT_EQ(data.samples[0].sample, 0);  // the nominal one is where it is, drawable or not
  EXPECT_EQ(data.samples[1].sample, 3);
  EXPECT_EQ(data.samples[2].role, "worst");
  EXPECT_EQ(data.samples[2].sample, 0);  // q_eps 0.2; sample 1 (q_eps 0, failed) is left out
  EXPECT_EQ(data.samples[2].q_eps, 0.2);
  EXPECT_NE(data.samples[2].why.find("among the rows that can be drawn (1 row whose markers did "
                                     "not project left out)"),
            std::string::npos)
      << data.samples[2].why;

  Table none = tiny_table();
  none.schema.push_back(string_column("status", ""));
  none.rows.columns.push_back(std::vector<std::string>(6, "projection_failed"));
  const ReportData all = build_report_data(none.input(), quick_options());
  EXPECT_EQ(all.samples[2].sample, 1);
  EXPECT_EQ(all.samples[2].why.find("among"), std::string::npos);
}

// The pictures need the rows' provenance; a table without it (this one has no contact columns)
// still gives the report, with each sample saying why it is not drawn.
TEST(ReportData, SamplesThatCannotBeRebuiltSayWhyAndAreNotDrawn) {
  Table t = tiny_table();
  t.metadata.back().value += " --torque-scale 40";
  const ReportData data = build_report_data(t.input(), quick_options());
  ASSERT_EQ(data.samples.size(), 3u);
  for (const ReportSample& s : data.samples) {
    EXPECT_FALSE(s.scene);
    EXPECT_EQ(s.not_drawn,
              "tiny.parquet: no column 'status' (whether the row has a grasp) (a file written by "
              "an older gwsweep, before result rows recorded their provenance: run the study "
              "again to draw its rows)");
  }
  const std::string json = report_data_json(data);
  EXPECT_NE(json.find("\"picture\":null,\"not_drawn\":\"tiny.parquet: no column 'status'"),
            std::string::npos);
  EXPECT_NE(json.find("\"gws\":{\"title\":"), std::string::npos);
  EXPECT_NE(json.find("\"grasps\":[]}"), std::string::npos);
}

TEST(ReportData, SettingsComeFromTheMetadata) {
  const Table t = tiny_table();
  const ReportData data = build_report_data(t.input(), quick_options());
  std::map<std::string, std::string> by_key;
  for (const ReportSetting& s : data.settings) by_key[s.key] = s.value;
  EXPECT_EQ(by_key["gwsweep.seed"], "7");
  EXPECT_EQ(by_key["gwsweep.contact_model"], "pcwf");
  EXPECT_EQ(by_key["space"], "slice");
  EXPECT_EQ(by_key["rows"], "6");
  EXPECT_EQ(by_key["source"], "tiny.parquet");
}

TEST(ReportData, JsonNumbersReadBackExactlyAndInfinityIsNeverANumber) {
  const Table t = tiny_table();
  const ReportData data = build_report_data(t.input(), quick_options());
  const std::string text = report_data_json(data);
  EXPECT_EQ(text.find("Infinity"), std::string::npos);
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  const JsonValue json = parse_json(text);
  EXPECT_EQ(json["format"].as_string(), "gwsweep.report/1");
  const JsonValue& group = json["by_axis"][0]["summary"]["groups"][1];
  EXPECT_EQ(group["key"]["grid_mu"].as_double(), 1.0);
  const JsonValue& q_eps = group["metrics"][0];
  EXPECT_EQ(q_eps["metric"].as_string(), "q_eps");
  EXPECT_EQ(q_eps["mean"].as_double(),
            *metric_of(data.by_axis[0].groups[1], "q_eps").description.mean);
  EXPECT_EQ(q_eps["mean_ci"]["percentile"][0].as_double(),
            metric_of(data.by_axis[0].groups[1], "q_eps").mean_ci->percentile.lower);
  // The median of [2, inf, 4] is 4; [0.5, 1, inf] has median 1; a +inf median reads "inf".
  const JsonValue& q_w_sd = group["metrics"][1]["sd"];
  EXPECT_EQ(q_w_sd.as_double(), *metric_of(data.by_axis[0].groups[1], "q_w_D1").description.sd);
  EXPECT_EQ(json["histograms"][1]["infinite"].as_int64(), 2);
  EXPECT_TRUE(json["analyses"].is_null());
}

TEST(ReportData, AnInfiniteMedianIsTheStringInfAndAnUndefinedMeanIsNull) {
  Table t = tiny_table();
  t.rows.columns[6] = std::vector<double>{kInf, kInf, kInf, 1.0, kInf, kInf};
  const ReportData data = build_report_data(t.input(), quick_options());
  const JsonValue json = parse_json(report_data_json(data));
  const JsonValue& q_w = json["by_grid_point"]["groups"][0]["metrics"][1];
  EXPECT_EQ(q_w["metric"].as_string(), "q_w_D1");
  EXPECT_TRUE(q_w["mean"].is_null());
  EXPECT_TRUE(q_w["mean_ci"].is_null());
  EXPECT_EQ(q_w["median"].kind, JsonValue::Kind::string);
  EXPECT_EQ(q_w["median"].as_string(), "inf");
}

TEST(ReportData, ATableWithoutQEpsIsRefusedNamingTheSource) {
  Table t = tiny_table();
  t.schema[4].name = "quality";
  try {
    build_report_data(t.input(), quick_options());
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tiny.parquet"), std::string::npos) << e.what();
  }
}

TEST(ReportData, AStudyTextWithAnalysesIsRunAsAnalyzeWould) {
  // No `trial` column: run_analyses refuses, and the report passes its message on.
  Table t = tiny_table();
  t.metadata.push_back({"gwsweep.study_toml",
                        "[analysis]\n[[analysis.compare]]\nname = \"c\"\nmetric = \"q_w_D1\"\n"
                        "factor = \"condition\"\na = \"x\"\nb = \"y\"\n"});
  EXPECT_THROW(build_report_data(t.input(), quick_options()), std::invalid_argument);
}

}  // namespace
