// `gwsweep summarize` on Parquet files from another writer: a small study's results filtered by
// DuckDB (WHERE grid_mu = ...) into files of every codec, dictionary pages, DuckDB's v2
// encodings and several row groups. The summary of the DuckDB file must equal, number for number,
// the summary of the same rows through the original file (the same --by group).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "parquet/parquet_reader.hpp"
#include "tests/support/cli_test_support.hpp"
#include "tests/support/duckdb_reader.hpp"
#include "tests/support/duckdb_writer.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;
using testing_support::run_gwsweep;

const std::string kApparatus =
    std::string(GWSWEEP_SOURCE_DIR) + "/examples/objects/reference_apparatus.toml";

// The bundled tripod study, smaller: 2 x 2 grid points of 2100 samples (a filtered grid_mu holds 4200 rows: DuckDB cuts row groups at multiples of 2048 rows), disturbances D1 and D4.
std::string small_study() {
  return "seed = 7\nobject = \"" + kApparatus +
         "\"\nsamples_per_point = 2100\n"
         "[contact]\nmodel = \"pcwf\"\nedges = 8\n[space]\nkind = \"6d\"\n"
         "[grasp]\nmarkers = [\n"
         "  {finger = \"thumb\",  position = [-41.35, 0.0, -15.05]},\n"
         "  {finger = \"index\",  position = [20.67, 35.81, -15.05]},\n"
         "  {finger = \"middle\", position = [20.67, -35.81, -15.05]},\n]\n"
         "[disturbances]\nnames = [\"D1\", \"D4\"]\n"
         "[sweep]\nmu = [0.3, 0.5]\nmarker_sigma = [0, 2]\n";
}

// The CSV rows of a summary (the "# " provenance lines name the source file: left out).
std::vector<std::string> summary_rows(const testing_support::ProcessResult& r) {
  std::vector<std::string> rows;
  for (const std::string& line : cli_test::lines_of(r.out)) {
    if (line.rfind("# ", 0) != 0) rows.push_back(line);
  }
  return rows;
}

class SummarizeForeignParquet : public ::testing::TestWithParam<const char*> {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing_support::TempDir("summarize_foreign");
    results_ = dir_->path() / "results.parquet";
    const fs::path study = dir_->path() / "study.toml";
    std::ofstream(study) << small_study();
    const auto r = run_gwsweep("run " + cli_test::quoted(study.string()) + " --out " +
                                   cli_test::quoted(results_.string()) + " --threads 2",
                               dir_->path());
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }

  testing_support::ProcessResult summarize(const fs::path& file, const std::string& by) const {
    return run_gwsweep("summarize " + cli_test::quoted(file.string()) + " --by " + by +
                           " --resamples 200 --threads 2 --out -",
                       dir_->path());
  }

  static testing_support::TempDir* dir_;
  static fs::path results_;
};

testing_support::TempDir* SummarizeForeignParquet::dir_ = nullptr;
fs::path SummarizeForeignParquet::results_;

TEST_P(SummarizeForeignParquet, SameNumbersAsTheOriginalRows) {
  GWSWEEP_REQUIRE_DUCKDB();
  const fs::path theirs = dir_->path() / "filtered.parquet";
  // grid_mu = 0.5 holds the original's last two groups, the first two of the filtered file: the
  // bootstrap intervals agree to the last digit because their streams are named by the group's
  // values, not by its position (with positions they differed).
  test::write_with_duckdb(theirs, "select * from t where grid_mu = 0.5", GetParam(), results_);

  if (std::string(GetParam()).find("ROW_GROUP_SIZE") != std::string::npos) {
    EXPECT_GT(ParquetReader(theirs.string()).num_row_groups(), 1u);
  }

  const auto original = summarize(results_, "grid_mu,grid_marker_sigma");
  const auto filtered = summarize(theirs, "grid_mu,grid_marker_sigma");
  ASSERT_EQ(original.status, 0) << original.err;
  ASSERT_EQ(filtered.status, 0) << filtered.err;
  const std::vector<std::string> all = summary_rows(original);
  const std::vector<std::string> subset = summary_rows(filtered);
  ASSERT_FALSE(all.empty());
  std::vector<std::string> expected = {all.front()};  // the header
  for (const std::string& row : all) {
    if (row.rfind("0.5,", 0) == 0) expected.push_back(row);
  }
  ASSERT_EQ(expected.size(), 1 + 2 * 4u)
      << "2 groups x 4 metrics (q_eps, q_eps_signed, q_w_D1, q_w_D4)";
  EXPECT_EQ(subset, expected);
}

INSTANTIATE_TEST_SUITE_P(
    DuckDbOptions, SummarizeForeignParquet,
    ::testing::Values("COMPRESSION snappy", "COMPRESSION gzip", "COMPRESSION zstd",
                      "COMPRESSION uncompressed", "PARQUET_VERSION v2", "ROW_GROUP_SIZE 1000",
                      "PARQUET_VERSION v2, COMPRESSION gzip, ROW_GROUP_SIZE 1000"));

// A filtered file with a null: refused with the column and the count, and how to filter.
TEST_F(SummarizeForeignParquet, NullsAreRefusedWithTheCount) {
  GWSWEEP_REQUIRE_DUCKDB();
  const fs::path theirs = dir_->path() / "nulls.parquet";
  test::write_with_duckdb(theirs,
                          "select * replace (case when sample in (1, 5) then null else q_eps end "
                          "as q_eps) from t",
                          "", results_);
  const auto r = summarize(theirs, "grid_mu");
  EXPECT_EQ(r.status, cli_test::kExitInputData);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "gwsweep: error: " + theirs.string() +
                       ": column 'q_eps' has 2 nulls: gwsweep needs complete columns; filter "
                       "them out, e.g. WHERE q_eps IS NOT NULL\n");
}

}  // namespace
}  // namespace gwsweep
