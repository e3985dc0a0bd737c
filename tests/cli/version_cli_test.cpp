// The configured version header (gwsweep/version.hpp, cmake/gwsweep_build_info.cmake) and the
// program agree: `gwsweep --version` prints GWSWEEP_VERSION, which is MAJOR.MINOR.PATCH, and the
// source commit is a git hash (with "-dirty" for a changed checkout) or "unknown". scripts/test-install.sh checks the installed copy.
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "gwsweep/version.hpp"
#include "parquet/parquet_writer.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

using gwsweep::testing_support::run_gwsweep;
using gwsweep::testing_support::TempDir;

TEST(VersionHeader, VersionIsMajorMinorPatch) {
  EXPECT_EQ(std::string(GWSWEEP_VERSION), std::to_string(GWSWEEP_VERSION_MAJOR) + "." +
                                              std::to_string(GWSWEEP_VERSION_MINOR) + "." +
                                              std::to_string(GWSWEEP_VERSION_PATCH));
}

TEST(VersionHeader, SourceCommitIsAGitHashOrUnknown) {
  const std::string commit = GWSWEEP_SOURCE_COMMIT;
  EXPECT_TRUE(commit == "unknown" || std::regex_match(commit, std::regex("[0-9a-f]{40}(-dirty)?")))
      << commit;
}

TEST(VersionHeader, ProgramPrintsTheHeadersVersion) {
  const TempDir dir;
  const auto r = run_gwsweep("--version", dir.path());
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, std::string("gwsweep ") + GWSWEEP_VERSION + "\n");
  EXPECT_EQ(r.err, "");
}

TEST(VersionHeader, ParquetFilesRecordTheHeadersVersion) {
  EXPECT_EQ(gwsweep::parquet_created_by(), std::string("gwsweep version ") + GWSWEEP_VERSION);
}

}  // namespace
