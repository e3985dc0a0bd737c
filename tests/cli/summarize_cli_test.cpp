// End-to-end tests of `gwsweep summarize`: the built program (GWSWEEP_BINARY; build the gwsweep
// target first, as a full build does) runs on a synthetic study file written with ParquetWriter.
// Good runs must give the table on stdout and the same numbers in CSV and Parquet, with the
// bootstrap settings recorded; bad runs must exit non-zero with exactly one stderr line
// `gwsweep: error: ...` that says what is wrong, and write no output file.

#include <cmath>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "parquet/parquet_metadata_decoder.hpp"
#include "parquet/parquet_reader.hpp"
#include "parquet/parquet_writer.hpp"
#include "tests/support/duckdb_reader.hpp"
#include "tests/support/file_bytes.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gwsweep;

constexpr int kExitInputData = 1;
constexpr int kExitUsage = 2;
// Means in the CSV are written in shortest round-trip form; the test recomputes them with the same
// left-to-right sum, so they agree to the last bit up to this (loose) relative tolerance.
constexpr double kMeanRelativeTolerance = 1e-12;
constexpr std::size_t kSamplesPerPoint = 50;

using testing_support::file_bytes;
using testing_support::run_command;
using testing_support::run_gwsweep;
std::string quoted(const std::string& text) { return testing_support::shell_quoted(text); }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Rows of a CSV (no quoted fields in these tests) as maps column -> text, skipping `#` lines.
std::vector<std::map<std::string, std::string>> csv_rows(const std::string& text) {
  std::vector<std::map<std::string, std::string>> rows;
  std::vector<std::string> columns;
  for (const std::string& line : lines_of(text)) {
    if (line.rfind("#", 0) == 0) continue;
    std::vector<std::string> fields;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    if (columns.empty()) {
      columns = fields;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < columns.size() && k < fields.size(); ++k)
      row[columns[k]] = fields[k];
    rows.push_back(row);
  }
  return rows;
}

using RunResult = testing_support::ProcessResult;

// The synthetic study: mu in {0.3, 0.5} x marker_sigma in {0, 1}, 50 samples each, plus one
// grid point (mu 0.7) with a single sample. q_w_D2 is +inf (not resisted) for every mu = 0.3
// sample; q_w_D1 is +inf for about one sample in ten.
struct Study {
  std::vector<std::int64_t> sample;
  std::vector<double> mu, sigma;
  std::vector<std::int32_t> grid_point;
  std::vector<bool> force_closure;
  std::vector<double> q_eps, q_w_d1, q_w_d2;
  std::vector<std::string> status;

  void add(std::int64_t s, double m, double sg, std::int32_t gp, double qe, double qw1,
           double qw2) {
    sample.push_back(s);
    mu.push_back(m);
    sigma.push_back(sg);
    grid_point.push_back(gp);
    force_closure.push_back(qe > 0.05);
    q_eps.push_back(qe);
    q_w_d1.push_back(qw1);
    q_w_d2.push_back(qw2);
    status.push_back("ok");
  }
};

