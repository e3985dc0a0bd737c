#pragma once
// The Parquet metadata the writer produces (page headers and the footer's FileMetaData), as plain
// structs holding only the fields we set, and their Thrift compact serialisation. Field ids and
// enum values follow apache/parquet-format src/main/thrift/parquet.thrift.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "table/table_schema.hpp"

namespace gwsweep::parquet_format {

/// Parquet `Encoding` values we use.
enum class Encoding : std::int32_t { plain = 0, rle = 3 };

/// Parquet `CompressionCodec` values: the writer uses uncompressed and zstd; the reader also
/// reads snappy and gzip (what other writers use by default).
enum class Codec : std::int32_t { uncompressed = 0, snappy = 1, gzip = 2, zstd = 6 };

/// Bytes every Parquet file starts and ends with.
inline constexpr char kMagic[] = "PAR1";
inline constexpr std::size_t kMagicSize = 4;

/// Statistics of a column chunk. min_value/max_value are PLAIN-encoded without a length prefix,
/// ordered by the column's TYPE_ORDER; they are absent for an empty chunk.
struct Statistics {
  std::optional<std::string> min_value;
  std::optional<std::string> max_value;
  std::int64_t null_count = 0;
  std::optional<std::int64_t> nan_count;  ///< set for DOUBLE columns, as the spec requires
};

/// Header of a v1 data page of a REQUIRED column (no levels; PLAIN values).
struct DataPageHeader {
  std::int32_t num_values = 0;
  std::int32_t uncompressed_page_size = 0;  ///< bytes of the page body before compression
  std::int32_t compressed_page_size = 0;    ///< bytes of the page body as stored
  /// CRC-32 (zlib's crc32, the polynomial of gzip) of the page body as stored, i.e. after
  /// compression, header excluded: what parquet.thrift asks of PageHeader.crc. Written as the
  /// i32 with the same bits.
  std::optional<std::uint32_t> crc = std::nullopt;
};

/// ColumnChunk with its ColumnMetaData, for a single-level (flat) column.
struct ColumnChunkMetaData {
  PhysicalType type = PhysicalType::float64;
  std::string path;  ///< the column name: path_in_schema has one element in a flat schema
  Codec codec = Codec::uncompressed;
  std::int64_t num_values = 0;
  std::int64_t total_uncompressed_size = 0;  ///< all pages, headers included
  std::int64_t total_compressed_size = 0;    ///< all pages as stored, headers included
  std::int64_t data_page_offset = 0;         ///< file offset of the first page
  /// Read only (our writer writes no dictionaries): the dictionary page's offset, where other
  /// writers put one before the data pages.
  std::optional<std::int64_t> dictionary_page_offset;
  Statistics statistics;
};

struct RowGroupMetaData {
  std::vector<ColumnChunkMetaData> columns;  ///< in schema order
  std::int64_t num_rows = 0;
  std::int64_t total_byte_size = 0;        ///< sum of the chunks' total_uncompressed_size
  std::int64_t total_compressed_size = 0;  ///< sum of the chunks' total_compressed_size
  std::int64_t file_offset = 0;            ///< offset of the first page of the first column
  std::int32_t ordinal = 0;                ///< position in the file; written when it fits i16
};

struct FileMetaData {
  const TableSchema* schema = nullptr;  ///< flat: a root group, then one leaf per column
  std::int64_t num_rows = 0;
  std::vector<RowGroupMetaData> row_groups;
  std::vector<KeyValue> key_value_metadata;
  std::string created_by;
};

/// Appends the Thrift compact PageHeader (type DATA_PAGE, PLAIN values, RLE level encodings that
/// are never used because REQUIRED flat columns have no levels).
void append_page_header(std::string& out, const DataPageHeader& header);

/// Appends one RowGroup struct, exactly as append_file_metadata() writes it inside the footer
/// (the checkpoint journal stores row groups one by one in this form).
void append_row_group(std::string& out, const RowGroupMetaData& group);

/// Appends the footer's tail: the 4-byte little-endian length of a footer of `footer_size`
/// bytes, then "PAR1". Throws std::length_error when the length does not fit the 32 bits the
/// format gives it (a footer of 4 GiB or more: far too many row groups).
void append_footer_tail(std::string& out, std::size_t footer_size);

/// Appends the Thrift compact FileMetaData: version 1, the schema, row groups, key-value
/// metadata, created_by and one TYPE_ORDER column order per column (without column_orders,
/// min_value/max_value have no defined meaning). Precondition: `metadata.schema` is set and
/// valid, and every row group has one chunk per schema column.
void append_file_metadata(std::string& out, const FileMetaData& metadata);

}  // namespace gwsweep::parquet_format
