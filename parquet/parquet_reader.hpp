#pragma once
// A Parquet reader for flat tables (for `summarize`, `analyze` and tests): the files ParquetWriter
// writes, and what DuckDB, pandas/pyarrow and polars write by default for the same column types:
// BOOLEAN, INT32, INT64, DOUBLE and BYTE_ARRAY (UTF8) columns, REQUIRED or OPTIONAL without
// nulls, PLAIN or dictionary-encoded (RLE booleans too), data pages v1 and v2, UNCOMPRESSED,
// ZSTD, SNAPPY or GZIP. Anything else (nulls, nesting, other logical types, encodings or codecs)
// is refused with a message saying what, so a foreign file fails clearly rather than being
// misread. Reads one row group at a time.

#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "parquet/parquet_metadata.hpp"
#include "table/table_schema.hpp"
#include "table/row_batch.hpp"

namespace gwsweep {

class ParquetReader {
 public:
  /// Opens `path` and reads its footer. Throws std::runtime_error, naming the file, if it cannot
  /// be read, is not Parquet, is malformed, or uses something this reader does not support.
  explicit ParquetReader(const std::string& path);

  /// The columns, with units and descriptions recovered from the key-value metadata.
  const TableSchema& schema() const { return schema_; }
  std::uint64_t num_rows() const { return num_rows_; }
  std::size_t num_row_groups() const { return row_groups_.size(); }
  /// Row group `index`'s metadata: row count, sizes, and each chunk's statistics.
  const parquet_format::RowGroupMetaData& row_group(std::size_t index) const {
    return row_groups_.at(index);
  }
  /// Every key-value entry as stored, the schema's own included.
  const std::vector<KeyValue>& key_value_metadata() const { return key_value_metadata_; }
  const std::string& created_by() const { return created_by_; }

  /// Replaces the contents of `batch` with row group `index` (one column per schema column).
  /// Throws std::out_of_range for a bad index, std::runtime_error for corrupt data.
  void read_row_group(std::size_t index, RowBatch& batch);
  /// All rows of the file in one batch.
  RowBatch read_all();

 private:
  [[noreturn]] void fail(const std::string& what) const;
  void read_column_chunk(const parquet_format::ColumnChunkMetaData& chunk, bool optional,
                         const std::string& name, std::int64_t rows, ColumnValues& values);
  void decode_values(std::int32_t encoding, std::string_view body, std::size_t count,
                     bool have_dictionary, const ColumnValues& dictionary, ColumnValues& values);

  std::string path_;
  std::ifstream file_;
  std::uint64_t file_size_ = 0;
  TableSchema schema_;
  std::vector<bool> optional_;  ///< per column: OPTIONAL in the file (no nulls may occur)
  std::uint64_t num_rows_ = 0;
  std::vector<parquet_format::RowGroupMetaData> row_groups_;
  std::vector<KeyValue> key_value_metadata_;
  std::string created_by_;
  std::string chunk_buffer_;  // reused across chunks
  std::string page_buffer_;
};

}  // namespace gwsweep
