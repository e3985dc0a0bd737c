#include "parquet/parquet_reader.hpp"

#include <zstd.h>

#include <bit>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

#include "parquet/parquet_metadata_decoder.hpp"

namespace gwsweep {
namespace {

using parquet_format::ColumnChunkMetaData;
using parquet_format::DecodedFileMetaData;
using parquet_format::DecodedPageHeader;
using parquet_format::SchemaElementInfo;

static_assert(std::endian::native == std::endian::little,
              "the Parquet reader copies PLAIN values as they are in memory");

constexpr std::int32_t kRequired = 0;
constexpr std::int32_t kConvertedTypeUtf8 = 0;
constexpr std::int32_t kPageTypeData = 0;
constexpr std::int32_t kEncodingPlain = 0;
constexpr std::size_t kTailSize = 8;  // footer length (4 bytes) + "PAR1"

std::uint32_t load_u32_le(const char* p) {
  std::uint32_t value = 0;
  std::memcpy(&value, p, 4);
  return value;
}

// The ColumnSpec of one leaf, or a runtime_error saying why we cannot read it.
ColumnSpec leaf_column(const SchemaElementInfo& e) {
  const std::string what = "column '" + e.name + "'";
  if (e.num_children && *e.num_children != 0) {
    throw std::runtime_error(what + " is a group (nested schemas are not supported)");
  }
  if (!e.type) throw std::runtime_error(what + " has no physical type");
  if (e.repetition_type.value_or(-1) != kRequired) {
    throw std::runtime_error(what + " is not REQUIRED (nulls and lists are not supported)");
  }
  ColumnSpec column;
  column.name = e.name;
  switch (*e.type) {
    case 0:
      column.type = PhysicalType::boolean;
      break;
    case 1:
      column.type = PhysicalType::int32;
      break;
    case 2:
      column.type = PhysicalType::int64;
      break;
    case 5:
      column.type = PhysicalType::float64;
      break;
    case 6:
      column.type = PhysicalType::byte_array;
      break;
    default:
      throw std::runtime_error(what + " has unsupported physical type " + std::to_string(*e.type));
  }
  const bool utf8 = e.converted_type == kConvertedTypeUtf8 || e.string_logical_type;
  if (e.other_logical_type || (e.converted_type && *e.converted_type != kConvertedTypeUtf8) ||
      (utf8 && column.type != PhysicalType::byte_array)) {
    throw std::runtime_error(what + " has an unsupported logical type");
  }
  if (utf8) column.logical = LogicalType::string;
  return column;
}

// PLAIN-decodes `count` values of `page` onto the end of `values`.
void decode_plain(std::string_view page, std::int32_t count, ColumnValues& values) {
  const auto n = static_cast<std::size_t>(count);
  const auto fixed = [&](auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    if (page.size() != n * sizeof(T)) {
      throw std::runtime_error("page of " + std::to_string(page.size()) + " bytes for " +
                               std::to_string(n) + " values of " + std::to_string(sizeof(T)));
    }
    const std::size_t old_size = v.size();
    v.resize(old_size + n);
    std::memcpy(v.data() + old_size, page.data(), page.size());
  };
  std::visit(
      [&](auto& v) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        if constexpr (std::is_same_v<T, bool>) {
          if (page.size() != (n + 7) / 8) throw std::runtime_error("boolean page size mismatch");
          for (std::size_t i = 0; i < n; ++i) {
            v.push_back(((static_cast<unsigned char>(page[i / 8]) >> (i % 8)) & 1) != 0);
          }
        } else if constexpr (std::is_same_v<T, std::string>) {
          std::size_t pos = 0;
          for (std::size_t i = 0; i < n; ++i) {
            if (page.size() - pos < 4) throw std::runtime_error("byte array length cut short");
            const std::uint32_t length = load_u32_le(page.data() + pos);
            pos += 4;
            if (page.size() - pos < length) throw std::runtime_error("byte array cut short");
            v.emplace_back(page.substr(pos, length));
            pos += length;
          }
          if (pos != page.size()) throw std::runtime_error("bytes left over after the values");
        } else {
          fixed(v);
        }
      },
      values);
}

}  // namespace

void ParquetReader::fail(const std::string& what) const {
  throw std::runtime_error(path_ + ": " + what);
}

