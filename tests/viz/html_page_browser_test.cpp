// The page writer and the browser harness together, in headless Chromium: a page with three.js
// and Vega-Lite opens offline with no error, draws its canvas and chart, and says so; and the
// harness catches what it must (a request leaving the page, a console error, a page that never
// gets ready).
#include "viz/html_page.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/browser_check.hpp"
#include "tests/support/temp_dir.hpp"
#include "viz/json_writer.hpp"

namespace gwsweep::viz {
namespace {

using gwsweep::test::browser_errors;
using gwsweep::test::check_page_in_browser;
using gwsweep::testing_support::TempDir;

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(HtmlPageBrowser, ThreeAndVegaPageOpensOfflineAndDraws) {
  GWSWEEP_REQUIRE_BROWSER();
  TempDir dir("browser");
  JsonWriter data;
  data.begin_object().member("title", "smoke").key("bars").begin_array();
  for (int i = 0; i < 4; ++i) {
    data.begin_object().member("label", std::string(1, static_cast<char>('a' + i)));
    data.member("value", i + 1).end_object();
  }
  data.end_array().end_object();
  HtmlPage page;
  page.title = "smoke";
  page.body_html =
      "<canvas id=\"smoke-canvas\" width=\"320\" height=\"240\"></canvas>"
      "<div id=\"smoke-chart\"></div>";
  page.data_json = data.text();
  page.classic_scripts.assign(vega_scripts().begin(), vega_scripts().end());
  page.modules.assign(three_modules().begin(), three_modules().end());
  page.modules.insert(page.modules.end(), vega_interpreter_modules().begin(),
                      vega_interpreter_modules().end());
  page.page_script = "src/smoke_view.js";
  write(dir.path() / "smoke.html", html_page_text(page));

  const auto result = check_page_in_browser(dir.path() / "smoke.html", R"([
      {"kind": "canvas", "selector": "#smoke-canvas", "minPixels": 2000},
      {"kind": "count", "selector": "#smoke-chart svg .mark-rect path", "min": 4, "max": 4}])",
                                            dir.path() / "smoke.png");
  EXPECT_EQ(result["ok"].boolean, true) << browser_errors(result);
  ASSERT_EQ(result["checks"].size(), 2u);
  EXPECT_TRUE(result["checks"][0]["ok"].boolean);
  EXPECT_TRUE(result["checks"][1]["ok"].boolean) << result["checks"][1]["value"].as_double();
  EXPECT_EQ(result["testInfo"]["revision"].as_string(), "187");
  EXPECT_TRUE(result["testInfo"]["charted"].boolean);
  EXPECT_GT(std::filesystem::file_size(dir.path() / "smoke.png"), 1000u);
}

// Hand-written pages, each with one fault the harness must report.
struct FaultyPage {
  const char* name;
  const char* body;
  const char* expected_error;
};

class HarnessCatches : public ::testing::TestWithParam<FaultyPage> {};

TEST_P(HarnessCatches, TheFault) {
  GWSWEEP_REQUIRE_BROWSER();
  TempDir dir("browser");
  const FaultyPage& p = GetParam();
  write(dir.path() / "page.html",
        std::string("<!DOCTYPE html><html><body>") + p.body + "</body></html>");
  // A short deadline: only the page that never gets ready waits for it.
  const auto result =
      check_page_in_browser(dir.path() / "page.html", "[]", dir.path() / "p.png", 1500);
  EXPECT_FALSE(result["ok"].boolean);
  EXPECT_NE(browser_errors(result).find(p.expected_error), std::string::npos)
      << browser_errors(result);
}

INSTANTIATE_TEST_SUITE_P(
    Pages, HarnessCatches,
    ::testing::Values(
        FaultyPage{
            "Request",
            "<img src=\"http://192.0.2.1/x.png\"><script>window.gwsweepReady = true;</script>",
            "request leaves the page: http://192.0.2.1/x.png"},
        FaultyPage{"ConsoleError",
                   "<script>console.error('boom'); window.gwsweepReady = true;</script>",
                   "console error: boom"},
        FaultyPage{"PageError", "<script>window.gwsweepReady = true; undefinedFunction();</script>",
                   "page error"},
        FaultyPage{"NeverReady", "<script>window.gwsweepState = 'stuck at step 2';</script>",
                   "stuck at step 2"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace gwsweep::viz
