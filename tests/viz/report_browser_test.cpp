// The pages of `gwsweep report` in headless Chromium (tests/support/browser_check.hpp): the
// bundled tripod study and a study of trials open with no console error and no request, and
// draw the charts and marks that their data asks for, counted here from the data block
// independently of the page script.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "jobs/result_row_grasp.hpp"
#include "parquet/parquet_reader.hpp"
#include "tests/support/browser_check.hpp"
#include "tests/support/file_bytes.hpp"
#include "tests/support/json_value.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"
#include "viz/result_row_scene.hpp"

namespace {

namespace fs = std::filesystem;
using gwsweep::test::JsonValue;
using gwsweep::testing_support::run_gwsweep;
using gwsweep::testing_support::shell_quoted;

const std::string kSource = GWSWEEP_SOURCE_DIR;

JsonValue page_data(const fs::path& page_path) {
  const std::string page = gwsweep::testing_support::file_bytes(page_path);
  const std::string open = "<script type=\"application/json\" id=\"gwsweep-data\">";
  const std::size_t start = page.find(open);
  if (start == std::string::npos)
    throw std::runtime_error("no data block in " + page_path.string());
  const std::size_t end = page.find("</script>", start);
  return gwsweep::test::parse_json(page.substr(start + open.size(), end - start - open.size()));
}

bool plottable(const JsonValue& v) { return v.kind == JsonValue::Kind::number; }

std::string count_check(const std::string& selector, std::size_t expected) {
  std::string quoted_selector;
  for (char c : selector) quoted_selector += c == '"' ? std::string("\\\"") : std::string(1, c);
  return "{\"kind\":\"count\",\"selector\":\"" + quoted_selector +
         "\",\"min\":" + std::to_string(expected) + ",\"max\":" + std::to_string(expected) + "}";
}

// The checks a report's data asks for: one chart per histogram with a finite value, one per
// (axis, metric), one of the fractions, one per compare; the marks of each.
struct ExpectedPage {
  std::string checks = "[";
  std::size_t charts = 0;
  void add(const std::string& check) { checks += (checks.size() > 1 ? "," : "") + check; }
};

ExpectedPage expected_for(const JsonValue& data) {
  ExpectedPage page;
  const std::string chart = "div.chart";
  // Fractions: a point per grid point and fraction.
  const JsonValue& fractions = data["fractions"]["groups"];
  if (fractions.size() > 0) {
    ++page.charts;
    page.add(count_check(chart + "[data-chart=fractions] .mark-symbol.role-mark path",
                         fractions.size() * fractions[0]["metrics"].size()));
  }
  for (const JsonValue& h : data["histograms"].items) {
    if (h["edges"].size() == 0) continue;
    ++page.charts;
    page.add(count_check(chart + "[data-chart=histogram][data-metric=" + h["metric"].as_string() +
                             "] .mark-rect.role-mark path",
                         h["edges"].size() - 1));
  }
  for (const JsonValue& entry : data["by_axis"].items) {
    const std::string axis = entry["axis"].as_string();
    for (std::size_t m = 0; m < data["metrics"].size(); ++m) {
      const std::string metric = data["metrics"][m].as_string();
      std::size_t points = 0;
      for (const JsonValue& g : entry["summary"]["groups"].items) {
        const JsonValue& s = g["metrics"][m];
        points += plottable(s["mean"]) + plottable(s["median"]);
      }
      ++page.charts;
      page.add(count_check(chart + "[data-chart=sensitivity][data-metric=" + metric +
                               "][data-axis=" + axis + "] .mark-symbol.role-mark path",
                           points));
      // The CI bands: one area per statistic drawn.
      page.add(count_check(chart + "[data-chart=sensitivity][data-metric=" + metric +
                               "][data-axis=" + axis + "] .mark-area.role-mark path",
                           2));
    }
  }
  if (!data["analyses"].is_null()) {
    const JsonValue& a = data["analyses"];
    for (std::size_t k = 0; k < a["names"].size(); ++k) {
      if (a["kinds"][k].as_string() != "compare") continue;
      std::size_t defined = 0;
      for (const JsonValue& row : a["rows"].items)
        defined += row["analysis"].as_int64() == static_cast<std::int64_t>(k) &&
                   row["defined"].boolean && plottable(row["difference"]);
      ++page.charts;
      page.add(count_check("div.analysis[data-analysis=" + a["names"][k].as_string() +
                               "] .mark-symbol.role-mark path",
                           defined));
    }
    page.add(count_check("pre.verdicts", 1));
  }
  page.add(count_check("div.chart > svg", page.charts));
  // The chosen samples' GWS pictures: one canvas each, and each canvas drawn (not blank).
  std::size_t pictures = 0;
  for (const JsonValue& sample : data["samples"].items) pictures += !sample["picture"].is_null();
  page.add(count_check("#samples canvas.gws-canvas", pictures));
  for (std::size_t k = 1; k <= pictures; ++k)
    page.add("{\"kind\":\"canvas\",\"selector\":\"#gws-panels .gws-panel:nth-child(" +
             std::to_string(k) + ") canvas.gws-canvas\",\"minPixels\":2000}");
  page.checks += "]";
  return page;
}

class ReportBrowser : public ::testing::Test {
 protected:
  // Runs STUDY, reports it, opens the report; returns the data block and the harness result.
  void open_report(const std::string& study, const std::string& name) {
    const fs::path results = dir_ / (name + ".parquet");
    const fs::path page = dir_ / (name + ".html");
    auto r = run_gwsweep("run " + shell_quoted(study) + " --out " + shell_quoted(results.string()),
                         dir_);
    ASSERT_EQ(r.status, 0) << r.err;
    r = run_gwsweep("report " + shell_quoted(results.string()) + " --out " +
                        shell_quoted(page.string()) + " --resamples 200",
                    dir_);
    ASSERT_EQ(r.status, 0) << r.err;
    data_ = page_data(page);
    results_ = results;
    expected_ = expected_for(data_);
    result_ = gwsweep::test::check_page_in_browser(page, expected_.checks, dir_ / (name + ".png"));
  }