ParquetReader::ParquetReader(const std::string& path) : path_(path) {
  file_.open(path, std::ios::binary);
  if (!file_) fail("cannot open");
  file_.seekg(0, std::ios::end);
  file_size_ = static_cast<std::uint64_t>(file_.tellg());
  if (file_size_ < parquet_format::kMagicSize + kTailSize) fail("too small to be Parquet");

  // "PAR1" at both ends; the footer sits just before its length word.
  char head[4];
  char tail[kTailSize];
  file_.seekg(0);
  file_.read(head, 4);
  file_.seekg(static_cast<std::streamoff>(file_size_ - kTailSize));
  file_.read(tail, kTailSize);
  if (!file_) fail("cannot read");
  if (std::memcmp(head, parquet_format::kMagic, 4) != 0 ||
      std::memcmp(tail + 4, parquet_format::kMagic, 4) != 0) {
    fail("not a Parquet file (no PAR1 magic)");
  }
  const std::uint64_t footer_size = load_u32_le(tail);
  if (footer_size > file_size_ - parquet_format::kMagicSize - kTailSize) {
    fail("footer length " + std::to_string(footer_size) + " exceeds the file");
  }
  const std::uint64_t footer_start = file_size_ - kTailSize - footer_size;
  std::string footer(footer_size, '\0');
  file_.seekg(static_cast<std::streamoff>(footer_start));
  file_.read(footer.data(), static_cast<std::streamsize>(footer_size));
  if (!file_) fail("cannot read the footer");

  DecodedFileMetaData metadata;
  try {
    metadata = parquet_format::decode_file_metadata(footer);
    if (metadata.schema.empty()) throw std::runtime_error("empty schema");
    const SchemaElementInfo& root = metadata.schema.front();
    if (root.num_children.value_or(-1) != static_cast<std::int64_t>(metadata.schema.size() - 1)) {
      throw std::runtime_error("schema is not flat (root children " +
                               std::to_string(root.num_children.value_or(-1)) + ", " +
                               std::to_string(metadata.schema.size() - 1) + " leaves)");
    }
    for (std::size_t i = 1; i < metadata.schema.size(); ++i) {
      schema_.push_back(leaf_column(metadata.schema[i]));
    }
    validate_schema(schema_);
  } catch (const std::exception& e) {
    fail(e.what());
  }

  // Units and descriptions travel as key-value metadata (see schema_key_value_metadata()).
  std::unordered_map<std::string, std::string> entries;
  for (const KeyValue& kv : metadata.key_value_metadata) entries[kv.key] = kv.value;
  for (ColumnSpec& column : schema_) {
    if (auto it = entries.find(unit_metadata_key(column.name)); it != entries.end()) {
      column.unit = it->second;
    }
    if (auto it = entries.find(description_metadata_key(column.name)); it != entries.end()) {
      column.description = it->second;
    }
  }

  // Row groups must match the schema and lie within the data section.
  std::int64_t rows = 0;
  for (std::size_t g = 0; g < metadata.row_groups.size(); ++g) {
    const parquet_format::RowGroupMetaData& group = metadata.row_groups[g];
    const std::string where = "row group " + std::to_string(g);
    if (group.num_rows < 0) fail(where + ": negative row count");
    if (group.columns.size() != schema_.size()) fail(where + ": column count differs from schema");
    for (std::size_t c = 0; c < schema_.size(); ++c) {
      const ColumnChunkMetaData& chunk = group.columns[c];
      if (chunk.path != schema_[c].name || chunk.type != schema_[c].type) {
        fail(where + ": chunk " + std::to_string(c) + " does not match column '" + schema_[c].name +
             "'");
      }
      if (chunk.num_values != group.num_rows) fail(where + ": value count differs from rows");
      if (chunk.data_page_offset < static_cast<std::int64_t>(parquet_format::kMagicSize) ||
          chunk.total_compressed_size < 0 ||
          static_cast<std::uint64_t>(chunk.total_compressed_size) >
              footer_start - static_cast<std::uint64_t>(chunk.data_page_offset)) {
        fail(where + ", column '" + schema_[c].name + "': chunk lies outside the data");
      }
    }
    rows += group.num_rows;
  }
  if (rows != metadata.num_rows || rows < 0) fail("row groups do not add up to num_rows");
  num_rows_ = static_cast<std::uint64_t>(rows);
  row_groups_ = std::move(metadata.row_groups);
  key_value_metadata_ = std::move(metadata.key_value_metadata);
  created_by_ = std::move(metadata.created_by);
}

