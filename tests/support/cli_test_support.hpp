#pragma once
// Helpers shared by the end-to-end CLI tests: run the built gwsweep program with a shell command
// line, capture its exit status and output (tests/support/subprocess.hpp), and read its CSV
// tables back.

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/file_bytes.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep::cli_test {

namespace fs = std::filesystem;

inline constexpr int kExitInputData = 1;
inline constexpr int kExitUsage = 2;

using testing_support::file_bytes;
using testing_support::run_gwsweep;
using Result = testing_support::ProcessResult;

/// `text` single-quoted for the shell.
inline std::string quoted(const std::string& text) { return testing_support::shell_quoted(text); }

/// `text` with regex metacharacters escaped, to match it literally inside a regex.
inline std::string literal(const std::string& text) {
  static const std::regex metachars(R"([.^$|()\[\]{}*+?\\])");
  return std::regex_replace(text, metachars, R"(\$&)");
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Comma-separated fields of one line (no quoting: the tables tested here have plain ids).
inline std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  return fields;
}

/// The eval table as one map column -> text per row.
inline std::vector<std::map<std::string, std::string>> table_of(const std::string& text) {
  const std::vector<std::string> lines = lines_of(text);
  std::vector<std::map<std::string, std::string>> rows;
  if (lines.empty()) return rows;
  const std::vector<std::string> columns = fields_of(lines[0]);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> fields = fields_of(lines[i]);
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < fields.size() && k < columns.size(); ++k)
      row[columns[k]] = fields[k];
    rows.push_back(row);
  }
  return rows;
}

inline double number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

/// A test fixture with a fresh directory per test (a testing_support::TempDir), removed
/// afterwards; `write` puts a file in it.
class TempDirTest : public ::testing::Test {
 protected:
  /// Runs `gwsweep eval ARGS --out OUT` (ARGS already shell-quoted) and checks the failure
  /// contract: exit status, nothing on stdout, exactly one stderr line "gwsweep: error: " + a match
  /// of `message_regex`, no --out file created and an existing one left untouched, no temporary
  /// file left behind.
  void expect_eval_failure(const std::string& args, int status, const std::string& message_regex) {
    for (bool out_exists : {false, true}) {
      const fs::path out = dir_ / "out.csv";
      fs::remove(out);
      const std::string previous = "previous contents\n";
      if (out_exists) std::ofstream(out) << previous;
      const Result r = run_gwsweep("eval " + args + " --out " + quoted(out.string()), dir_);
      EXPECT_EQ(r.status, status) << r.err;
      EXPECT_EQ(r.out, "");
      const std::vector<std::string> err_lines = lines_of(r.err);
      ASSERT_EQ(err_lines.size(), 1u) << r.err;
      EXPECT_EQ(r.err.back(), '\n');
      EXPECT_TRUE(std::regex_match(err_lines[0], std::regex("gwsweep: error: " + message_regex)))
          << err_lines[0] << "\n  does not match: " << message_regex;
      if (out_exists)
        EXPECT_EQ(file_bytes(out), previous) << "an existing --out file must be left untouched";
      else
        EXPECT_FALSE(fs::exists(out)) << "--out must not be created on error";
      for (const auto& entry : fs::directory_iterator(dir_))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
            << "left behind: " << entry.path();
    }
  }

  /// Writes `text` to `name` in the test's directory and returns the path.
  std::string write(const std::string& name, const std::string& text) {
    return temp_.write(name, text).string();
  }

  testing_support::TempDir temp_{"cli_test"};
  const fs::path dir_ = temp_.path();
};

}  // namespace gwsweep::cli_test
