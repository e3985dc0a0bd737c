#pragma once
// Builds one column's chunk of the current row group: PLAIN-encodes values into v1 data pages
// (a new page whenever the current one reaches the page size), compresses each finished page,
// and tracks the chunk's min/max statistics. The finished chunk is written in one piece.

#include <cstddef>
#include <cstdint>
#include <memory>

#include "parquet/page_compressor.hpp"
#include "parquet/parquet_metadata.hpp"
#include "io/durable_file.hpp"
#include "table/row_batch.hpp"

namespace gwsweep {

class ColumnChunkWriter {
 public:
  virtual ~ColumnChunkWriter() = default;

  /// Appends values[begin, end) to the chunk. Preconditions: `values` holds the column's
  /// alternative and passed validate_batch(); begin <= end <= its size.
  virtual void append(const ColumnValues& values, std::size_t begin, std::size_t end) = 0;

  /// Values appended since the last finish().
  virtual std::int64_t num_values() const = 0;

  /// Ends the last page, writes the whole chunk to `file` at its current end, and returns the
  /// chunk's metadata (data_page_offset is that position). Starts a new, empty chunk.
  /// Throws std::runtime_error if writing fails.
  virtual parquet_format::ColumnChunkMetaData finish(PartialFile& file) = 0;
};

/// A chunk writer for `column`. `compressor` must outlive it. `page_bytes` (> 0) is the target
/// uncompressed size of a data page; a page holds at least one value.
std::unique_ptr<ColumnChunkWriter> make_column_chunk_writer(const ColumnSpec& column,
                                                            PageCompressor& compressor,
                                                            std::size_t page_bytes);

}  // namespace gwsweep
