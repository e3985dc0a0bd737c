#pragma once
// Runs DuckDB (tests/support/duckdb_reader/read_parquet.mjs, through Node.js) on a Parquet file and
// returns what it read, so tests check the writer against an independent reader.

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "tests/support/json_value.hpp"

namespace gwsweep::test {

inline std::filesystem::path duckdb_reader_dir() {
  return std::filesystem::path(GWSWEEP_SOURCE_DIR) / "tests" / "support" / "duckdb_reader";
}

/// The one line a test fails with when the reader cannot run.
inline constexpr const char* kDuckDbMissing =
    "DuckDB for Node is not installed: run bash scripts/install-node-deps.sh";

/// Empty when the reader in `dir` can run (its node_modules holds @duckdb/node-api and `node` is
/// on PATH); otherwise kDuckDbMissing.
inline std::string duckdb_reader_problem(const std::filesystem::path& dir = duckdb_reader_dir()) {
  const bool installed = std::filesystem::exists(dir / "node_modules" / "@duckdb" / "node-api");
  if (!installed || std::system("command -v node >/dev/null 2>&1") != 0) return kDuckDbMissing;
  return "";
}

/// Fails the current test with kDuckDbMissing when the reader cannot run. A failure, not a skip:
/// these are the checks against an independent reader, and a green run must mean they ran
/// (docs/testing.md).
#define GWSWEEP_REQUIRE_DUCKDB()                                                 \
  do {                                                                           \
    const std::string duckdb_problem = ::gwsweep::test::duckdb_reader_problem(); \
    if (!duckdb_problem.empty()) GTEST_FAIL() << duckdb_problem;                 \
  } while (false)

/// A shell word: single-quoted, with embedded quotes escaped.
inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// What DuckDB reads from `parquet_file` (see read_parquet.mjs for the members), with `query`
/// over the view `t` in place of "select * from t" when given. Throws std::runtime_error with
/// the command when node fails (DuckDB's message goes to stderr), or kDuckDbMissing when the
/// reader cannot run.
inline JsonValue read_with_duckdb(const std::filesystem::path& parquet_file,
                                  const std::string& query = "") {
  if (const std::string problem = duckdb_reader_problem(); !problem.empty()) {
    throw std::runtime_error(problem);
  }
  std::string command = "node " + shell_quote((duckdb_reader_dir() / "read_parquet.mjs").string()) +
                        " " + shell_quote(parquet_file.string());
  if (!query.empty()) command += " --query " + shell_quote(query);
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run: " + command);
  std::string output;
  char buffer[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  const int status = ::pclose(pipe);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("DuckDB reader failed (status " + std::to_string(status) +
                             "): " + command);
  }
  return parse_json(output);
}

}  // namespace gwsweep::test
