// ParquetWriter checkpoints and resume: a writer suspended (or killed) after a checkpoint and
// resumed from checkpoint_footer() and checkpoint_bytes() writes the same bytes as one that never
// stopped; a torn tail is cut off; a partial file shorter than its checkpoint is refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "parquet/parquet_metadata_decoder.hpp"
#include "parquet/parquet_writer.hpp"

#include "tests/support/file_bytes.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;

using testing_support::file_bytes;

const TableSchema kSchema = {int64_column("sample", "", "index"),
                             double_column("q", "N", "a value"), string_column("status", "text")};

RowBatch rows(std::int64_t begin, std::int64_t end) {
  RowBatch b = RowBatch::for_schema(kSchema);
  for (std::int64_t i = begin; i < end; ++i) {
    b.values<std::int64_t>(0).push_back(i);
    b.values<double>(1).push_back(i % 7 == 0 ? HUGE_VAL : 0.25 * static_cast<double>(i));
    b.values<std::string>(2).push_back(i % 3 ? "ok" : "projection_failed");
  }
  return b;
}

ParquetWriterOptions options() {
  ParquetWriterOptions o;
  o.row_group_rows = 100;
  return o;
}

TEST(ParquetWriterResume, SuspendedAndResumedWriterWritesTheSameBytes) {
  const testing_support::TempDir dir("resume");
  const std::string whole = dir.file("whole.parquet"), resumed = dir.file("resumed.parquet");
  {
    ParquetWriter w;
    w.open(whole, kSchema, options(), {{"k", "v"}});
    w.append(rows(0, 250));
    w.close();
  }
  std::string footer;
  std::uint64_t bytes = 0;
  {
    ParquetWriter w;
    w.open(resumed, kSchema, options(), {{"k", "v"}});
    w.append(rows(0, 200));
    w.checkpoint();
    footer = w.checkpoint_footer();
    bytes = w.checkpoint_bytes();
    w.suspend();
    EXPECT_FALSE(w.is_open());
  }
  ASSERT_TRUE(fs::exists(resumed + ".partial"));
  // A torn tail, as a kill -9 in the middle of the next row group leaves.
  std::ofstream(resumed + ".partial", std::ios::app | std::ios::binary) << "torn";
  {
    ParquetWriter w;
    w.resume(resumed, kSchema, options(), {{"k", "v"}},
             parquet_format::decode_file_metadata(footer).row_groups, bytes);
    EXPECT_EQ(w.num_rows(), 200u);
    EXPECT_EQ(w.num_row_groups(), 2u);
    w.append(rows(200, 250));
    w.close();
  }
  EXPECT_EQ(file_bytes(whole), file_bytes(resumed));
  fs::remove(whole);
  fs::remove(resumed);
}

TEST(ParquetWriterResume, RefusesAPartialFileShorterThanItsCheckpoint) {
  const testing_support::TempDir dir("resume");
  const std::string path = dir.file("short.parquet");
  std::ofstream(path + ".partial") << "PAR1";
  ParquetWriter w;
  EXPECT_THROW(w.resume(path, kSchema, options(), {}, {}, 1000), std::runtime_error);
  EXPECT_TRUE(fs::exists(path + ".partial"));  // left for the user to look at
  fs::remove(path + ".partial");
  EXPECT_THROW(w.resume(path, kSchema, options(), {}, {}, 4), std::runtime_error);  // missing
}

}  // namespace
}  // namespace gwsweep
