// ParquetWriter::append_encoded_row_group, what `gwsweep merge` is built on: the row groups of
// two files copied into a third give, byte for byte, the file one writer makes of all the rows;
// groups that do not fit the schema or its layout are refused and leave the writer usable.
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "parquet/parquet_reader.hpp"
#include "parquet/parquet_writer.hpp"
#include "tests/support/file_bytes.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

using testing_support::file_bytes;

TableSchema schema() {
  return {int64_column("sample", "", "sample index"), double_column("q", "N", "a quality"),
          string_column("status", "ok or not")};
}

// Rows [first, end): sample, a value, a string.
RowBatch rows(std::int64_t first, std::int64_t end) {
  RowBatch batch = RowBatch::for_schema(schema());
  for (std::int64_t i = first; i < end; ++i) {
    batch.values<std::int64_t>(0).push_back(i);
    batch.values<double>(1).push_back(0.25 * static_cast<double>(i * i % 17));
    batch.values<std::string>(2).push_back(i % 3 == 0 ? "ok" : "no");
  }
  return batch;
}

const std::vector<KeyValue> kMetadata = {{"gwsweep.test", "value"}};

void write(const std::string& path, std::int64_t first, std::int64_t end) {
  ParquetWriterOptions options;
  options.row_group_rows = 10;
  ParquetWriter writer;
  writer.open(path, schema(), options, kMetadata);
  writer.append(rows(first, end));
  writer.close();
}

std::string group_bytes(const std::string& path, const parquet_format::RowGroupMetaData& g) {
  const std::string all = file_bytes(path);
  return all.substr(static_cast<std::size_t>(g.file_offset),
                    static_cast<std::size_t>(g.total_compressed_size));
}

TEST(ParquetWriterEncodedGroups, CopiedGroupsGiveTheOneWriterFile) {
  testing_support::TempDir dir;
  const std::string whole = dir.file("whole.parquet").string();
  const std::string a = dir.file("a.parquet").string(), b = dir.file("b.parquet").string();
  write(whole, 0, 45);  // groups of 10: 10, 10, 10, 10, 5
  write(a, 0, 20);
  write(b, 20, 45);
  ParquetWriterOptions options;
  options.row_group_rows = 10;
  ParquetWriter writer;
  const std::string out = dir.file("copied.parquet").string();
  writer.open(out, schema(), options, kMetadata);
  for (const std::string& part : {a, b}) {
    const ParquetReader reader(part);
    for (std::size_t g = 0; g < reader.num_row_groups(); ++g)
      writer.append_encoded_row_group(group_bytes(part, reader.row_group(g)), reader.row_group(g));
  }
  EXPECT_EQ(writer.num_rows(), 45u);
  writer.close();
  EXPECT_EQ(file_bytes(out), file_bytes(whole));
}

TEST(ParquetWriterEncodedGroups, GroupsThatDoNotFitAreRefused) {
  testing_support::TempDir dir;
  const std::string a = dir.file("a.parquet").string();
  write(a, 0, 10);
  const ParquetReader reader(a);
  const parquet_format::RowGroupMetaData group = reader.row_group(0);
  const std::string bytes = group_bytes(a, group);

  ParquetWriterOptions options;
  options.row_group_rows = 10;
  ParquetWriter writer;
  writer.open(dir.file("out.parquet").string(), schema(), options, kMetadata);
  const auto expect_refused = [&](const std::string& what, std::string_view b,
                                  parquet_format::RowGroupMetaData g) {
    try {
      writer.append_encoded_row_group(b, std::move(g));
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("an encoded row group"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(writer.is_open()) << what;
    EXPECT_EQ(writer.num_rows(), 0u) << what;
  };
  expect_refused("a byte short", std::string_view(bytes).substr(1), group);
  parquet_format::RowGroupMetaData fewer = group;
  fewer.columns.pop_back();
  expect_refused("a column less", bytes, fewer);
  parquet_format::RowGroupMetaData renamed = group;
  renamed.columns[1].path = "other";
  expect_refused("a renamed column", bytes, renamed);
  parquet_format::RowGroupMetaData gap = group;
  gap.columns[2].data_page_offset += 1;
  expect_refused("chunks with a gap", bytes, gap);
  // Still usable: the group itself goes in.
  writer.append_encoded_row_group(bytes, group);
  EXPECT_EQ(writer.num_rows(), 10u);
  // Not while rows are buffered (they would be written after the copied group).
  writer.append(rows(10, 13));
  EXPECT_THROW(writer.append_encoded_row_group(bytes, group), std::logic_error);
}

}  // namespace
}  // namespace gwsweep
