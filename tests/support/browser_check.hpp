#pragma once
// Runs the browser harness (tests/support/browser/check_page.mjs: headless /usr/bin/chromium
// through puppeteer-core) on one HTML page and returns its JSON result, so C++ tests can check
// what a page drew (docs/visualisation.md, "How the browser tests work"). Tests that use it are
// labelled `browser` (their program's name ends in _browser_test).

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/support/duckdb_reader.hpp"  // shell_quote
#include "tests/support/json_value.hpp"

namespace gwsweep::test {

inline std::filesystem::path browser_harness_dir() {
  return std::filesystem::path(GWSWEEP_SOURCE_DIR) / "tests" / "support" / "browser";
}

/// Empty when the harness can run (puppeteer-core installed, node on PATH, Chromium present);
/// otherwise the one line a test fails with.
inline std::string browser_harness_problem() {
  if (!std::filesystem::exists(browser_harness_dir() / "node_modules" / "puppeteer-core") ||
      std::system("command -v node >/dev/null 2>&1") != 0)
    return "puppeteer-core for Node is not installed: run bash scripts/install-node-deps.sh";
  const char* chromium = std::getenv("GWSWEEP_CHROMIUM");
  if (!std::filesystem::exists(chromium ? chromium : "/usr/bin/chromium"))
    return "Chromium is not installed (/usr/bin/chromium): run bash scripts/install-deps.sh";
  return "";
}

/// Fails (never skips: a green run must mean the pages were opened) when the harness cannot run.
#define GWSWEEP_REQUIRE_BROWSER()                                                   \
  do {                                                                              \
    const std::string browser_problem = ::gwsweep::test::browser_harness_problem(); \
    if (!browser_problem.empty()) GTEST_FAIL() << browser_problem;                  \
  } while (false)

/// What check_page.mjs reports for `page` with the checks `checks_json` (a JSON list; see
/// check_page.mjs), the screenshot saved at `screenshot`: members ok, errors, checks (each with
/// its measured value), testInfo (the page's window.gwsweepTestInfo), readyMs, ms; the page
/// must set window.gwsweepReady within `ready_timeout_ms` of loading. A page that
/// fails its checks is a result with ok = false, not an exception; throws std::runtime_error
/// only when the harness itself cannot run or prints no result.
inline JsonValue check_page_in_browser(const std::filesystem::path& page,
                                       const std::string& checks_json,
                                       const std::filesystem::path& screenshot,
                                       int ready_timeout_ms = 20000) {
  if (const std::string problem = browser_harness_problem(); !problem.empty())
    throw std::runtime_error(problem);
  const std::filesystem::path checks_file = screenshot.string() + ".checks.json";
  std::ofstream(checks_file) << checks_json;
  const std::string command =
      "node " + shell_quote((browser_harness_dir() / "check_page.mjs").string()) + " " +
      shell_quote(page.string()) + " --checks " + shell_quote(checks_file.string()) +
      " --screenshot " + shell_quote(screenshot.string()) + " --timeout-ms " +
      std::to_string(ready_timeout_ms);
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run: " + command);
  std::string output;
  char buffer[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  const int status = ::pclose(pipe);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) > 1 || output.empty())
    throw std::runtime_error("browser harness failed (status " + std::to_string(status) +
                             "): " + command + "\n" + output);
  return parse_json(output);
}

/// The errors of a harness result as one text, for a failure message.
inline std::string browser_errors(const JsonValue& result) {
  std::string out;
  for (const JsonValue& e : result["errors"].items) out += e.as_string() + "\n";
  return out;
}

}  // namespace gwsweep::test
