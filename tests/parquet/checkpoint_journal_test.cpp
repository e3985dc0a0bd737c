// The checkpoint journal: records read back as written; the file only ever grows by one record
// per checkpoint (the old checkpoint file rewrote the whole footer each time); a record torn at
// any byte, or damaged, is ignored with everything after it, and reopen() cuts it off so the
// next record follows the valid ones; what is not a journal, or does not hang together, is
// refused naming the file.
#include "parquet/checkpoint_journal.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "parquet/parquet_metadata.hpp"
#include "tests/support/file_bytes.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;
using parquet_format::RowGroupMetaData;
using testing_support::file_bytes;

// Row group `index` of a file whose groups each take 1000 bytes after the magic.
RowGroupMetaData group(std::int64_t index) {
  RowGroupMetaData g;
  g.num_rows = 16;
  g.ordinal = static_cast<std::int32_t>(index);
  g.file_offset = 4 + 1000 * index;
  g.total_byte_size = 1200;
  g.total_compressed_size = 1000;
  parquet_format::ColumnChunkMetaData c;
  c.type = PhysicalType::float64;
  c.path = "q_w";
  c.codec = parquet_format::Codec::zstd;
  c.num_values = 16;
  c.total_uncompressed_size = 1200;
  c.total_compressed_size = 1000;
  c.data_page_offset = g.file_offset;
  c.statistics.min_value = std::string(8, 'a');
  c.statistics.max_value = std::string(8, 'b');
  c.statistics.nan_count = 0;
  g.columns.push_back(c);
  return g;
}

std::uint64_t end_of(std::int64_t index) {
  return static_cast<std::uint64_t>(4 + 1000 * (index + 1));
}

const CheckpointJournalHeader kHeader{16, "footer bytes without row groups"};

class CheckpointJournalTest : public ::testing::Test {
 protected:
  testing_support::TempDir temp_{"journal"};
  std::string path_ = temp_.file("out.parquet.partial.checkpoint").string();
  // A journal of `n` row groups, written as the runner does; returns each record's bytes.
  std::vector<std::string> write(std::int64_t n) {
    std::vector<std::string> records;
    CheckpointJournal journal;
    for (std::int64_t i = 0; i < n; ++i) {
      records.push_back(checkpoint_journal::encode_row_group(group(i), end_of(i)));
      if (i == 0) {
        journal.create(path_, checkpoint_journal::encode_start(kHeader), records[0]);
      } else {
        journal.append(records.back());
      }
    }
    return records;
  }
};

TEST_F(CheckpointJournalTest, ReadsBackWhatWasWritten) {
  write(5);
  const CheckpointJournalContents c = read_checkpoint_journal(path_);
  EXPECT_EQ(c.header.row_group_rows, 16u);
  EXPECT_EQ(c.header.footer, kHeader.footer);
  ASSERT_EQ(c.row_groups.size(), 5u);
  for (std::int64_t i = 0; i < 5; ++i) {
    std::string expected, actual;
    parquet_format::append_row_group(expected, group(i));
    parquet_format::append_row_group(actual, c.row_groups[static_cast<std::size_t>(i)]);
    EXPECT_EQ(actual, expected) << "row group " << i;
  }
  EXPECT_EQ(c.partial_bytes, end_of(4));
  EXPECT_EQ(c.valid_bytes, fs::file_size(path_));
  EXPECT_EQ(c.ignored_bytes, 0u);
}

// Each checkpoint appends its own record and nothing else: the journal is the start followed by
// the records, so checkpoint k writes the same few bytes whatever k is.
TEST_F(CheckpointJournalTest, EachCheckpointAppendsOneRecordOnly) {
  const std::vector<std::string> records = write(40);
  std::string expected = checkpoint_journal::encode_start(kHeader);
  for (const std::string& r : records) expected += r;
  EXPECT_EQ(file_bytes(path_), expected);
  // Records of like row groups have like sizes (here the same: the offsets' varints are as long).
  EXPECT_EQ(records[20].size(), records[39].size());
}

