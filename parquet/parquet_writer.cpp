#include "parquet/parquet_writer.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_set>
#include <utility>

#include "gwsweep/version.hpp"

namespace gwsweep {
namespace {

constexpr std::size_t kMinPageBytes = std::size_t{1} << 10;
constexpr std::size_t kMaxPageBytes = std::size_t{1} << 29;

void validate_options(const ParquetWriterOptions& options) {
  if (options.row_group_rows == 0) {
    throw std::invalid_argument("parquet writer: row_group_rows must be positive");
  }
  if (options.page_bytes < kMinPageBytes || options.page_bytes > kMaxPageBytes) {
    throw std::invalid_argument("parquet writer: page_bytes " + std::to_string(options.page_bytes) +
                                " is outside 1 KiB .. 512 MiB");
  }
}

}  // namespace

std::string parquet_created_by() { return std::string("gwsweep version ") + GWSWEEP_VERSION; }

ParquetWriter::~ParquetWriter() = default;  // PartialFile's destructor discards an unclosed file
ParquetWriter::ParquetWriter(ParquetWriter&&) noexcept = default;
ParquetWriter& ParquetWriter::operator=(ParquetWriter&&) noexcept = default;

void ParquetWriter::require_open(const char* operation) const {
  if (!file_.is_open()) {
    throw std::logic_error(std::string("parquet writer: ") + operation + " on a closed writer");
  }
}

void ParquetWriter::open(const std::string& path, TableSchema schema, ParquetWriterOptions options,
                         std::vector<KeyValue> key_value_metadata) {
  open(OutputTarget{OutputKind::regular_file, path, path}, std::move(schema), options,
       std::move(key_value_metadata));
}

void ParquetWriter::open(const OutputTarget& target, TableSchema schema,
                         ParquetWriterOptions options, std::vector<KeyValue> key_value_metadata) {
  if (file_.is_open()) throw std::logic_error("parquet writer: open() while already open");
  start(target, std::move(schema), options, std::move(key_value_metadata), nullptr);
}

void ParquetWriter::resume(const std::string& path, TableSchema schema,
                           ParquetWriterOptions options, std::vector<KeyValue> key_value_metadata,
                           std::vector<parquet_format::RowGroupMetaData> row_groups,
                           std::uint64_t checkpoint_bytes) {
  if (file_.is_open()) throw std::logic_error("parquet writer: resume() while already open");
  for (const parquet_format::RowGroupMetaData& group : row_groups) {
    if (group.columns.size() != schema.size()) {
      throw std::invalid_argument("parquet writer: a checkpointed row group has " +
                                  std::to_string(group.columns.size()) + " columns, the schema " +
                                  std::to_string(schema.size()));
    }
  }
  start(OutputTarget{OutputKind::regular_file, path, path}, std::move(schema), options,
        std::move(key_value_metadata), &checkpoint_bytes);
  row_groups_ = std::move(row_groups);
  for (std::size_t g = 0; g < row_groups_.size(); ++g) {
    rows_flushed_ += static_cast<std::uint64_t>(row_groups_[g].num_rows);
    // A decoded ordinal is 0 where the footer left it out (past the i16 range): restore the
    // position, so the footer written at the end is the uninterrupted writer's.
    row_groups_[g].ordinal = static_cast<std::int32_t>(g);
  }
}

void ParquetWriter::start(const OutputTarget& target, TableSchema schema,
                          ParquetWriterOptions options, std::vector<KeyValue> key_value_metadata,
                          const std::uint64_t* checkpoint_bytes) {
  validate_schema(schema);
  validate_options(options);
  std::vector<KeyValue> metadata = schema_key_value_metadata(schema);
  metadata.insert(metadata.end(), std::make_move_iterator(key_value_metadata.begin()),
                  std::make_move_iterator(key_value_metadata.end()));
  std::unordered_set<std::string_view> keys;
  for (const KeyValue& kv : metadata) {
    if (!keys.insert(kv.key).second) {
      throw std::invalid_argument("parquet writer: metadata key '" + kv.key + "' appears twice");
    }
  }

  // Everything that can fail on input is checked; now create the file and the column state.
  PartialFile file =
      checkpoint_bytes ? PartialFile(target.path, *checkpoint_bytes) : PartialFile(target);
  if (!checkpoint_bytes) {
    file.write(std::string_view(parquet_format::kMagic, parquet_format::kMagicSize));
  }
  auto compressor = std::make_unique<PageCompressor>(options.compression == ParquetCompression::zstd
                                                         ? parquet_format::Codec::zstd
                                                         : parquet_format::Codec::uncompressed,
                                                     options.zstd_level);
  std::vector<std::unique_ptr<ColumnChunkWriter>> columns;
  for (const ColumnSpec& column : schema) {
    columns.push_back(make_column_chunk_writer(column, *compressor, options.page_bytes));
  }

  schema_ = std::move(schema);
  options_ = options;
  key_value_metadata_ = std::move(metadata);
  file_ = std::move(file);
  compressor_ = std::move(compressor);
  columns_ = std::move(columns);
  row_groups_.clear();
  rows_flushed_ = 0;
  rows_buffered_ = 0;
}

void ParquetWriter::abandon() noexcept {
  file_.discard();
  columns_.clear();
  compressor_.reset();
}

void ParquetWriter::append(const RowBatch& batch) {
  require_open("append()");
  validate_batch(schema_, batch, num_rows());
  try {
    append_validated(batch);
  } catch (...) {
    abandon();  // a half-written row group cannot be finished: give the file up
    throw;
  }
}

void ParquetWriter::append_validated(const RowBatch& batch) {
  const std::size_t rows = batch.num_rows();
  std::size_t begin = 0;
  while (begin < rows) {
    // Fill the current row group up to row_group_rows, then write it.
    const std::size_t n = std::min(rows - begin, options_.row_group_rows - rows_buffered_);
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      columns_[c]->append(batch.columns[c], begin, begin + n);
    }
    rows_buffered_ += n;
    begin += n;
    if (rows_buffered_ == options_.row_group_rows) flush_row_group();
  }
}

