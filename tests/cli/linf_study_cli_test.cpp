// A study of the L-infinity norm ([metrics] norm = "linf", docs/studies.md) end to end: its file
// has eval --norm linf's columns, its values keep the norms' relations to the same study in L1
// (the draws are the same: they depend only on the seed and the sample index), and summarize and
// report find its metrics by name without being told.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "parquet/parquet_reader.hpp"
#include "tests/support/cli_test_support.hpp"

namespace gwsweep::cli_test {
namespace {

const std::string kApparatus =
    std::string(GWSWEEP_SOURCE_DIR) + "/examples/objects/reference_apparatus.toml";

std::string study_text(const std::string& norm) {
  return "seed = 11\nobject = \"" + kApparatus + "\"\nsamples_per_point = 20\n" +
         "[metrics]\nnorm = \"" + norm + "\"\n" +
         "[grasp]\nmarkers = [{finger = \"thumb\", position = [-41.35, 0, -15.05]},\n"
         "  {finger = \"index\", position = [20.67, 35.81, -15.05]},\n"
         "  {finger = \"middle\", position = [20.67, -35.81, -15.05]}]\n"
         "[disturbances]\nnames = [\"D1\", \"D4\"]\n[perturb]\nmarker_sigma = 2\n"
         "[sweep]\nmu = [0.3, 0.8]\n";
}

struct Columns {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> doubles;
};

Columns read_columns(const std::string& path) {
  ParquetReader reader(path);
  const RowBatch rows = reader.read_all();
  Columns out;
  for (std::size_t c = 0; c < reader.schema().size(); ++c) {
    out.names.push_back(reader.schema()[c].name);
    if (reader.schema()[c].type == PhysicalType::float64)
      out.doubles[reader.schema()[c].name] = rows.values<double>(c);
  }
  return out;
}

class LinfStudy : public TempDirTest {
 protected:
  std::string run_study(const std::string& norm) {
    const std::string study = write(norm + ".toml", study_text(norm));
    const std::string out = (dir_ / (norm + ".parquet")).string();
    const Result r = run_gwsweep("run " + quoted(study) + " --out " + quoted(out), dir_);
    EXPECT_EQ(r.status, 0) << r.err;
    return out;
  }
};

TEST_F(LinfStudy, HasEvalsLinfColumnsAndTheNormsRelations) {
  const Columns linf = read_columns(run_study("linf"));
  const Columns l1 = read_columns(run_study("l1"));
  const auto has = [&](const std::string& name) {
    return std::find(linf.names.begin(), linf.names.end(), name) != linf.names.end();
  };
  for (const char* name : {"q_eps_linf", "q_w_linf_D1", "q_w_linf_D4", "force_closure"})
    EXPECT_TRUE(has(name)) << name;
  for (const char* name : {"q_eps", "q_eps_signed", "n_facets", "q_w_D1"})
    EXPECT_FALSE(has(name)) << name;
  // Same draws, other norm: conv(W) in S in 3 conv(W) for three contacts (semantics.md 10).
  const std::vector<double>& a = linf.doubles.at("q_w_linf_D1");
  const std::vector<double>& b = l1.doubles.at("q_w_D1");
  ASSERT_EQ(a.size(), 40u);
  EXPECT_EQ(linf.doubles.at("thumb_x"), l1.doubles.at("thumb_x"));
  int finite = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::isfinite(a[i]), std::isfinite(b[i])) << i;
    if (!std::isfinite(a[i])) continue;
    ++finite;
    EXPECT_LE(a[i], b[i] * (1 + 1e-9)) << i;
    EXPECT_GE(a[i], b[i] / 3 * (1 - 1e-9)) << i;
    const double q_eps_linf = linf.doubles.at("q_eps_linf")[i];
    const double q_eps = l1.doubles.at("q_eps")[i];
    EXPECT_GE(q_eps_linf, q_eps * (1 - 1e-9)) << i;
    EXPECT_LE(q_eps_linf, 3 * q_eps * (1 + 1e-9) + 1e-12) << i;
  }
  EXPECT_GT(finite, 10);
}

