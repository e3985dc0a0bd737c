// OutputSet: the outputs of one command appear together or not at all. Nothing reaches a final
// path until every output is written; a missing one leaves the old files as they were; staged
// files never outlive the set.

#include "io/output_set.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "io/durable_file.hpp"
#include "tests/support/file_bytes.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;
using testing_support::file_bytes;

std::size_t files_in(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

TEST(OutputSet, BothFilesAppearOnlyAtCommit) {
  testing_support::TempDir dir("output_set");
  const std::string a = dir.file("t.csv").string(), b = dir.file("t.compare.csv").string();
  OutputSet set;
  const OutputTarget staged_a = set.stage(regular_file_target(a));
  const OutputTarget staged_b = set.stage(regular_file_target(b));
  EXPECT_EQ(staged_a.named, a);
  EXPECT_NE(staged_a.path, a);
  write_output(staged_a, "table a\n");
  write_output(staged_b, "table b\n");
  EXPECT_FALSE(fs::exists(a));
  EXPECT_FALSE(fs::exists(b));
  set.commit();
  EXPECT_EQ(file_bytes(a), "table a\n");
  EXPECT_EQ(file_bytes(b), "table b\n");
  EXPECT_EQ(files_in(dir.path()), 2u) << "no staged file is left";
}

TEST(OutputSet, AnOutputNeverWrittenLeavesTheOldFilesAndNoStagedOnes) {
  testing_support::TempDir dir("output_set");
  const std::string a = dir.file("t.csv").string(), b = dir.file("t.compare.csv").string();
  write_output(regular_file_target(a), "old a\n");
  write_output(regular_file_target(b), "old b\n");
  {
    OutputSet set;
    write_output(set.stage(regular_file_target(a)), "new a\n");
    set.stage(regular_file_target(b));  // its writer failed: nothing was written
    EXPECT_THROW(set.commit(), std::runtime_error);
  }
  EXPECT_EQ(file_bytes(a), "old a\n");
  EXPECT_EQ(file_bytes(b), "old b\n");
  EXPECT_EQ(files_in(dir.path()), 2u);
}

TEST(OutputSet, WithoutCommitTheStagedFilesAreRemoved) {
  testing_support::TempDir dir("output_set");
  {
    OutputSet set;
    write_output(set.stage(regular_file_target(dir.file("x.csv").string())), "x\n");
    EXPECT_EQ(files_in(dir.path()), 1u);
  }  // e.g. an exception from the second table's writer
  EXPECT_EQ(files_in(dir.path()), 0u);
}

TEST(OutputSet, StreamsCannotBeStaged) {
  OutputSet set;
  EXPECT_THROW(set.stage(OutputTarget{OutputKind::standard_output, "-", "-"}),
               std::invalid_argument);
}

}  // namespace
}  // namespace gwsweep
