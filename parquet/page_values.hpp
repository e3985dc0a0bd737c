#pragma once
// Decodes the values section of a Parquet data or dictionary page onto the end of a column:
// PLAIN (every writer), dictionary indices (RLE_DICTIONARY / PLAIN_DICTIONARY: DuckDB,
// pyarrow and polars use them for columns with few distinct values), RLE booleans, and the
// encodings of DuckDB's PARQUET_VERSION v2 (BYTE_STREAM_SPLIT here, the delta ones in
// delta_encodings.hpp).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "table/row_batch.hpp"

namespace gwsweep::parquet_format {

/// PLAIN-decodes exactly `count` values filling all of `page` onto the end of `values`.
void decode_plain(std::string_view page, std::size_t count, ColumnValues& values);

/// Decodes `count` dictionary indices (a bit-width byte, then the RLE / bit-packed hybrid) and
/// appends the dictionary entries they name. Throws on an index outside the dictionary.
void decode_dictionary_indices(std::string_view page, std::size_t count,
                               const ColumnValues& dictionary, ColumnValues& values);

/// Decodes `count` BYTE_STREAM_SPLIT values (byte k of value i at k * count + i) of a fixed-width
/// column filling all of `page`.
void decode_byte_stream_split(std::string_view page, std::size_t count, ColumnValues& values);

/// Decodes `count` RLE-encoded booleans (a 4-byte length, then the hybrid with bit width 1).
void decode_rle_booleans(std::string_view page, std::size_t count, std::vector<bool>& values);

}  // namespace gwsweep::parquet_format
