#pragma once
// A streaming Parquet writer for flat tables of REQUIRED columns: rows arrive in batches, every
// `row_group_rows` rows become a row group on disk, and close() writes the footer. Only what the
// study results need: PLAIN encoding, v1 data pages, no dictionary, no nulls, ZSTD or no
// compression, chunk statistics (min/max, null_count, nan_count) and key-value metadata.
//
// File layout (Apache Parquet format): "PAR1", then per row group one chunk per column (each a
// sequence of PageHeader + page body), then the Thrift compact FileMetaData, its length as a
// 4-byte little-endian integer, and "PAR1".
//
// Atomic output: everything is written to "<path>.partial" (see PartialFile) and renamed to
// <path> by close(). A writer destroyed without close() removes the partial file, so <path>
// exists only when complete.
//
// Checkpoints and resume: checkpoint() writes the buffered rows as a row group and fsyncs; then
// last_row_group() gives that group's metadata (checkpoint_footer(): the whole footer so far). A
// caller that stores the row groups, with partial_path()'s size at that moment
// (checkpoint_bytes()), can later continue with resume() (checkpoint_journal.hpp stores them
// one record per row group): the partial file is cut back to that size (dropping a torn row group a killed
// process may have left) and appending goes on as if the writer had never stopped, so the final
// file is byte for byte the one an uninterrupted writer would have made. suspend() checkpoints
// and closes the writer keeping the partial file, for a clean stop.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "parquet/column_chunk_writer.hpp"
#include "parquet/page_compressor.hpp"
#include "parquet/parquet_metadata.hpp"
#include "io/durable_file.hpp"
#include "table/table_schema.hpp"
#include "table/row_batch.hpp"

namespace gwsweep {

enum class ParquetCompression { uncompressed, zstd };

struct ParquetWriterOptions {
  /// Rows per row group (> 0). Larger groups compress better and make the footer smaller; the
  /// writer buffers one row group in memory, about row_group_rows * (bytes per row).
  std::size_t row_group_rows = 65536;
  ParquetCompression compression = ParquetCompression::zstd;
  /// zstd level: 1..22 (higher is smaller and slower), negative for zstd's fast modes.
  int zstd_level = 3;
  /// Target uncompressed size of a data page (1 KiB .. 512 MiB); chunks larger than this are
  /// split into several pages so a reader can decode a page at a time.
  std::size_t page_bytes = std::size_t{1} << 20;
  /// The footer's created_by; empty: parquet_created_by(). `gwsweep merge` keeps its shards'.
  std::string created_by;
};

/// created_by of the files we write: "gwsweep version <project version>", the form the Parquet
/// spec suggests ("<application> version <version>").
std::string parquet_created_by();

class ParquetWriter {
 public:
  ParquetWriter() = default;
  /// Removes the partial file if the writer was opened and not closed.
  ~ParquetWriter();
  ParquetWriter(ParquetWriter&&) noexcept;
  ParquetWriter& operator=(ParquetWriter&&) noexcept;
  ParquetWriter(const ParquetWriter&) = delete;
  ParquetWriter& operator=(const ParquetWriter&) = delete;

  /// Starts a file that will appear at `path` on close(). `key_value_metadata` is stored in the
  /// footer after the schema's own entries (units and descriptions, see
  /// schema_key_value_metadata()). Throws std::invalid_argument for a bad schema, bad options
  /// or a key that appears twice; std::runtime_error if the partial file cannot be created;
  /// std::logic_error if the writer is already open.
  void open(const std::string& path, TableSchema schema, ParquetWriterOptions options = {},
            std::vector<KeyValue> key_value_metadata = {});
  /// The same for a classified output (resolve_output_target): a regular file as above; a
  /// stream (device, FIFO, standard output) is written straight, and can be neither
  /// checkpointed for a resume nor suspended.
  void open(const OutputTarget& target, TableSchema schema, ParquetWriterOptions options = {},
            std::vector<KeyValue> key_value_metadata = {});

  /// Appends the rows of `batch` (see RowBatch for the types); writes a row group to the
  /// partial file each time row_group_rows rows have accumulated. The whole batch is validated
  /// first: on std::invalid_argument (wrong column count or type, unequal lengths, NaN, invalid
  /// UTF-8; the message names the column and file row) nothing of it has been appended and the
  /// writer stays usable. Throws std::runtime_error on a write error, after which the partial
  /// file is removed and the writer is closed; std::logic_error if not open.
  void append(const RowBatch& batch);

