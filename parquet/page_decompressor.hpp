#pragma once
// Decompresses Parquet page bodies of every codec the reader accepts: UNCOMPRESSED, ZSTD (ours
// and DuckDB's), SNAPPY (the default of DuckDB, pandas/pyarrow and polars' older versions) and
// GZIP. The size the page header states is a limit checked before and while decompressing, so a
// lying header can neither size a large allocation nor make a short page pass.

#include <cstddef>
#include <string>
#include <string_view>

#include "parquet/parquet_metadata.hpp"

namespace gwsweep {

/// Decompresses `body` into `out`, which must then hold exactly `uncompressed_size` bytes.
/// Returns the uncompressed bytes: `body` itself for Codec::uncompressed, else a view of `out`.
/// Throws std::runtime_error saying what went wrong.
std::string_view decompress_page(parquet_format::Codec codec, std::string_view body,
                                 std::size_t uncompressed_size, std::string& out);

}  // namespace gwsweep
