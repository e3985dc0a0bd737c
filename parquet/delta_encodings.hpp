#pragma once
// Decoders of Parquet's delta encodings, which DuckDB writes with PARQUET_VERSION v2 (and
// pyarrow or polars when asked): DELTA_BINARY_PACKED for integers and DELTA_LENGTH_BYTE_ARRAY
// for strings. Every count and width comes from the file and is checked against the bytes left.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gwsweep::parquet_format {

/// Decodes a DELTA_BINARY_PACKED run of exactly `count` values onto the end of `out`; returns
/// the bytes it took (a DELTA_LENGTH_BYTE_ARRAY page continues after them). Arithmetic wraps
/// modulo 2^64, as the format specifies; INT32 columns narrow afterwards.
std::size_t decode_delta_binary_packed(std::string_view data, std::size_t count,
                                       std::vector<std::int64_t>& out);

/// Decodes a DELTA_LENGTH_BYTE_ARRAY page of exactly `count` strings filling all of `data`.
void decode_delta_length_byte_array(std::string_view data, std::size_t count,
                                    std::vector<std::string>& out);

}  // namespace gwsweep::parquet_format
