// Parquet page headers and footers against bytes derived by hand from parquet.thrift's field ids
// and the Thrift compact protocol. These also pin what DuckDB does not show: infinite statistics
// bounds, nan_count and the exactness flags.

#include "parquet/parquet_metadata.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace gwsweep::parquet_format {
namespace {

std::string bytes(std::initializer_list<int> values) {
  std::string out;
  for (int v : values) out.push_back(static_cast<char>(v));
  return out;
}

TEST(ParquetMetadata, DataPageHeader) {
  std::string out;
  append_page_header(out,
                     {.num_values = 10, .uncompressed_page_size = 100, .compressed_page_size = 50});
  EXPECT_EQ(out, bytes({
                     0x15, 0x00,        // 1 type: DATA_PAGE = 0
                     0x15, 0xC8, 0x01,  // 2 uncompressed_page_size: zigzag 200
                     0x15, 0x64,        // 3 compressed_page_size: zigzag 100
                     0x2C,              // 5 data_page_header (delta 2, struct)
                     0x15, 0x14,        //   1 num_values: zigzag 20
                     0x15, 0x00,        //   2 encoding: PLAIN = 0
                     0x15, 0x06,        //   3 definition_level_encoding: RLE = 3
                     0x15, 0x06,        //   4 repetition_level_encoding: RLE = 3
                     0x00,              //   stop
                     0x00,              // stop
                 }));
}

// One DOUBLE column, one row group whose bounds are -inf and +inf.
TEST(ParquetMetadata, FooterWithInfiniteDoubleBounds) {
  const TableSchema schema = {double_column("x", "", "")};
  ColumnChunkMetaData chunk;
  chunk.type = PhysicalType::float64;
  chunk.path = "x";
  chunk.codec = Codec::zstd;
  chunk.num_values = 2;
  chunk.total_uncompressed_size = 40;
  chunk.total_compressed_size = 30;
  chunk.data_page_offset = 4;
  chunk.statistics.min_value = bytes({0, 0, 0, 0, 0, 0, 0xF0, 0xFF});  // -inf, little endian
  chunk.statistics.max_value = bytes({0, 0, 0, 0, 0, 0, 0xF0, 0x7F});  // +inf
  chunk.statistics.nan_count = 0;
  RowGroupMetaData group;
  group.columns = {chunk};
  group.num_rows = 2;
  group.total_byte_size = 40;
  group.total_compressed_size = 30;
  group.file_offset = 4;
  group.ordinal = 0;
  FileMetaData metadata;
  metadata.schema = &schema;
  metadata.num_rows = 2;
  metadata.row_groups = {group};
  metadata.key_value_metadata = {{"k", "v"}};
  metadata.created_by = "c";

  std::string out;
  append_file_metadata(out, metadata);
  const std::string expected =
      bytes({0x15, 0x02,  // 1 version: 1
             0x19, 0x2C,  // 2 schema: list of 2 structs
             0x48, 0x06}) +
      "schema" +                      //   root: 4 name (delta 4)
      bytes({0x15, 0x02, 0x00,        //   5 num_children: 1; stop
             0x15, 0x0A,              //   leaf: 1 type DOUBLE = 5
             0x25, 0x00,              //   3 repetition_type REQUIRED = 0
             0x18, 0x01, 'x',  0x00,  //   4 name "x"; stop
             0x16, 0x04,              // 3 num_rows: 2
             0x19, 0x1C,              // 4 row_groups: list of 1 struct
             0x19, 0x1C,              //   1 columns: list of 1 struct
             0x26, 0x00,              //     2 file_offset: 0 (delta 2)
             0x1C,                    //     3 meta_data
             0x15, 0x0A,              //       1 type DOUBLE
             0x19, 0x15, 0x00,        //       2 encodings: [PLAIN]
             0x19, 0x18, 0x01, 'x',   //       3 path_in_schema: ["x"]
             0x15, 0x0C,              //       4 codec ZSTD = 6
             0x16, 0x04,              //       5 num_values 2
             0x16, 0x50,              //       6 total_uncompressed_size 40
             0x16, 0x3C,              //       7 total_compressed_size 30
             0x26, 0x08,              //       9 data_page_offset 4 (delta 2)
             0x3C,                    //       12 statistics (delta 3)
             0x36, 0x00,              //         3 null_count 0 (delta 3)
             0x28, 0x08, 0,    0,    0,    0,   0,
             0,    0xF0, 0x7F,  //     5 max_value +inf (delta 2)
             0x18, 0x08, 0,    0,    0,    0,   0,
             0,    0xF0, 0xFF,                         //     6 min_value -inf
             0x11, 0x11,                               //         7, 8 is_max/min_value_exact
             0x16, 0x00,                               //         9 nan_count 0
             0x00, 0x00, 0x00,                         //       stops: statistics, meta, chunk
             0x16, 0x50,                               //   2 total_byte_size 40
             0x16, 0x04,                               //   3 num_rows 2
             0x26, 0x08,                               //   5 file_offset 4 (delta 2)
             0x16, 0x3C,                               //   6 total_compressed_size 30
             0x14, 0x00,                               //   7 ordinal 0 (i16)
             0x00,                                     //   stop row group
             0x19, 0x1C,                               // 5 key_value_metadata: 1 struct
             0x18, 0x01, 'k',  0x18, 0x01, 'v', 0x00,  // 1 key "k", 2 value "v"; stop
             0x18, 0x01, 'c',                          // 6 created_by "c"
             0x19, 0x1C,                               // 7 column_orders: 1 struct
             0x1C, 0x00, 0x00,                         //   1 TYPE_ORDER: empty struct; stop
             0x00});                                   // stop
  EXPECT_EQ(out, expected);
}

// A string column carries ConvertedType UTF8 and LogicalType STRING.
TEST(ParquetMetadata, StringColumnSchemaElement) {
  const TableSchema schema = {string_column("s", "")};
  FileMetaData metadata;
  metadata.schema = &schema;
  metadata.created_by = "c";
  std::string out;
  append_file_metadata(out, metadata);
  const std::string leaf = bytes({0x15, 0x0C,       // 1 type BYTE_ARRAY = 6
                                  0x25, 0x00,       // 3 REQUIRED
                                  0x18, 0x01, 's',  // 4 name
                                  0x25, 0x00,       // 6 converted_type UTF8 = 0 (delta 2)
                                  0x4C,             // 10 logicalType (delta 4)
                                  0x1C, 0x00,       //   1 STRING: empty struct
                                  0x00,             //   stop union
                                  0x00});           // stop element
  EXPECT_NE(out.find(leaf), std::string::npos);
  // No rows: num_rows 0 and an empty row-group list, no key-value list.
  EXPECT_NE(out.find(bytes({0x16, 0x00, 0x19, 0x0C, 0x28, 0x01, 'c'})), std::string::npos);
}

// PageHeader.crc is field 4, an i32 holding the CRC's bits (here 0xCBF43926, the standard CRC-32
// of "123456789": as an i32, -873187034).
TEST(ParquetMetadata, DataPageHeaderWithCrc) {
  std::string out;
  append_page_header(out, {.num_values = 10,
                           .uncompressed_page_size = 100,
                           .compressed_page_size = 50,
                           .crc = 0xCBF43926u});
  EXPECT_EQ(out, bytes({
                     0x15, 0x00,                          // 1 type
                     0x15, 0xC8, 0x01,                    // 2 uncompressed_page_size
                     0x15, 0x64,                          // 3 compressed_page_size
                     0x15, 0xB3, 0x9B, 0xDE, 0xC0, 0x06,  // 4 crc: zigzag 1746374067
                     0x1C,                                // 5 data_page_header (delta 1)
                     0x15, 0x14, 0x15, 0x00, 0x15, 0x06, 0x15, 0x06, 0x00,  //   as above
                     0x00,
                 }));
}

// The footer length is a u32: a footer of 4 GiB or more cannot be written.
TEST(ParquetMetadata, FooterTailRefusesALengthOver32Bits) {
  std::string out;
  append_footer_tail(out, 0xFFFFFFFFu);
  EXPECT_EQ(out, bytes({0xFF, 0xFF, 0xFF, 0xFF, 'P', 'A', 'R', '1'}));
  out.clear();
  append_footer_tail(out, 300);
  EXPECT_EQ(out, bytes({0x2C, 0x01, 0x00, 0x00, 'P', 'A', 'R', '1'}));
  try {
    append_footer_tail(out, std::size_t{1} << 32);
    ADD_FAILURE() << "a 4 GiB footer length was written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does not fit the format's 32-bit footer length"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gwsweep::parquet_format