void ParquetWriter::flush_row_group() {
  if (rows_buffered_ == 0) return;  // never write an empty row group
  parquet_format::RowGroupMetaData group;
  group.num_rows = static_cast<std::int64_t>(rows_buffered_);
  group.ordinal = static_cast<std::int32_t>(row_groups_.size());
  group.file_offset = static_cast<std::int64_t>(file_.size());
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    parquet_format::ColumnChunkMetaData chunk = columns_[c]->finish(file_);
    chunk.type = schema_[c].type;
    chunk.path = schema_[c].name;
    group.total_byte_size += chunk.total_uncompressed_size;
    group.total_compressed_size += chunk.total_compressed_size;
    group.columns.push_back(std::move(chunk));
  }
  row_groups_.push_back(std::move(group));
  rows_flushed_ += rows_buffered_;
  rows_buffered_ = 0;
}

void ParquetWriter::append_encoded_row_group(std::string_view bytes,
                                             parquet_format::RowGroupMetaData group) {
  require_open("append_encoded_row_group()");
  if (rows_buffered_ != 0) {
    throw std::logic_error("parquet writer: append_encoded_row_group() with rows buffered");
  }
  const auto bad = [](const std::string& what) {
    throw std::invalid_argument("parquet writer: an encoded row group " + what);
  };
  if (group.columns.size() != schema_.size()) {
    bad("has " + std::to_string(group.columns.size()) + " columns, the schema " +
        std::to_string(schema_.size()));
  }
  if (group.num_rows <= 0) bad("has no rows");
  // The chunks must follow one another from file_offset, as flush_row_group() writes them, so that
  // moving the bytes moves every chunk by the same amount.
  std::int64_t expected_offset = group.file_offset;
  std::int64_t total_uncompressed = 0;
  for (std::size_t c = 0; c < schema_.size(); ++c) {
    const parquet_format::ColumnChunkMetaData& chunk = group.columns[c];
    if (chunk.path != schema_[c].name || chunk.type != schema_[c].type) {
      bad("has column " + std::to_string(c) + " '" + chunk.path + "' where the schema has '" +
          schema_[c].name + "'");
    }
    if (chunk.num_values != group.num_rows) bad("has chunks of unequal length");
    if (chunk.dictionary_page_offset || chunk.data_page_offset != expected_offset ||
        chunk.total_compressed_size <= 0) {
      bad("is not laid out as this writer writes (contiguous chunks, no dictionary)");
    }
    expected_offset += chunk.total_compressed_size;
    total_uncompressed += chunk.total_uncompressed_size;
  }
  if (expected_offset - group.file_offset != group.total_compressed_size ||
      static_cast<std::int64_t>(bytes.size()) != group.total_compressed_size ||
      total_uncompressed != group.total_byte_size) {
    bad("has " + std::to_string(bytes.size()) + " bytes, its metadata says " +
        std::to_string(group.total_compressed_size));
  }
  const std::int64_t shift = static_cast<std::int64_t>(file_.size()) - group.file_offset;
  try {
    file_.write(bytes);
  } catch (...) {
    abandon();
    throw;
  }
  group.file_offset += shift;
  for (parquet_format::ColumnChunkMetaData& chunk : group.columns) chunk.data_page_offset += shift;
  group.ordinal = static_cast<std::int32_t>(row_groups_.size());
  rows_flushed_ += static_cast<std::uint64_t>(group.num_rows);
  row_groups_.push_back(std::move(group));
}

void ParquetWriter::checkpoint() {
  require_open("checkpoint()");
  try {
    flush_row_group();
    file_.sync();
  } catch (...) {
    abandon();
    throw;
  }
}

void ParquetWriter::suspend() {
  require_open("suspend()");
  if (file_.is_stream()) throw std::logic_error("parquet writer: suspend() on a stream");
  checkpoint();
  file_.release();
  columns_.clear();
  compressor_.reset();
}

parquet_format::FileMetaData ParquetWriter::file_metadata(bool with_row_groups) const {
  parquet_format::FileMetaData metadata;
  metadata.schema = &schema_;
  if (with_row_groups) {
    metadata.num_rows = static_cast<std::int64_t>(rows_flushed_);
    metadata.row_groups = row_groups_;
  }
  metadata.key_value_metadata = key_value_metadata_;
  metadata.created_by = options_.created_by.empty() ? parquet_created_by() : options_.created_by;
  return metadata;
}

std::string ParquetWriter::checkpoint_footer() const {
  require_open("checkpoint_footer()");
  std::string footer;
  parquet_format::append_file_metadata(footer, file_metadata());
  return footer;
}

std::string ParquetWriter::footer_without_row_groups() const {
  require_open("footer_without_row_groups()");
  std::string footer;
  parquet_format::append_file_metadata(footer, file_metadata(/*with_row_groups=*/false));
  return footer;
}

void ParquetWriter::close() {
  require_open("close()");
  try {
    finish_file();
  } catch (...) {
    abandon();
    throw;
  }
}

void ParquetWriter::finish_file() {
  flush_row_group();
  std::string footer;
  parquet_format::append_file_metadata(footer, file_metadata());
  parquet_format::append_footer_tail(footer, footer.size());
  file_.write(footer);
  file_.commit();
  columns_.clear();
  compressor_.reset();
}

}  // namespace gwsweep