Study make_study() {
  Study study;
  std::mt19937_64 engine(42);
  std::lognormal_distribution<double> lognormal(-2.0, 0.5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double inf = std::numeric_limits<double>::infinity();
  std::int64_t s = 0;
  std::int32_t gp = 0;
  for (double mu : {0.3, 0.5}) {
    for (double sigma : {0.0, 1.0}) {
      for (std::size_t i = 0; i < kSamplesPerPoint; ++i) {
        const double qe = lognormal(engine) * mu;
        const double qw1 = unit(engine) < 0.1 ? inf : 1.0 / (mu + unit(engine));
        const double qw2 = mu == 0.3 ? inf : 2.0 + unit(engine);
        study.add(s++, mu, sigma, gp, qe, qw1, qw2);
      }
      ++gp;
    }
  }
  study.add(s++, 0.7, 0.0, gp, 0.125, 2.5, 3.0);
  return study;
}

void write_study(const fs::path& path, const Study& study) {
  const TableSchema schema = {
      int64_column("sample", "", "sample index"),
      double_column("mu", "", "friction coefficient"),
      double_column("marker_sigma", "mm", "marker noise"),
      int32_column("grid_point", "", "grid point"),
      bool_column("force_closure", "force closure"),
      double_column("q_eps", "N", "Q_eps"),
      double_column("q_w_D1", "", "Q_w of D1"),
      double_column("q_w_D2", "", "Q_w of D2"),
      string_column("status", "status"),
  };
  RowBatch batch = RowBatch::for_schema(schema);
  batch.values<std::int64_t>(0) = study.sample;
  batch.values<double>(1) = study.mu;
  batch.values<double>(2) = study.sigma;
  batch.values<std::int32_t>(3) = study.grid_point;
  batch.values<bool>(4) = study.force_closure;
  batch.values<double>(5) = study.q_eps;
  batch.values<double>(6) = study.q_w_d1;
  batch.values<double>(7) = study.q_w_d2;
  batch.values<std::string>(8) = study.status;
  ParquetWriter writer;
  writer.open(path.string(), schema);
  writer.append(batch);
  writer.close();
}

class SummarizeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    study_ = make_study();
    results_ = dir_ / "results.parquet";
    write_study(results_, study_);
  }

  RunResult run(const std::string& args) const { return run_gwsweep("summarize " + args, dir_); }

  // A failing run: the status, one error line matching `pattern`, and no output file.
  void expect_error(const std::string& args, int status, const std::string& pattern) const {
    SCOPED_TRACE(args);
    const fs::path csv = dir_ / "must_not_exist.csv";
    const RunResult r = run(args + " --out " + quoted(csv.string()));
    EXPECT_EQ(r.status, status);
    const std::vector<std::string> lines = lines_of(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_EQ(lines[0].rfind("gwsweep: error: ", 0), 0u) << lines[0];
    EXPECT_TRUE(std::regex_search(lines[0], std::regex(pattern))) << lines[0];
    EXPECT_FALSE(fs::exists(csv));
    EXPECT_TRUE(r.out.empty()) << r.out;
  }

  // Mean of the finite q values of the rows with this mu (and marker_sigma, if given).
  double expected_mean(const std::vector<double>& column, double mu, double sigma) const {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < column.size(); ++i) {
      if (study_.mu[i] != mu || study_.sigma[i] != sigma || !std::isfinite(column[i])) continue;
      sum += column[i];
      ++n;
    }
    return sum / double(n);
  }

  testing_support::TempDir temp_{"summarize"};
  const fs::path dir_ = temp_.path();
  fs::path results_;
  Study study_;
};