void ParquetReader::read_row_group(std::size_t index, RowBatch& batch) {
  const parquet_format::RowGroupMetaData& group = row_groups_.at(index);
  batch.columns.resize(schema_.size());
  for (std::size_t c = 0; c < schema_.size(); ++c) {
    ColumnValues& values = batch.columns[c];
    if (values.index() == column_values_index(schema_[c].type)) {
      std::visit([](auto& v) { v.clear(); }, values);  // keep the capacity
    } else {
      values = empty_column_values(schema_[c].type);
    }
    try {
      read_column_chunk(group.columns[c], group.num_rows, values);
    } catch (const std::exception& e) {
      fail("row group " + std::to_string(index) + ", column '" + schema_[c].name +
           "': " + e.what());
    }
  }
}

RowBatch ParquetReader::read_all() {
  RowBatch all = RowBatch::for_schema(schema_);
  RowBatch group;
  for (std::size_t g = 0; g < row_groups_.size(); ++g) {
    read_row_group(g, group);
    for (std::size_t c = 0; c < schema_.size(); ++c) {
      std::visit(
          [&](auto& into) {
            const auto& from = std::get<std::decay_t<decltype(into)>>(group.columns[c]);
            into.insert(into.end(), from.begin(), from.end());
          },
          all.columns[c]);
    }
  }
  return all;
}

void ParquetReader::read_column_chunk(const ColumnChunkMetaData& chunk, std::int64_t rows,
                                      ColumnValues& values) {
  chunk_buffer_.resize(static_cast<std::size_t>(chunk.total_compressed_size));
  file_.clear();
  file_.seekg(chunk.data_page_offset);
  file_.read(chunk_buffer_.data(), static_cast<std::streamsize>(chunk_buffer_.size()));
  if (!file_) throw std::runtime_error("cannot read the chunk");

  const std::string_view data(chunk_buffer_);
  std::size_t pos = 0;
  std::int64_t values_read = 0;
  while (pos < data.size()) {
    const DecodedPageHeader header = parquet_format::decode_page_header(data.substr(pos));
    if (header.type != kPageTypeData) {
      throw std::runtime_error("page type " + std::to_string(header.type) +
                               " (only v1 data pages, no dictionary, are supported)");
    }
    if (header.encoding.value_or(-1) != kEncodingPlain) {
      throw std::runtime_error("encoding " + std::to_string(header.encoding.value_or(-1)) +
                               " (only PLAIN is supported)");
    }
    const std::int32_t count = header.num_values.value_or(-1);
    if (count < 0 || header.compressed_page_size < 0 || header.uncompressed_page_size < 0 ||
        count > rows - values_read) {
      throw std::runtime_error("bad page header");
    }
    pos += header.header_size;
    if (static_cast<std::size_t>(header.compressed_page_size) > data.size() - pos) {
      throw std::runtime_error("page runs past the chunk");
    }
    std::string_view body = data.substr(pos, static_cast<std::size_t>(header.compressed_page_size));
    pos += body.size();
    if (chunk.codec == parquet_format::Codec::zstd) {
      // Check the frame's own size field before allocating: a corrupt header must not make us
      // reserve gigabytes.
      if (ZSTD_getFrameContentSize(body.data(), body.size()) !=
          static_cast<unsigned long long>(header.uncompressed_page_size)) {
        throw std::runtime_error("zstd frame size differs from the page header");
      }
      page_buffer_.resize(static_cast<std::size_t>(header.uncompressed_page_size));
      const std::size_t size =
          ZSTD_decompress(page_buffer_.data(), page_buffer_.size(), body.data(), body.size());
      if (ZSTD_isError(size) || size != page_buffer_.size()) {
        throw std::runtime_error("zstd page does not decompress to its stated size");
      }
      body = page_buffer_;
    } else if (body.size() != static_cast<std::size_t>(header.uncompressed_page_size)) {
      throw std::runtime_error("uncompressed page sizes disagree");
    }
    decode_plain(body, count, values);
    values_read += count;
  }
  if (values_read != rows) {
    throw std::runtime_error(std::to_string(values_read) + " values for " + std::to_string(rows) +
                             " rows");
  }
}

}  // namespace gwsweep