  /// Writes the buffered rows (if any) as a row group, even if smaller than row_group_rows, and
  /// fsyncs the partial file: everything appended so far is then on disk in complete row groups.
  /// Errors as for append().
  void checkpoint();

  /// Continues a file from a checkpoint: reopens "<path>.partial", truncates it to
  /// `checkpoint_bytes` and takes `row_groups` (decoded from checkpoint_footer()) as already
  /// written. `schema`, `options` and `key_value_metadata` must be those of the original open()
  /// for the result to be the same file. Throws as open(), plus std::runtime_error when the
  /// partial file is missing, shorter than checkpoint_bytes, or locked; std::invalid_argument
  /// when a row group does not have one chunk per schema column.
  void resume(const std::string& path, TableSchema schema, ParquetWriterOptions options,
              std::vector<KeyValue> key_value_metadata,
              std::vector<parquet_format::RowGroupMetaData> row_groups,
              std::uint64_t checkpoint_bytes);

  /// Appends a row group that another writer encoded with the same schema and options (a shard's,
  /// for `gwsweep merge`): `bytes` are its column chunks exactly as stored, from `group`'s
  /// file_offset on, and `group` its metadata from that file's footer. The bytes are copied
  /// as they are (pages hold no file offsets); the metadata is moved to where the bytes land
  /// here, with this file's ordinal. Precondition: no rows buffered (call it only between whole
  /// row groups). Throws std::invalid_argument when the group does not match the schema (column
  /// count, names, types), its chunks are not contiguous from file_offset, or the byte count is
  /// not total_compressed_size; std::logic_error with rows buffered; write errors as append().
  void append_encoded_row_group(std::string_view bytes, parquet_format::RowGroupMetaData group);

  /// The Thrift compact FileMetaData of the row groups written so far (not of buffered rows): the
  /// footer the file would get if it ended here. Precondition: open. Its size grows with the row
  /// groups: a checkpoint after every row group should store last_row_group() instead (see
  /// checkpoint_journal.hpp) and the footer_without_row_groups() once.
  std::string checkpoint_footer() const;
  /// The FileMetaData without row groups (schema, key-value metadata, created_by): what, with
  /// the row groups, makes checkpoint_footer(). Precondition: open.
  std::string footer_without_row_groups() const;
  /// The metadata of the row group written last. Precondition: num_row_groups() > 0.
  const parquet_format::RowGroupMetaData& last_row_group() const { return row_groups_.back(); }
  /// Bytes of the partial file written so far (its size after a checkpoint).
  std::uint64_t checkpoint_bytes() const { return file_.size(); }

  /// checkpoint(), then closes the writer keeping the partial file for a later resume().
  void suspend();

  /// Writes the last row group and the footer, then renames the partial file to the final path.
  /// The writer is closed afterwards and can be opened again. A file with zero rows is valid
  /// (schema, no row groups). Throws std::runtime_error on a write error (the partial file is
  /// removed, nothing appears at the final path), std::logic_error if not open.
  void close();

  bool is_open() const { return file_.is_open(); }
  /// True when writing straight to a stream (no partial file, no resume).
  bool is_stream() const { return file_.is_stream(); }
  /// Rows appended so far (written or buffered).
  std::uint64_t num_rows() const { return rows_flushed_ + rows_buffered_; }
  /// Row groups written to the partial file so far.
  std::size_t num_row_groups() const { return row_groups_.size(); }
  const TableSchema& schema() const { return schema_; }
  /// Where the file is written until close() ("<path>.partial").
  const std::string& partial_path() const { return file_.partial_path(); }

 private:
  void require_open(const char* operation) const;
  void append_validated(const RowBatch& batch);
  void flush_row_group();
  void finish_file();
  void start(const OutputTarget& target, TableSchema schema, ParquetWriterOptions options,
             std::vector<KeyValue> key_value_metadata, const std::uint64_t* checkpoint_bytes);
  parquet_format::FileMetaData file_metadata(bool with_row_groups = true) const;
  void abandon() noexcept;  // after a write error: remove the partial file, close the writer

  TableSchema schema_;
  ParquetWriterOptions options_;
  std::vector<KeyValue> key_value_metadata_;
  PartialFile file_;
  std::unique_ptr<PageCompressor> compressor_;  // on the heap: chunk writers point to it
  std::vector<std::unique_ptr<ColumnChunkWriter>> columns_;
  std::vector<parquet_format::RowGroupMetaData> row_groups_;
  std::uint64_t rows_flushed_ = 0;
  std::size_t rows_buffered_ = 0;
};

}  // namespace gwsweep