  // The three pictures (nominal, best, worst): the vertices the page put into WebGL are those of
  // its data, and those are the kernel's hull of the row rebuilt from the file here
  // (make_gws_scene: tests/viz/gws_scene_test.cpp holds it to the kernel and to Qhull).
  void expect_pictures_are_the_kernels(const std::string& space) {
    gwsweep::ParquetReader reader(results_.string());
    const gwsweep::TableSchema schema = reader.schema();
    const gwsweep::RowBatch rows = reader.read_all();
    const std::vector<gwsweep::KeyValue> metadata = reader.key_value_metadata();
    const gwsweep::ResultRowGrasps grasps(results_.string(), schema, rows, metadata);
    const JsonValue& drawn = result_["testInfo"]["pictures"];
    ASSERT_EQ(drawn.size(), 3u);
    ASSERT_EQ(data_["gws"]["grasps"].size(), 3u);
    const auto& ids = rows.values<std::int64_t>(0);
    for (std::size_t k = 0; k < 3; ++k) {
      const JsonValue& sample = data_["samples"][k];
      const JsonValue& grasp = data_["gws"]["grasps"][k];
      EXPECT_EQ(drawn[k]["role"].as_string(), sample["role"].as_string());
      EXPECT_EQ(grasp["space"].as_string(), space);
      const std::size_t row = static_cast<std::size_t>(
          std::find(ids.begin(), ids.end(), sample["sample"].as_int64()) - ids.begin());
      const gwsweep::ResultRowGrasp g = grasps.rebuild(row);
      gwsweep::GraspEvalOptions options = g.options;
      options.space = gwsweep::viz::default_drawn_space(g.options);
      const gwsweep::viz::GwsScene kernel =
          gwsweep::viz::make_gws_scene("k", g.contacts, options, g.disturbances);
      ASSERT_EQ(grasp["vertices"].size(), kernel.vertices.size());
      ASSERT_EQ(drawn[k]["drawnVertices"].size(), kernel.vertices.size());
      for (std::size_t i = 0; i < kernel.vertices.size(); ++i)
        for (int c = 0; c < 3; ++c) {
          EXPECT_EQ(grasp["vertices"][i][c].as_double(), kernel.vertices[i][c]);
          // WebGL holds 32-bit floats.
          EXPECT_NEAR(drawn[k]["drawnVertices"][i][c].as_double(), kernel.vertices[i][c], 1e-6);
        }
      EXPECT_EQ(grasp["qEps"].as_double(), kernel.quality.q_eps);
    }
  }

