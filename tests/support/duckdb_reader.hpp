#pragma once
// Runs DuckDB (tests/support/duckdb_reader/read_parquet.mjs, through Node.js) on a Parquet file and
// returns what it read, so tests check the writer against an independent reader.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "tests/support/json_value.hpp"

namespace gwsweep::test {

inline std::filesystem::path duckdb_reader_dir() {
  return std::filesystem::path(GWSWEEP_SOURCE_DIR) / "tests" / "support" / "duckdb_reader";
}

/// Empty when the reader can run; otherwise what to do about it. Tests assert on this, so a
/// missing install fails loudly instead of skipping the checks that matter most.
inline std::string duckdb_reader_problem() {
  if (!std::filesystem::exists(duckdb_reader_dir() / "node_modules" / "@duckdb" / "node-api")) {
    return "DuckDB for Node is not installed in " + duckdb_reader_dir().string() +
           "; run scripts/install-node-deps.sh";
  }
  return "";
}

/// A shell word: single-quoted, with embedded quotes escaped.
inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// What DuckDB reads from `parquet_file` (see read_parquet.mjs for the members), with `query`
/// over the view `t` in place of "select * from t" when given. Throws std::runtime_error with
/// the command when node fails (DuckDB's message goes to stderr).
inline JsonValue read_with_duckdb(const std::filesystem::path& parquet_file,
                                  const std::string& query = "") {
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