TEST_F(LinfStudy, SummarizeAndReportFindTheLinfMetrics) {
  const std::string results = run_study("linf");
  const std::string csv = (dir_ / "summary.csv").string();
  const Result s = run_gwsweep(
      "summarize " + quoted(results) + " --by grid_mu --resamples 200 --out " + quoted(csv), dir_);
  ASSERT_EQ(s.status, 0) << s.err;
  std::string table;
  for (const std::string& line : lines_of(file_bytes(csv)))
    if (line.rfind('#', 0) != 0) table += line + "\n";
  const auto rows = table_of(table);
  std::map<std::string, int> metrics;
  for (const auto& row : rows) {
    ++metrics[row.at("metric")];
    EXPECT_DOUBLE_EQ(number(row.at("finite_fraction")),
                     number(row.at("n_finite")) / number(row.at("n")));
  }
  EXPECT_EQ(metrics["q_eps_linf"], 2);  // one row per grid point
  EXPECT_EQ(metrics["q_w_linf_D1"], 2);
  EXPECT_EQ(metrics["q_w_linf_D4"], 2);
  // The printed table gives the Q_w columns a resisted fraction.
  const Result printed =
      run_gwsweep("summarize " + quoted(results) + " --by grid_mu --resamples 200", dir_);
  ASSERT_EQ(printed.status, 0) << printed.err;
  EXPECT_NE(printed.out.find("q_w_linf_D1"), std::string::npos) << printed.out;

  const std::string html = (dir_ / "report.html").string();
  const Result report =
      run_gwsweep("report " + quoted(results) + " --resamples 200 --out " + quoted(html), dir_);
  ASSERT_EQ(report.status, 0) << report.err;
  const std::string page = file_bytes(html);
  EXPECT_NE(page.find("q_eps_linf"), std::string::npos);
  EXPECT_NE(page.find("q_w_linf_D1"), std::string::npos);
}

// A study of trials in L-infinity: q_w_linf_applied is each trial's applied set, and analyze
// compares it by name like q_w_applied.
TEST_F(LinfStudy, AnalyzeComparesTheLinfAppliedColumn) {
  const std::string trials = std::string(GWSWEEP_SOURCE_DIR) + "/examples/trials/tiny_trials.csv";
  const std::string study =
      write("trials.toml", "seed = 3\nobject = \"" + kApparatus +
                               "\"\n[metrics]\nnorm = \"linf\"\n[grasp]\ntrials = \"" + trials +
                               "\"\n[analysis]\nresamples = 200\npermutations = 200\n"
                               "[[analysis.compare]]\nname = \"random_vs_blocked\"\n"
                               "metric = \"q_w_linf_applied\"\nfactor = \"condition\"\n"
                               "a = \"random\"\nb = \"blocked\"\n");
  const std::string out = (dir_ / "trials.parquet").string();
  const Result run = run_gwsweep("run " + quoted(study) + " --out " + quoted(out), dir_);
  ASSERT_EQ(run.status, 0) << run.err;
  const Columns columns = read_columns(out);
  ASSERT_EQ(columns.doubles.count("q_w_linf_applied"), 1u);
  // Each trial's applied column is one of its q_w_linf_<D> columns.
  const std::vector<double>& applied = columns.doubles.at("q_w_linf_applied");
  for (std::size_t i = 0; i < applied.size(); ++i) {
    bool found = false;
    for (const char* d : {"q_w_linf_D1", "q_w_linf_D2", "q_w_linf_D3", "q_w_linf_D4"})
      if (columns.doubles.count(d) && columns.doubles.at(d)[i] == applied[i]) found = true;
    EXPECT_TRUE(found) << i;
  }
  const Result analyze = run_gwsweep("analyze " + quoted(out), dir_);
  ASSERT_EQ(analyze.status, 0) << analyze.err;
  EXPECT_NE(analyze.out.find("random_vs_blocked"), std::string::npos) << analyze.out;
  EXPECT_NE(analyze.out.find("q_w_linf_applied"), std::string::npos) << analyze.out;
}

}  // namespace
}  // namespace gwsweep::cli_test
