#pragma once
// Writes Parquet files with DuckDB (tests/support/duckdb_reader/write_parquet.mjs, through
// Node.js), so tests can hold our reader to files from another writer.

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "tests/support/duckdb_reader.hpp"

namespace gwsweep::test {

/// COPY (`sql`) TO `out` (FORMAT PARQUET, `options`). With `from` set, the view `t` in `sql` is
/// that Parquet file's rows. Throws std::runtime_error when DuckDB fails or cannot run.
inline void write_with_duckdb(const std::filesystem::path& out, const std::string& sql,
                              const std::string& options = "",
                              const std::filesystem::path& from = {}) {
  if (const std::string problem = duckdb_reader_problem(); !problem.empty()) {
    throw std::runtime_error(problem);
  }
  std::string command = "node " + shell_quote((duckdb_reader_dir() / "write_parquet.mjs").string());
  if (!from.empty()) command += " --from " + shell_quote(from.string());
  command += " " + shell_quote(out.string()) + " " + shell_quote(sql);
  if (!options.empty()) command += " " + shell_quote(options);
  if (std::system(command.c_str()) != 0) {
    throw std::runtime_error("DuckDB writer failed: " + command);
  }
}

}  // namespace gwsweep::test