  void expect_every_check_passed() {
    EXPECT_TRUE(result_["ok"].boolean) << gwsweep::test::browser_errors(result_);
    EXPECT_EQ(result_["errors"].size(), 0u) << gwsweep::test::browser_errors(result_);
    for (const JsonValue& c : result_["checks"].items)
      EXPECT_TRUE(c["ok"].boolean) << c["selector"].as_string() << ": found " << c["value"].text
                                   << ", expected " << c["min"].text;
    EXPECT_EQ(result_["checks"].size(),
              std::count(expected_.checks.begin(), expected_.checks.end(), '{'));
  }

  gwsweep::testing_support::TempDir temp_{"report_browser"};
  const fs::path dir_ = temp_.path();
  JsonValue data_, result_;
  fs::path results_;
  ExpectedPage expected_;
};

TEST_F(ReportBrowser, TheBundledTripodStudyOpensOfflineWithEveryChart) {
  GWSWEEP_REQUIRE_BROWSER();
  open_report(kSource + "/examples/studies/reference_tripod_study.toml", "tripod");
  // 1 fractions chart + 5 histograms (q_eps, q_w_D1..D4) + 2 axes x 5 metrics.
  EXPECT_EQ(expected_.charts, 16u);
  expect_every_check_passed();
  EXPECT_EQ(result_["testInfo"]["charts"].size(), 16u);
  // The study is in 6d space: its samples are drawn in the paper's slice, the file's 6-D values
  // noted beside.
  expect_pictures_are_the_kernels("slice");
  EXPECT_EQ(data_["gws"]["grasps"][0]["note"].as_string().rfind(
                "drawn in slice space; the file's (6d) values: q_eps = ", 0),
            0u);
}

TEST_F(ReportBrowser, AStudyOfTrialsShowsItsAnalyses) {
  GWSWEEP_REQUIRE_BROWSER();
  const fs::path study = dir_ / "trials_study.toml";
  std::ofstream(study)
      << "seed = 3\nobject = "
      << shell_quoted(kSource + "/examples/objects/reference_apparatus.toml")
      << "\n[contact]\nmodel = \"sfc\"\ntorsion_length = 5.0\n[space]\nkind = \"slice\"\n"
         "[grasp]\ntrials = "
      << shell_quoted(kSource + "/examples/trials/tiny_trials.csv")
      << "\nreplicates = 3\n[sweep]\nmu = [0.4, 0.6]\nmarker_sigma = [0, 2]\n"
         "[analysis]\nresamples = 300\npermutations = 300\n"
         "[[analysis.spread]]\nname = \"spread\"\nby = [\"subject\"]\n"
         "[[analysis.compare]]\nname = \"random_vs_blocked\"\nmetric = \"q_w_applied\"\n"
         "factor = \"condition\"\na = \"random\"\nb = \"blocked\"\n";
  open_report(study.string(), "trials");
  ASSERT_FALSE(data_["analyses"].is_null());
  expect_every_check_passed();
  // In the study's own slice the pictures' values are the stored ones (the page says so).
  expect_pictures_are_the_kernels("slice");
  for (const JsonValue& grasp : data_["gws"]["grasps"].items)
    EXPECT_EQ(grasp["note"].as_string(), "Q_eps and every Q_w equal the values stored in the file");
}

}  // namespace
