#pragma once
// Helpers shared by the end-to-end CLI tests: run the built gwsweep program with a shell command
// line, capture its exit status and output, and read its CSV tables back.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace gwsweep::cli_test {

namespace fs = std::filesystem;

inline constexpr int kExitInputData = 1;
inline constexpr int kExitUsage = 2;

/// `text` single-quoted for the shell.
inline std::string quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// `text` with regex metacharacters escaped, to match it literally inside a regex.
inline std::string literal(const std::string& text) {
  static const std::regex metachars(R"([.^$|()\[\]{}*+?\\])");
  return std::regex_replace(text, metachars, R"(\$&)");
}

inline std::string contents_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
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
    for (std::size_t k = 0; k < fields.size() && k < columns.size(); ++k) row[columns[k]] = fields[k];
    rows.push_back(row);
  }
  return rows;
}

inline double number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs `gwsweep ARGS` (ARGS already shell-quoted), capturing stdout and stderr through files in
/// `scratch_dir`, which are removed afterwards.
inline Result run_gwsweep(const std::string& args, const fs::path& scratch_dir) {
  const fs::path out = scratch_dir / "stdout.txt";
  const fs::path err = scratch_dir / "stderr.txt";
  const std::string command = quoted(GWSWEEP_BINARY) + " " + args + " >" + quoted(out.string()) +
                              " 2>" + quoted(err.string());
  const int raw = std::system(command.c_str());
  Result result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = contents_of(out);
  result.err = contents_of(err);
  fs::remove(out);
  fs::remove(err);
  return result;
}

/// A test fixture with a fresh directory per test (named after the test and the process), removed
/// afterwards; `write` puts a file in it.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gwsweep_cli_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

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
        EXPECT_EQ(contents_of(out), previous) << "an existing --out file must be left untouched";
      else
        EXPECT_FALSE(fs::exists(out)) << "--out must not be created on error";
      for (const auto& entry : fs::directory_iterator(dir_))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
            << "left behind: " << entry.path();
    }
  }

  /// Writes `text` to `name` in the test's directory and returns the path.
  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }

  fs::path dir_;
};

}  // namespace gwsweep::cli_test
