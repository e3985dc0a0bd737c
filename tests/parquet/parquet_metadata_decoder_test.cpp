// The metadata decoder reads back what parquet_metadata.cpp encodes, and refuses what our reader
// cannot represent.

#include "parquet/parquet_metadata_decoder.hpp"

#include <gtest/gtest.h>

#include <string>

#include "parquet/thrift_compact.hpp"

namespace gwsweep::parquet_format {
namespace {

TEST(ParquetMetadataDecoder, PageHeaderRoundTrip) {
  std::string out;
  append_page_header(
      out, {.num_values = 1000, .uncompressed_page_size = 8000, .compressed_page_size = 123});
  const std::size_t size = out.size();
  out += "page body follows";
  const DecodedPageHeader h = decode_page_header(out);
  EXPECT_EQ(h.type, 0);
  EXPECT_EQ(h.uncompressed_page_size, 8000);
  EXPECT_EQ(h.compressed_page_size, 123);
  EXPECT_EQ(h.num_values, 1000);
  EXPECT_EQ(h.encoding, 0);
  EXPECT_EQ(h.header_size, size);
}

TEST(ParquetMetadataDecoder, FileMetaDataRoundTrip) {
  const TableSchema schema = {double_column("q", "N", ""), string_column("s", "")};
  FileMetaData m;
  m.schema = &schema;
  m.num_rows = 7;
  m.created_by = "gwsweep version 9";
  m.key_value_metadata = {{"a", "1"}, {"b", ""}};
  RowGroupMetaData g;
  g.num_rows = 7;
  g.total_byte_size = 100;
  g.total_compressed_size = 90;
  g.file_offset = 4;
  g.ordinal = 0;
  for (const ColumnSpec& column : schema) {
    ColumnChunkMetaData c;
    c.type = column.type;
    c.path = column.name;
    c.codec = Codec::zstd;
    c.num_values = 7;
    c.total_uncompressed_size = 50;
    c.total_compressed_size = 45;
    c.data_page_offset = 4;
    c.statistics.min_value = "lo";
    c.statistics.max_value = "hi";
    if (column.type == PhysicalType::float64) c.statistics.nan_count = 0;
    g.columns.push_back(c);
  }
  m.row_groups = {g, g};
  std::string bytes;
  append_file_metadata(bytes, m);

  const DecodedFileMetaData d = decode_file_metadata(bytes);
  EXPECT_EQ(d.version, 1);
  ASSERT_EQ(d.schema.size(), 3u);
  EXPECT_EQ(d.schema[0].num_children, 2);
  EXPECT_EQ(d.schema[1].name, "q");
  EXPECT_EQ(d.schema[1].type, 5);
  EXPECT_EQ(d.schema[1].repetition_type, 0);
  EXPECT_FALSE(d.schema[1].converted_type.has_value());
  EXPECT_EQ(d.schema[2].converted_type, 0);
  EXPECT_TRUE(d.schema[2].string_logical_type);
  EXPECT_FALSE(d.schema[2].other_logical_type);
  EXPECT_EQ(d.num_rows, 7);
  EXPECT_EQ(d.created_by, "gwsweep version 9");
  EXPECT_EQ(d.key_value_metadata, m.key_value_metadata);
  ASSERT_EQ(d.row_groups.size(), 2u);
  const RowGroupMetaData& rg = d.row_groups[1];
  EXPECT_EQ(rg.num_rows, 7);
  EXPECT_EQ(rg.total_byte_size, 100);
  EXPECT_EQ(rg.total_compressed_size, 90);
  EXPECT_EQ(rg.file_offset, 4);
  ASSERT_EQ(rg.columns.size(), 2u);
  const ColumnChunkMetaData& c = rg.columns[0];
  EXPECT_EQ(c.type, PhysicalType::float64);
  EXPECT_EQ(c.path, "q");
  EXPECT_EQ(c.codec, Codec::zstd);
  EXPECT_EQ(c.num_values, 7);
  EXPECT_EQ(c.total_uncompressed_size, 50);
  EXPECT_EQ(c.total_compressed_size, 45);
  EXPECT_EQ(c.data_page_offset, 4);
  EXPECT_EQ(c.statistics.min_value, "lo");
  EXPECT_EQ(c.statistics.max_value, "hi");
  EXPECT_EQ(c.statistics.nan_count, 0);
  EXPECT_FALSE(rg.columns[1].statistics.nan_count.has_value());
}

// FileMetaData { 4: row_groups [ { 1: columns [ { 3: meta_data { 4: codec } } ] } ] }.
std::string footer_with_codec(int codec) {
  std::string out;
  thrift::CompactEncoder e(out);
  e.begin_struct();
  e.begin_list_field(4, thrift::CompactType::struct_, 1);
  e.begin_struct();
  e.begin_list_field(1, thrift::CompactType::struct_, 1);
  e.begin_struct();
  e.begin_struct_field(3);
  e.i32_field(4, codec);
  e.end_struct();
  e.end_struct();
  e.end_struct();
  e.end_struct();
  return out;
}

TEST(ParquetMetadataDecoder, RefusesCodecsWeCannotRead) {
  EXPECT_NO_THROW(decode_file_metadata(footer_with_codec(0)));
  EXPECT_NO_THROW(decode_file_metadata(footer_with_codec(6)));
  EXPECT_EQ(decode_file_metadata(footer_with_codec(1)).row_groups[0].columns[0].codec,
            Codec::snappy);
  EXPECT_EQ(decode_file_metadata(footer_with_codec(2)).row_groups[0].columns[0].codec, Codec::gzip);
  try {
    decode_file_metadata(footer_with_codec(5));
    FAIL() << "LZ4 (the deprecated Hadoop framing) accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("compression codec 5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gwsweep::parquet_format
