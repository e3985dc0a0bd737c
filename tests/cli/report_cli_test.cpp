// End to end: `gwsweep report`. The page's numbers are summarize's and analyze's (compared as
// the very digits both print), its data block is valid JSON without a numeric infinity, and
// every bad use is one error line before any work, with nothing written.

#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/cli_test_support.hpp"
#include "tests/support/json_value.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gwsweep::cli_test;
using gwsweep::test::JsonValue;

const std::string kSource = GWSWEEP_SOURCE_DIR;

class ReportCli : public TempDirTest {
 protected:
  Result run(const std::string& args) { return run_gwsweep(args, dir_); }

  // A 6-D tripod study with a 2 x 2 sweep of mu and marker noise, 10 samples per grid point.
  std::string tripod_results() {
    const std::string study = write(
        "study.toml",
        "seed = 7\nobject = " + quoted(kSource + "/examples/objects/reference_apparatus.toml") +
            "\nsamples_per_point = 10\n"
            "[grasp]\nmarkers = [{finger = \"thumb\", position = [-44, 0, -15]},\n"
            "  {finger = \"index\", position = [22, 38, -15]},\n"
            "  {finger = \"middle\", position = [22, -38, -15]}]\n"
            "[disturbances]\nnames = [\"D1\", \"D4\"]\n"
            "[sweep]\nmu = [0.5, 1.0]\nmarker_sigma = [0, 2]\n");
    const std::string out = (dir_ / "tripod.parquet").string();
    const Result r = run("run " + quoted(study) + " --out " + quoted(out));
    EXPECT_EQ(r.status, 0) << r.err;
    return out;
  }

  // The data block of a page, as text (viz/html_page.hpp: <script type="application/json"
  // id="gwsweep-data">).
  static std::string data_text(const std::string& page_path) {
    const std::string page = file_bytes(page_path);
    const std::string open = "<script type=\"application/json\" id=\"gwsweep-data\">";
    const std::size_t start = page.find(open);
    EXPECT_NE(start, std::string::npos) << "no data block";
    if (start == std::string::npos) return "{}";
    const std::size_t end = page.find("</script>", start);
    return page.substr(start + open.size(), end - start - open.size());
  }
  static JsonValue page_data(const std::string& page_path) {
    return gwsweep::test::parse_json(data_text(page_path));
  }

  // A number of the JSON as the text summarize writes in CSV ("inf" for +inf, "" for null).
  static std::string text_of(const JsonValue& v) { return v.is_null() ? "" : v.text; }
};

TEST_F(ReportCli, SensitivityCurvesAreSummarizesNumbersDigitForDigit) {
  const std::string results = tripod_results();
  const std::string page = (dir_ / "report.html").string();
  const Result r =
      run("report " + quoted(results) + " --out " + quoted(page) + " --resamples 300 --seed 9");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");  // no progress lines when stderr is not a terminal
  const JsonValue data = page_data(page);
  EXPECT_EQ(data["rows"].as_int64(), 40);
  ASSERT_EQ(data["axes"].size(), 2u);

  for (std::size_t a = 0; a < 2; ++a) {
    const std::string axis = data["axes"][a].as_string();
    const std::string csv = (dir_ / (axis + ".csv")).string();
    const Result s =
        run("summarize " + quoted(results) + " --by " + axis +
            " --metrics q_eps,q_w_D1,q_w_D4 --resamples 300 --seed 9 --out " + quoted(csv));
    ASSERT_EQ(s.status, 0) << s.err;
    std::string body;
    for (const std::string& line : lines_of(file_bytes(csv)))
      if (!line.starts_with("#")) body += line + "\n";
    const auto rows = table_of(body);
    const JsonValue& groups = data["by_axis"][a]["summary"]["groups"];
    ASSERT_EQ(rows.size(), groups.size() * 3) << body;
    std::size_t k = 0;
    for (const JsonValue& group : groups.items) {
      for (const JsonValue& m : group["metrics"].items) {
        const auto& row = rows[k++];
        SCOPED_TRACE(axis + " " + row.at(axis) + " " + row.at("metric"));
        EXPECT_EQ(row.at(axis), group["key"][axis].text);
        EXPECT_EQ(row.at("metric"), m["metric"].as_string());
        EXPECT_EQ(row.at("mean"), text_of(m["mean"]));
        EXPECT_EQ(row.at("median"), text_of(m["median"]));
        EXPECT_EQ(row.at("n_finite"), m["finite"].text);
        if (!m["mean_ci"].is_null()) {
          EXPECT_EQ(row.at("mean_pct_lo"), m["mean_ci"]["percentile"][0].text);
          EXPECT_EQ(row.at("mean_pct_hi"), m["mean_ci"]["percentile"][1].text);
          EXPECT_EQ(row.at("mean_bca_lo"), m["mean_ci"]["bca"][0].text);
        }
        EXPECT_EQ(row.at("median_pct_lo"), m["median_ci"]["percentile"][0].text);
        EXPECT_EQ(row.at("median_pct_hi"), m["median_ci"]["percentile"][1].text);
        EXPECT_EQ(row.at("force_closure_fraction"), group["force_closure_fraction"].text);
      }
    }
  }
  // Infinite values travel as the string "inf", never as a number JSON does not have.
  const std::string block = data_text(page);
  EXPECT_EQ(block.find("Infinity"), std::string::npos);
  EXPECT_EQ(block.find("NaN"), std::string::npos);
}

