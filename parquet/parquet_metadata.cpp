#include "parquet/parquet_metadata.hpp"

#include <limits>
#include <stdexcept>

#include "parquet/thrift_compact.hpp"

namespace gwsweep::parquet_format {
namespace {

using thrift::CompactEncoder;
using thrift::CompactType;

// Parquet enum values that only this file needs.
constexpr std::int32_t kPageTypeDataPage = 0;
constexpr std::int32_t kRepetitionRequired = 0;
constexpr std::int32_t kConvertedTypeUtf8 = 0;
constexpr std::int32_t kFileFormatVersion = 1;  // the spec asks writers for 1

std::int32_t as_i32(Encoding e) { return static_cast<std::int32_t>(e); }

// Statistics (parquet.thrift ids): 3 null_count, 5 max_value, 6 min_value,
// 7 is_max_value_exact, 8 is_min_value_exact, 9 nan_count.
void encode_statistics(CompactEncoder& e, const Statistics& s) {
  e.i64_field(3, s.null_count);
  if (s.max_value) e.binary_field(5, *s.max_value);
  if (s.min_value) e.binary_field(6, *s.min_value);
  if (s.max_value) e.bool_field(7, true);
  if (s.min_value) e.bool_field(8, true);
  if (s.nan_count) e.i64_field(9, *s.nan_count);
}

// SchemaElement: 1 type, 3 repetition_type, 4 name, 5 num_children, 6 converted_type,
// 10 logicalType (union LogicalType: 1 STRING, an empty struct).
void encode_schema(CompactEncoder& e, const TableSchema& schema) {
  e.begin_list_field(2, CompactType::struct_, schema.size() + 1);
  e.begin_struct();  // the root group: a name and the number of leaves, nothing else
  e.binary_field(4, "schema");
  e.i32_field(5, static_cast<std::int32_t>(schema.size()));
  e.end_struct();
  for (const ColumnSpec& column : schema) {
    e.begin_struct();
    e.i32_field(1, static_cast<std::int32_t>(column.type));
    e.i32_field(3, kRepetitionRequired);
    e.binary_field(4, column.name);
    if (column.logical == LogicalType::string) {
      e.i32_field(6, kConvertedTypeUtf8);  // for readers that predate LogicalType
      e.begin_struct_field(10);
      e.begin_struct_field(1);
      e.end_struct();
      e.end_struct();
    }
    e.end_struct();
  }
}

// ColumnChunk: 2 file_offset, 3 meta_data. ColumnMetaData: 1 type, 2 encodings,
// 3 path_in_schema, 4 codec, 5 num_values, 6 total_uncompressed_size, 7 total_compressed_size,
// 9 data_page_offset, 12 statistics.
void encode_column_chunk(CompactEncoder& e, const ColumnChunkMetaData& c) {
  e.begin_struct();
  // Deprecated; the spec asks for 0 when no ColumnMetaData is written outside the footer.
  e.i64_field(2, 0);
  e.begin_struct_field(3);
  e.i32_field(1, static_cast<std::int32_t>(c.type));
  e.begin_list_field(2, CompactType::i32, 1);
  e.i32_element(as_i32(Encoding::plain));
  e.begin_list_field(3, CompactType::binary, 1);
  e.binary_element(c.path);
  e.i32_field(4, static_cast<std::int32_t>(c.codec));
  e.i64_field(5, c.num_values);
  e.i64_field(6, c.total_uncompressed_size);
  e.i64_field(7, c.total_compressed_size);
  e.i64_field(9, c.data_page_offset);
  e.begin_struct_field(12);
  encode_statistics(e, c.statistics);
  e.end_struct();
  e.end_struct();  // meta_data
  e.end_struct();  // ColumnChunk
}

// RowGroup: 1 columns, 2 total_byte_size, 3 num_rows, 5 file_offset, 6 total_compressed_size,
// 7 ordinal (i16).
void encode_row_group(CompactEncoder& e, const RowGroupMetaData& g) {
  e.begin_struct();
  e.begin_list_field(1, CompactType::struct_, g.columns.size());
  for (const ColumnChunkMetaData& c : g.columns) encode_column_chunk(e, c);
  e.i64_field(2, g.total_byte_size);
  e.i64_field(3, g.num_rows);
  e.i64_field(5, g.file_offset);
  e.i64_field(6, g.total_compressed_size);
  // ordinal is an i16: files with more row groups than that simply leave it out.
  if (g.ordinal <= std::numeric_limits<std::int16_t>::max()) {
    e.i16_field(7, static_cast<std::int16_t>(g.ordinal));
  }
  e.end_struct();
}

}  // namespace

void append_row_group(std::string& out, const RowGroupMetaData& group) {
  CompactEncoder e(out);
  encode_row_group(e, group);
}

void append_footer_tail(std::string& out, std::size_t footer_size) {
  if (footer_size > std::numeric_limits<std::uint32_t>::max()) {
    throw std::runtime_error("parquet: footer of " + std::to_string(footer_size) +
                             " bytes does not fit the format's 32-bit footer length (use larger "
                             "row groups)");
  }
  const auto length = static_cast<std::uint32_t>(footer_size);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((length >> (8 * i)) & 0xFF));
  out.append(kMagic, kMagicSize);
}

// PageHeader: 1 type, 2 uncompressed_page_size, 3 compressed_page_size, 4 crc, 5 data_page_header.
// DataPageHeader: 1 num_values, 2 encoding, 3 definition_level_encoding,
// 4 repetition_level_encoding.
void append_page_header(std::string& out, const DataPageHeader& header) {
  CompactEncoder e(out);
  e.begin_struct();
  e.i32_field(1, kPageTypeDataPage);
  e.i32_field(2, header.uncompressed_page_size);
  e.i32_field(3, header.compressed_page_size);
  if (header.crc) e.i32_field(4, static_cast<std::int32_t>(*header.crc));  // same bits
  e.begin_struct_field(5);
  e.i32_field(1, header.num_values);
  e.i32_field(2, as_i32(Encoding::plain));
  e.i32_field(3, as_i32(Encoding::rle));
  e.i32_field(4, as_i32(Encoding::rle));
  e.end_struct();
  e.end_struct();
}

// FileMetaData: 1 version, 2 schema, 3 num_rows, 4 row_groups, 5 key_value_metadata
// (KeyValue: 1 key, 2 value), 6 created_by, 7 column_orders (union ColumnOrder: 1 TYPE_ORDER,
// an empty struct).
void append_file_metadata(std::string& out, const FileMetaData& metadata) {
  const TableSchema& schema = *metadata.schema;
  CompactEncoder e(out);
  e.begin_struct();
  e.i32_field(1, kFileFormatVersion);
  encode_schema(e, schema);
  e.i64_field(3, metadata.num_rows);
  e.begin_list_field(4, CompactType::struct_, metadata.row_groups.size());
  for (const RowGroupMetaData& g : metadata.row_groups) encode_row_group(e, g);
  if (!metadata.key_value_metadata.empty()) {
    e.begin_list_field(5, CompactType::struct_, metadata.key_value_metadata.size());
    for (const KeyValue& kv : metadata.key_value_metadata) {
      e.begin_struct();
      e.binary_field(1, kv.key);
      e.binary_field(2, kv.value);
      e.end_struct();
    }
  }
  e.binary_field(6, metadata.created_by);
  e.begin_list_field(7, CompactType::struct_, schema.size());
  for (std::size_t i = 0; i < schema.size(); ++i) {
    e.begin_struct();
    e.begin_struct_field(1);
    e.end_struct();
    e.end_struct();
  }
  e.end_struct();
}

}  // namespace gwsweep::parquet_format