TEST_F(SummarizeCli, TableOnStdoutAndSameNumbersInCsv) {
  const fs::path csv = dir_ / "summary.csv";
  const RunResult r = run(quoted(results_.string()) +
                          " --by mu,marker_sigma --metrics q_eps,q_w_D1 --resamples 500 --seed 9"
                          " --out " +
                          quoted(csv.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("500 resamples, seed 9, 95% intervals"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mean 95% BCa"), std::string::npos) << r.out;

  const std::string text = file_bytes(csv);
  EXPECT_NE(text.find("# gwsweep.summarize.resamples: 500\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# gwsweep.summarize.seed: 9\n"), std::string::npos);
  EXPECT_NE(text.find("# gwsweep.summarize.ci_level: 0.95\n"), std::string::npos);
  EXPECT_NE(text.find("# gwsweep.summarize.methods: percentile,bca\n"), std::string::npos);
  const auto rows = csv_rows(text);
  ASSERT_EQ(rows.size(), 5u * 2u);  // 5 grid points x 2 metrics
  // Groups sorted by mu then marker_sigma; metrics in request order.
  EXPECT_EQ(rows[0].at("mu"), "0.3");
  EXPECT_EQ(rows[0].at("marker_sigma"), "0");
  EXPECT_EQ(rows[0].at("metric"), "q_eps");
  EXPECT_EQ(rows[1].at("metric"), "q_w_D1");
  EXPECT_EQ(rows[8].at("mu"), "0.7");
  EXPECT_EQ(rows[0].at("n"), std::to_string(kSamplesPerPoint));
  EXPECT_NEAR(std::stod(rows[0].at("mean")), expected_mean(study_.q_eps, 0.3, 0.0),
              kMeanRelativeTolerance * std::abs(std::stod(rows[0].at("mean"))));
  EXPECT_NEAR(std::stod(rows[3].at("mean")), expected_mean(study_.q_w_d1, 0.3, 1.0),
              kMeanRelativeTolerance * std::abs(std::stod(rows[3].at("mean"))));
  // Every interval brackets its estimate; the resisted fraction is finite / all.
  for (const auto& row : rows) {
    for (const std::string stat : {"mean", "median"}) {
      const double estimate = std::stod(row.at(stat));
      EXPECT_LE(std::stod(row.at(stat + "_pct_lo")), estimate);
      EXPECT_GE(std::stod(row.at(stat + "_pct_hi")), estimate);
    }
    EXPECT_DOUBLE_EQ(std::stod(row.at("finite_fraction")),
                     std::stod(row.at("n_finite")) / std::stod(row.at("n")));
  }
  EXPECT_EQ(text.find("nan"), std::string::npos);
}

TEST_F(SummarizeCli, AllInfiniteGroupHasNoMeanAndAnInfiniteMedian) {
  const fs::path csv = dir_ / "summary.csv";
  const RunResult r =
      run(quoted(results_.string()) + " --by mu --metrics q_w_D2 --resamples 200 --out " +
          quoted(csv.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(file_bytes(csv));
  ASSERT_EQ(rows.size(), 3u);
  const auto& none = rows[0];  // mu = 0.3: every Q_w infinite
  EXPECT_EQ(none.at("mu"), "0.3");
  EXPECT_EQ(none.at("n_finite"), "0");
  EXPECT_EQ(none.at("finite_fraction"), "0");
  EXPECT_EQ(none.at("has_mean"), "false");
  EXPECT_EQ(none.at("mean"), "");
  EXPECT_EQ(none.at("mean_pct_lo"), "");
  EXPECT_EQ(none.at("sd"), "");
  EXPECT_EQ(none.at("median"), "inf");
  EXPECT_EQ(none.at("median_pct_lo"), "inf");
  EXPECT_EQ(none.at("median_bca_status"), "degenerate");
  EXPECT_EQ(rows[1].at("finite_fraction"), "1");
  // Terminal: '-' for the undefined mean, inf for the median, never nan.
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  EXPECT_TRUE(
      std::regex_search(r.out, std::regex(R"(0\.3 +100 +[0-9.]+ +q_w_D2 +0 +0 +- +- +- +- +inf)")))
      << r.out;
}

TEST_F(SummarizeCli, SingleSampleGroupHasADegenerateInterval) {
  const fs::path csv = dir_ / "summary.csv";
  const RunResult r =
      run(quoted(results_.string()) + " --by grid_point --metrics q_eps --resamples 100 --out " +
          quoted(csv.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(file_bytes(csv));
  ASSERT_EQ(rows.size(), 5u);
  const auto& single = rows[4];
  EXPECT_EQ(single.at("grid_point"), "4");
  EXPECT_EQ(single.at("n"), "1");
  EXPECT_EQ(single.at("mean"), "0.125");
  EXPECT_EQ(single.at("sd"), "");
  EXPECT_EQ(single.at("has_sd"), "false");
  for (const std::string end : {"mean_pct_lo", "mean_pct_hi", "mean_bca_lo", "mean_bca_hi",
                                "median_pct_lo", "median_bca_hi"})
    EXPECT_EQ(single.at(end), "0.125") << end;
  EXPECT_EQ(single.at("mean_bca_status"), "degenerate");
}

TEST_F(SummarizeCli, ParquetOutputHoldsTheSameNumbersAndTheSettings) {
  const fs::path csv = dir_ / "summary.csv", parquet = dir_ / "summary.parquet";
  const std::string args = quoted(results_.string()) + " --by mu --resamples 300 --seed 5 --out ";
  ASSERT_EQ(run(args + quoted(csv.string())).status, 0);
  const RunResult r = run(args + quoted(parquet.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  ParquetReader reader(parquet.string());
  std::map<std::string, std::string> kv;
  for (const KeyValue& e : reader.key_value_metadata()) kv[e.key] = e.value;
  EXPECT_EQ(kv["gwsweep.summarize.resamples"], "300");
  EXPECT_EQ(kv["gwsweep.summarize.seed"], "5");
  EXPECT_EQ(kv["gwsweep.summarize.methods"], "percentile,bca");
  const RowBatch batch = reader.read_all();
  const auto rows = csv_rows(file_bytes(csv));
  ASSERT_EQ(batch.num_rows(), rows.size());
  std::map<std::string, std::size_t> column;
  for (std::size_t c = 0; c < reader.schema().size(); ++c) column[reader.schema()[c].name] = c;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (const std::string name : {"mean_bca_lo", "median_pct_hi", "sd"}) {
      const bool defined = name == "sd" ? batch.values<bool>(column.at("has_sd"))[i]
                                        : batch.values<bool>(column.at("has_mean"))[i];
      const double value = batch.values<double>(column.at(name))[i];
      if (name == "median_pct_hi" || defined) {
        EXPECT_EQ(value, std::stod(rows[i].at(name))) << name << " row " << i;
      } else {
        EXPECT_EQ(rows[i].at(name), "");
      }
    }
  }
}

TEST_F(SummarizeCli, CompareGivesTheDifferenceOfMeans) {
  const fs::path csv = dir_ / "summary.csv";
  const RunResult r = run(quoted(results_.string()) +
                          " --by marker_sigma --metrics q_eps,q_w_D2 --compare mu=0.5,0.3 "
                          "--resamples 400 --out " +
                          quoted(csv.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("difference of means mu=0.3 minus mu=0.5"), std::string::npos) << r.out;
  const fs::path compare = dir_ / "summary.compare.csv";
  ASSERT_TRUE(fs::exists(compare));
  const auto rows = csv_rows(file_bytes(compare));
  ASSERT_EQ(rows.size(), 2u * 2u);  // marker_sigma in {0, 1} x 2 metrics
  const auto& q = rows[0];
  EXPECT_EQ(q.at("marker_sigma"), "0");
  EXPECT_EQ(q.at("metric"), "q_eps");
  EXPECT_EQ(q.at("a"), "0.5");
  const double expected =
      expected_mean(study_.q_eps, 0.3, 0.0) - expected_mean(study_.q_eps, 0.5, 0.0);
  EXPECT_NEAR(std::stod(q.at("difference")), expected, 1e-12);
  EXPECT_LE(std::stod(q.at("difference_pct_lo")), expected);
  EXPECT_GE(std::stod(q.at("difference_pct_hi")), expected);
  // mu = 0.3 never resists D2: no difference, never NaN.
  EXPECT_EQ(rows[1].at("has_difference"), "false");
  EXPECT_EQ(rows[1].at("difference"), "");
  // The summary table is grouped by marker_sigma and mu.
  const auto summary = csv_rows(file_bytes(csv));
  EXPECT_EQ(summary.size(), 5u * 2u);  // (0,0.3) (0,0.5) (0,0.7) (1,0.3) (1,0.5)
}

TEST_F(SummarizeCli, SameCsvOnOneAndTwoThreads) {
  const fs::path one = dir_ / "one.csv", two = dir_ / "two.csv";
  const std::string args = quoted(results_.string()) +
                           " --by marker_sigma --compare mu=0.3,0.5 --resamples 1000 --seed 3";
  ASSERT_EQ(run(args + " --threads 1 --out " + quoted(one.string())).status, 0);
  ASSERT_EQ(run(args + " --threads 2 --out " + quoted(two.string())).status, 0);
  EXPECT_EQ(file_bytes(one), file_bytes(two));
  EXPECT_EQ(file_bytes(dir_ / "one.compare.csv"), file_bytes(dir_ / "two.compare.csv"));
}

TEST_F(SummarizeCli, BadOptionsGiveOneClearLine) {
  const std::string file = quoted(results_.string());
  expect_error(file + " --by nope", kExitUsage,
               "--by: no column 'nope' in the file; columns: sample, mu, marker_sigma, grid_point, "
               "force_closure, q_eps, q_w_D1, q_w_D2, status$");
  expect_error(file + " --metrics q_eps,q_w_D9", kExitUsage,
               "--metrics: no column 'q_w_D9'.*q_w_D1");
  expect_error(file + " --metrics status", kExitUsage, "--metrics: column 'status' is not numeric");
  expect_error(file + " --ci 1.5", kExitUsage, "--ci.*must be in \\(0, 1\\)");
  expect_error(file + " --ci 0", kExitUsage, "--ci.*must be in \\(0, 1\\)");
  expect_error(file + " --ci abc", kExitUsage, "--ci.*not a number");
  expect_error(file + " --resamples 50", kExitUsage, "--resamples.*must be >= 100");
  expect_error(file + " --compare mu", kExitUsage, "--compare: expected COLUMN=A,B");
  expect_error(file + " --compare mu=0.5", kExitUsage, "--compare: expected COLUMN=A,B");
  expect_error(file + " --compare =0.3,0.5", kExitUsage, "--compare: expected COLUMN=A,B");
  expect_error(file + " --compare mu=0.3,0.5,0.7", kExitUsage, "--compare: expected COLUMN=A,B");
  expect_error(file + " --compare mu=0.3,0.9", kExitUsage,
               "--compare: no row has mu = 0.9; values: 0.3, 0.5, 0.7$");
  expect_error(file + " --compare nope=1,2", kExitUsage, "--compare: no column 'nope'");
  expect_error(file + " --by marker_sigma --compare mu=0.3,0.7", kExitUsage,
               "--compare: no row has mu = 0.7 in the group marker_sigma=1");
  expect_error(file + " --by mu --compare mu=0.3,0.5", kExitUsage, "also a --by column");
  expect_error(file + " --seed -1", kExitUsage, "--seed");
}

TEST_F(SummarizeCli, AnUnwritableOutputIsAnInputErrorAndPrintsNoTable) {
  const RunResult r = run(quoted(results_.string()) + " --resamples 100 --out " +
                          quoted((dir_ / "no_such_dir" / "s.csv").string()));
  EXPECT_EQ(r.status, kExitInputData);
  const std::vector<std::string> lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_TRUE(std::regex_search(lines[0], std::regex("^gwsweep: error: .*s\\.csv: cannot write")))
      << lines[0];
  EXPECT_TRUE(r.out.empty()) << r.out;
  const RunResult bad =
      run(quoted(results_.string()) + " --out " + quoted((dir_ / "s.txt").string()));
  EXPECT_EQ(bad.status, kExitUsage);
  EXPECT_TRUE(std::regex_search(
      bad.err, std::regex("^gwsweep: error: --out: .* must end in .csv or .parquet\n$")))
      << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "s.txt"));
}

TEST_F(SummarizeCli, FilesThatAreNotGwsweepsAreRefused) {
  const fs::path text = dir_ / "notes.parquet";
  std::ofstream(text) << "sample,q_eps\n0,0.5\n";
  expect_error(quoted(text.string()), kExitInputData,
               "notes\\.parquet: .*(not a Parquet file|too small)");
  expect_error(quoted((dir_ / "missing.parquet").string()), kExitInputData,
               "missing\\.parquet: cannot open");

  // A real Parquet file from another writer with a type gwsweep does not read: DuckDB stores the
  // literal 0.5 as a DECIMAL. (DuckDB files of gwsweep's types are read:
  // summarize_foreign_parquet_cli_test.cpp.)
  GWSWEEP_REQUIRE_DUCKDB();
  const fs::path node_dir = test::duckdb_reader_dir();
  const fs::path duck = dir_ / "duck.parquet";
  const std::string script =
      "import('@duckdb/node-api').then(async ({DuckDBInstance}) => {"
      " const c = await (await DuckDBInstance.create(':memory:')).connect();"
      " await c.run(\"COPY (SELECT range AS sample, 0.5 AS q_eps FROM range(10)) TO '" +
      duck.string() + "' (FORMAT parquet)\"); })";
  const std::string command = "cd " + quoted(node_dir.string()) + " && node -e " + quoted(script);
  const RunResult node = run_command(command, dir_);
  ASSERT_EQ(node.status, 0) << command << "\n" << node.err;
  ASSERT_TRUE(fs::exists(duck));
  expect_error(quoted(duck.string()), kExitInputData,
               "duck\\.parquet: column 'q_eps' has an unsupported logical type");
}

// 16 bytes of 0xff inside a data page: random doubles barely compress, so such damage used to
// reach the values and give a mean of -4.7e228 with exit status 0. Now the page's CRC refuses
// it, naming the row group, column and page.
TEST_F(SummarizeCli, ADamagedPageIsAnErrorNotAMean) {
  std::string bytes = file_bytes(results_);
  const std::int64_t chunk =
      ParquetReader(results_.string()).row_group(0).columns[5].data_page_offset;
  const parquet_format::DecodedPageHeader header = parquet_format::decode_page_header(
      std::string_view(bytes).substr(static_cast<std::size_t>(chunk)));
  ASSERT_GT(header.compressed_page_size, 64);
  std::memset(bytes.data() + chunk + static_cast<std::int64_t>(header.header_size) + 32, 0xFF, 16);
  const fs::path damaged = dir_ / "damaged.parquet";
  std::ofstream(damaged, std::ios::binary) << bytes;
  expect_error(quoted(damaged.string()) + " --metrics q_eps", kExitInputData,
               "damaged\\.parquet: row group 0, column 'q_eps': page 0 \\(offset " +
                   std::to_string(chunk) + "\\): CRC mismatch");
}

}  // namespace