TEST_F(ReportCli, TheVerdictsOfAStudyOfTrialsAreAnalyzesText) {
  const std::string study =
      write("trials_study.toml",
            "seed = 3\nobject = " + quoted(kSource + "/examples/objects/reference_apparatus.toml") +
                "\n[contact]\nmodel = \"sfc\"\ntorsion_length = 5.0\n[space]\nkind = \"slice\"\n"
                "[grasp]\ntrials = " +
                quoted(kSource + "/examples/trials/tiny_trials.csv") +
                "\nreplicates = 3\n[sweep]\nmu = [0.4, 0.6]\nmarker_sigma = [0, 2]\n"
                "[analysis]\nresamples = 500\npermutations = 500\n"
                "[[analysis.spread]]\nname = \"spread\"\nby = [\"subject\"]\n"
                "[[analysis.compare]]\nname = \"random_vs_blocked\"\nmetric = \"q_w_applied\"\n"
                "factor = \"condition\"\na = \"random\"\nb = \"blocked\"\n");
  const std::string results = (dir_ / "trials.parquet").string();
  ASSERT_EQ(run("run " + quoted(study) + " --out " + quoted(results)).status, 0);
  const std::string page = (dir_ / "trials.html").string();
  const Result r = run("report " + quoted(results) + " --out " + quoted(page) + " --resamples 200");
  ASSERT_EQ(r.status, 0) << r.err;
  const Result analyze = run("analyze " + quoted(results) + " --verdicts");
  ASSERT_EQ(analyze.status, 0) << analyze.err;
  const JsonValue data = page_data(page);
  EXPECT_EQ(data["analyses"]["verdicts_text"].as_string(), analyze.out);
  EXPECT_EQ(data["analyses"]["names"].size(), 2u);
  // 2 analyses x 4 grid points; the spread within each of the subjects.
  EXPECT_GE(data["analyses"]["rows"].size(), 8u);
}

TEST_F(ReportCli, BadUseIsOneErrorLineBeforeAnyWorkAndWritesNothing) {
  const std::string results = tripod_results();
  struct Case {
    std::string args;
    int status;
    std::string message;
  };
  const std::string missing_dir = (dir_ / "nowhere" / "r.html").string();
  const std::vector<Case> cases = {
      {quoted(results) + " --out " + quoted(missing_dir), kExitInputData,
       ".*nowhere.* does not exist"},
      {quoted(results) + " --out " + quoted(dir_.string()), kExitInputData,
       ".*: cannot write: it is a directory"},
      {quoted(results) + " --out " + quoted((dir_ / "r.parquet").string()), kExitUsage,
       "--out: '.*r\\.parquet' must end in \\.html"},
      {quoted(results) + " --out r.html --resamples 5", kExitUsage, ".*resamples.*"},
      {quoted(results) + " --out r.html --seed -1", kExitUsage, "--seed: '-1' is not an integer.*"},
      {quoted((dir_ / "absent.parquet").string()) + " --out r.html", kExitInputData,
       ".*absent\\.parquet.*"},
      {quoted(write("not.parquet", "hello")) + " --out r.html", kExitInputData,
       ".*not\\.parquet.*"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const Result r = run("report " + c.args);
    EXPECT_EQ(r.status, c.status) << r.err;
    const auto err_lines = lines_of(r.err);
    ASSERT_EQ(err_lines.size(), 1u) << r.err;
    EXPECT_TRUE(std::regex_match(err_lines[0], std::regex("gwsweep: error: " + c.message)))
        << err_lines[0];
    EXPECT_FALSE(fs::exists(dir_ / "r.html"));
    EXPECT_FALSE(fs::exists(dir_ / "r.parquet"));
  }
}

TEST_F(ReportCli, AnExistingPageIsReplacedWholeAndOnlyOnSuccess) {
  const std::string results = tripod_results();
  const std::string page = write("r.html", "old page\n");
  // A failing report (the input is not Parquet) leaves the old page as it was.
  ASSERT_NE(run("report " + quoted(write("bad.parquet", "x")) + " --out " + quoted(page)).status,
            0);
  EXPECT_EQ(file_bytes(page), "old page\n");
  ASSERT_EQ(run("report " + quoted(results) + " --out " + quoted(page) + " --resamples 100").status,
            0);
  const std::string text = file_bytes(page);
  EXPECT_TRUE(text.starts_with("<!DOCTYPE html>")) << text.substr(0, 40);
  EXPECT_TRUE(text.find("</html>") != std::string::npos);
}

}  // namespace
