#pragma once
// Decodes the Parquet metadata our reader needs (the footer's FileMetaData and page headers)
// from Thrift compact bytes into the structs of parquet_metadata.hpp. Fields we do not use are
// skipped. Field ids follow apache/parquet-format parquet.thrift.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "parquet/parquet_metadata.hpp"

namespace gwsweep::parquet_format {

/// A SchemaElement as stored (before it is checked against what we can read).
struct SchemaElementInfo {
  std::string name;
  std::optional<std::int32_t> type;             ///< Parquet Type; absent for groups
  std::optional<std::int32_t> repetition_type;  ///< 0 REQUIRED, 1 OPTIONAL, 2 REPEATED
  std::optional<std::int32_t> num_children;     ///< present for groups
  std::optional<std::int32_t> converted_type;   ///< 0 = UTF8
  bool string_logical_type = false;             ///< logicalType is STRING
  bool signed_int_logical_type = false;         ///< logicalType is a signed INTEGER
  bool other_logical_type = false;              ///< logicalType is something else
};

struct DecodedFileMetaData {
  std::int32_t version = 0;
  std::vector<SchemaElementInfo> schema;  ///< depth first; [0] is the root
  std::int64_t num_rows = 0;
  std::vector<RowGroupMetaData> row_groups;  ///< chunks' type and codec as stored
  std::vector<KeyValue> key_value_metadata;
  std::string created_by;
};

/// A PageHeader as stored. num_values and encoding come from the header of the page's type
/// (DATA_PAGE, DICTIONARY_PAGE or DATA_PAGE_V2); the level fields only from data pages.
struct DecodedPageHeader {
  std::int32_t type = -1;  ///< 0 DATA_PAGE, 1 INDEX_PAGE, 2 DICTIONARY_PAGE, 3 DATA_PAGE_V2
  std::int32_t uncompressed_page_size = 0;
  std::int32_t compressed_page_size = 0;
  std::optional<std::int32_t> num_values;
  std::optional<std::int32_t> encoding;
  std::optional<std::int32_t> definition_level_encoding;  ///< v1 data pages
  std::int32_t num_nulls = 0;                             ///< v2 data pages
  std::int32_t definition_levels_byte_length = 0;         ///< v2: uncompressed, before values
  std::int32_t repetition_levels_byte_length = 0;         ///< v2
  bool is_compressed = true;                              ///< v2: whether values are compressed
  std::optional<std::uint32_t> crc;  ///< the page body's CRC-32, when the writer stored one
  std::size_t header_size = 0;       ///< bytes the header itself took
};

/// Decodes a footer (the bytes between the last column chunk and the length word). Throws
/// std::runtime_error on malformed bytes, and on columns we cannot represent: a codec other than
/// UNCOMPRESSED or ZSTD, a physical type other than our five, or a nested path.
DecodedFileMetaData decode_file_metadata(std::string_view bytes);

/// Decodes one RowGroup struct (as append_row_group() writes it) that fills all of `bytes`.
/// Throws std::runtime_error if malformed or followed by other bytes.
RowGroupMetaData decode_row_group(std::string_view bytes);

/// Decodes the page header at the start of `bytes`. Throws std::runtime_error if malformed.
DecodedPageHeader decode_page_header(std::string_view bytes);

}  // namespace gwsweep::parquet_format
