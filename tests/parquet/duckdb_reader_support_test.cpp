// The DuckDB-for-Node checks (tests/support/duckdb_reader.hpp) fail with one clear line when the
// reader is not installed, rather than with a failed node command or an assertion on a path.

#include "tests/support/duckdb_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

TEST(DuckDbReaderSupport, AMissingInstallIsNamedInOneLine) {
  const testing_support::TempDir empty{"duckdb"};  // a reader folder without node_modules
  const std::string problem = test::duckdb_reader_problem(empty.path());
  EXPECT_EQ(problem, "DuckDB for Node is not installed: run bash scripts/install-node-deps.sh");
  EXPECT_EQ(problem.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace gwsweep