TEST_F(CheckpointJournalTest, ATornLastRecordIsIgnoredAndCutOffOnReopen) {
  const std::vector<std::string> records = write(4);
  const std::string whole = file_bytes(path_);
  const std::string last = records.back();
  for (std::size_t keep = 0; keep < last.size(); ++keep) {
    SCOPED_TRACE("torn after " + std::to_string(keep) + " bytes of the last record");
    std::ofstream(path_, std::ios::binary | std::ios::trunc)
        << whole.substr(0, whole.size() - last.size() + keep);
    const CheckpointJournalContents c = read_checkpoint_journal(path_);
    ASSERT_EQ(c.row_groups.size(), 3u);
    EXPECT_EQ(c.partial_bytes, end_of(2));
    EXPECT_EQ(c.ignored_bytes, keep);
    // Resuming: cut back, then the checkpoint that was torn is written again.
    CheckpointJournal journal;
    journal.reopen(path_, c.valid_bytes);
    journal.append(last);
    journal.close();
    EXPECT_EQ(file_bytes(path_), whole);
  }
}

TEST_F(CheckpointJournalTest, ADamagedRecordEndsTheValidPrefix) {
  const std::vector<std::string> records = write(4);
  const std::string whole = file_bytes(path_);
  const std::size_t start = checkpoint_journal::encode_start(kHeader).size();
  // A flipped byte inside record 2's payload (the CRC no longer matches): records 0 and 1 stay.
  std::string damaged = whole;
  damaged[start + records[0].size() + records[1].size() + 20] ^= 0x10;
  std::ofstream(path_, std::ios::binary | std::ios::trunc) << damaged;
  CheckpointJournalContents c = read_checkpoint_journal(path_);
  EXPECT_EQ(c.row_groups.size(), 2u);
  EXPECT_EQ(c.partial_bytes, end_of(1));
  EXPECT_EQ(c.ignored_bytes, records[2].size() + records[3].size());
  // Garbage after the last record (a length word promising more than there is).
  std::ofstream(path_, std::ios::binary | std::ios::trunc)
      << whole << std::string("\x7F\x00\x00\x00junk", 8);
  c = read_checkpoint_journal(path_);
  EXPECT_EQ(c.row_groups.size(), 4u);
  EXPECT_EQ(c.ignored_bytes, 8u);
}

TEST_F(CheckpointJournalTest, WhatIsNotAJournalIsRefused) {
  const auto error = [&](const std::string& contents) {
    std::ofstream(path_, std::ios::binary | std::ios::trunc) << contents;
    try {
      read_checkpoint_journal(path_);
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path_ + ": ", 0), 0u) << e.what();
      return std::string(e.what());
    }
    ADD_FAILURE() << "accepted";
    return std::string();
  };
  // The version-1 checkpoint file (a text header and the whole footer) is not a journal.
  EXPECT_NE(error("gwsweep-checkpoint 1\npartial_bytes 4\n")
                .find("not a gwsweep checkpoint "
                      "journal"),
            std::string::npos);
  std::string start = checkpoint_journal::encode_start(kHeader);
  EXPECT_NE(error(start.substr(0, start.size() - 1)).find("header record is damaged"),
            std::string::npos);
  // A record with a valid CRC whose row group does not start where the last one ended.
  const std::string skipped = checkpoint_journal::encode_row_group(group(1), end_of(1));
  EXPECT_NE(error(start + skipped)
                .find("checkpoint record 1 (offset " + std::to_string(start.size()) +
                      "): row group at offset "
                      "1004"),
            std::string::npos);
  fs::remove(path_);
  EXPECT_NE(error("").find("not a gwsweep"), std::string::npos);  // empty
  fs::remove(path_);
  try {
    read_checkpoint_journal(path_);
    ADD_FAILURE() << "a missing journal was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gwsweep
