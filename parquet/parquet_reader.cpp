#include "parquet/parquet_reader.hpp"

#include <zlib.h>

#include <bit>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

#include "parquet/delta_encodings.hpp"
#include "parquet/page_decompressor.hpp"
#include "parquet/page_values.hpp"
#include "parquet/parquet_metadata_decoder.hpp"
#include "parquet/rle_hybrid_decoder.hpp"

namespace gwsweep {
namespace {

using parquet_format::ColumnChunkMetaData;
using parquet_format::DecodedFileMetaData;
using parquet_format::DecodedPageHeader;
using parquet_format::SchemaElementInfo;

constexpr std::int32_t kRequired = 0;
constexpr std::int32_t kOptional = 1;
constexpr std::int32_t kConvertedTypeUtf8 = 0;
constexpr std::int32_t kConvertedTypeInt8 = 15;   // INT_8, INT_16, INT_32: on INT32
constexpr std::int32_t kConvertedTypeInt64 = 18;  // INT_64: on INT64
constexpr std::int32_t kPageTypeData = 0;
constexpr std::int32_t kPageTypeDictionary = 2;
constexpr std::int32_t kPageTypeDataV2 = 3;
constexpr std::int32_t kEncodingPlain = 0;
constexpr std::int32_t kEncodingPlainDictionary = 2;  // the v1 name of RLE_DICTIONARY
constexpr std::int32_t kEncodingRle = 3;
constexpr std::int32_t kEncodingDeltaBinaryPacked = 5;
constexpr std::int32_t kEncodingDeltaLengthByteArray = 6;
constexpr std::int32_t kEncodingRleDictionary = 8;
constexpr std::int32_t kEncodingByteStreamSplit = 9;
constexpr std::size_t kTailSize = 8;  // footer length (4 bytes) + "PAR1"

std::uint32_t load_u32_le(const char* p) {
  std::uint32_t value = 0;
  std::memcpy(&value, p, 4);
  return value;
}

std::string hex32(std::uint32_t value) {
  char text[11];
  std::snprintf(text, sizeof text, "0x%08x", value);
  return text;
}

// The largest page body (uncompressed) gwsweep writes: one string of the table's 1 GiB maximum
// with its 4-byte length (fixed-width pages stop at page_bytes, at most 512 MiB). A larger claim
// is not one of our files, and is refused before anything is allocated for it.
constexpr std::int64_t kMaxPageBodyBytes = (std::int64_t{1} << 30) + 4;

// The most values one data page may hold. Run-length and delta encodings let a few bytes stand
// for any number of values, so the page's bytes do not bound what decoding it allocates; this
// does (128 MiB of doubles). Writers cut pages far sooner (gwsweep: 1 MiB of values, at most
// 8 Mi booleans; pyarrow and parquet-mr: 20,000 rows; DuckDB: a row group of 122,880 rows).
constexpr std::int32_t kMaxPageValues = std::int32_t{1} << 24;

// Refuses an uncompressed page size that cannot hold `count` PLAIN values of the column's type:
// checked before decompressing, so a lying header never sizes an allocation.
void check_page_size(const ColumnValues& values, std::int32_t count, std::int32_t size) {
  const auto n = static_cast<std::int64_t>(count);
  if (size > kMaxPageBodyBytes) {
    throw std::runtime_error("uncompressed page of " + std::to_string(size) +
                             " bytes exceeds the reader's limit of " +
                             std::to_string(kMaxPageBodyBytes));
  }
  std::visit(
      [&](const auto& v) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        bool fits = false;
        if constexpr (std::is_same_v<T, bool>) {
          fits = size == (n + 7) / 8;
        } else if constexpr (std::is_same_v<T, std::string>) {
          fits = size >= 4 * n;  // each value has a 4-byte length
        } else {
          fits = size == n * static_cast<std::int64_t>(sizeof(T));
        }
        if (!fits) {
          throw std::runtime_error("uncompressed page of " + std::to_string(size) +
                                   " bytes cannot hold " + std::to_string(count) + " values");
        }
      },
      values);
}

// Signed integer annotations change nothing in how INT32 / INT64 values read.
bool signed_integer_annotation(const SchemaElementInfo& e, PhysicalType type) {
  if (!e.converted_type) return e.signed_int_logical_type;
  const std::int32_t c = *e.converted_type;
  if (type == PhysicalType::int32) return c >= kConvertedTypeInt8 && c < kConvertedTypeInt64;
  return type == PhysicalType::int64 && c == kConvertedTypeInt64;
}

// The ColumnSpec of one leaf, or a runtime_error saying why we cannot read it. `optional` says
// whether the column is OPTIONAL (it has definition levels; other writers make every column so).
// A column name is printed in error messages and written into CSV headers, so one with a control
// character (a newline would split a message or a header line) is refused without being printed.
void check_column_name(const std::string& name, std::size_t position) {
  if (name.empty()) {
    throw std::runtime_error("schema column " + std::to_string(position) + " has an empty name");
  }
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto byte = static_cast<unsigned char>(name[i]);
    if (byte < 0x20 || byte == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", byte);
      throw std::runtime_error("the name of schema column " + std::to_string(position) +
                               " contains the control character " + hex + " at byte " +
                               std::to_string(i + 1));
    }
  }
}

ColumnSpec leaf_column(const SchemaElementInfo& e, std::size_t position, bool& optional) {
  check_column_name(e.name, position);
  const std::string what = "column '" + e.name + "'";
  if (e.num_children && *e.num_children != 0) {
    throw std::runtime_error(what + " is a group (nested schemas are not supported)");
  }
  if (!e.type) throw std::runtime_error(what + " has no physical type");
  const std::int32_t repetition = e.repetition_type.value_or(-1);
  if (repetition != kRequired && repetition != kOptional) {
    throw std::runtime_error(what + " is REPEATED (lists are not supported)");
  }
  optional = repetition == kOptional;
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
  const bool integer = signed_integer_annotation(e, column.type);
  const bool annotated = e.converted_type || e.string_logical_type || e.signed_int_logical_type;
  if (e.other_logical_type || (annotated && !utf8 && !integer) ||
      (utf8 && column.type != PhysicalType::byte_array)) {
    throw std::runtime_error(what + " has an unsupported logical type");
  }
  if (utf8) column.logical = LogicalType::string;
  return column;
}

// The chunk's first page: its dictionary page when the writer put one before the data pages.
std::int64_t chunk_start(const ColumnChunkMetaData& chunk) {
  if (chunk.dictionary_page_offset && *chunk.dictionary_page_offset > 0 &&
      *chunk.dictionary_page_offset < chunk.data_page_offset) {
    return *chunk.dictionary_page_offset;
  }
  return chunk.data_page_offset;
}

std::string null_column_message(const std::string& column, std::int64_t nulls) {
  return "column '" + column + "' has " + std::to_string(nulls) + " null" +
         (nulls == 1 ? "" : "s") +
         ": gwsweep needs complete columns; filter them out, e.g. WHERE " + column + " IS NOT NULL";
}

// The definition levels of `count` values of an OPTIONAL column (max level 1, bit width 1):
// returns how many are present (level 1).
std::size_t count_present(std::string_view levels, std::size_t count) {
  std::vector<std::uint32_t> decoded;
  parquet_format::RleHybridDecoder(levels, 1).decode(count, decoded);
  std::size_t present = 0;
  for (const std::uint32_t level : decoded) present += level;
  return present;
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
  // Every size and offset below comes from the file: each is checked against the file (or the
  // structure around it) before anything is allocated or read for it.
  const std::uint64_t footer_size = load_u32_le(tail);
  const std::uint64_t footer_room = file_size_ - parquet_format::kMagicSize - kTailSize;
  if (footer_size == 0) fail("footer length is 0");
  if (footer_size > footer_room) {
    fail("footer length " + std::to_string(footer_size) + " exceeds the " +
         std::to_string(footer_room) + " bytes between the magic numbers");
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
      bool optional = false;
      schema_.push_back(leaf_column(metadata.schema[i], i, optional));
      optional_.push_back(optional);
    }
    validate_schema(schema_);
  } catch (const std::exception& e) {
    // The reason first: for a foreign file it is what the user needs ("unsupported codec").
    fail(std::string(e.what()) + " (in the footer: " + std::to_string(footer_size) +
         " bytes at offset " + std::to_string(footer_start) + ")");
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
  std::uint64_t rows = 0;
  for (std::size_t g = 0; g < metadata.row_groups.size(); ++g) {
    const parquet_format::RowGroupMetaData& group = metadata.row_groups[g];
    const std::string where = "row group " + std::to_string(g);
    if (group.num_rows < 0) fail(where + ": negative row count " + std::to_string(group.num_rows));
    // Checked: four groups of 2^62 rows must not wrap around to a plausible total.
    if (__builtin_add_overflow(rows, static_cast<std::uint64_t>(group.num_rows), &rows) ||
        rows > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      fail(where + ": the row counts add up to more than 2^63 - 1");
    }
    if (group.columns.size() != schema_.size()) {
      fail(where + ": " + std::to_string(group.columns.size()) + " column chunks for " +
           std::to_string(schema_.size()) + " columns");
    }
    for (std::size_t c = 0; c < schema_.size(); ++c) {
      const ColumnChunkMetaData& chunk = group.columns[c];
      const std::string column = where + ", column '" + schema_[c].name + "'";
      if (chunk.path != schema_[c].name || chunk.type != schema_[c].type) {
        fail(where + ": chunk " + std::to_string(c) + " does not match column '" + schema_[c].name +
             "'");
      }
      if (chunk.num_values != group.num_rows) {
        fail(column + ": " + std::to_string(chunk.num_values) + " values for " +
             std::to_string(group.num_rows) + " rows");
      }
      // The offset first, so that the size check below cannot underflow.
      const std::int64_t start = chunk_start(chunk);
      if (start < static_cast<std::int64_t>(parquet_format::kMagicSize) ||
          static_cast<std::uint64_t>(start) > footer_start) {
        fail(column + ": chunk offset " + std::to_string(start) +
             " lies outside the data (bytes 4 to " + std::to_string(footer_start) + ")");
      }
      if (chunk.total_compressed_size < 0 ||
          static_cast<std::uint64_t>(chunk.total_compressed_size) >
              footer_start - static_cast<std::uint64_t>(start)) {
        fail(column + ": chunk of " + std::to_string(chunk.total_compressed_size) +
             " bytes at offset " + std::to_string(start) +
             " runs past the data (the footer starts at " + std::to_string(footer_start) + ")");
      }
      if (chunk.total_uncompressed_size < 0) {
        fail(column + ": negative uncompressed size " +
             std::to_string(chunk.total_uncompressed_size));
      }
    }
  }
  // Nulls the writer counted are refused when the file is opened, with the whole file's count;
  // a file without statistics is caught page by page (read_column_chunk).
  for (std::size_t c = 0; c < schema_.size(); ++c) {
    if (!optional_[c]) continue;
    std::int64_t nulls = 0;
    for (const parquet_format::RowGroupMetaData& group : metadata.row_groups) {
      const std::int64_t n = group.columns[c].statistics.null_count;
      if (n > 0 && __builtin_add_overflow(nulls, n, &nulls)) nulls = INT64_MAX;
    }
    if (nulls > 0) fail(null_column_message(schema_[c].name, nulls));
  }
  if (metadata.num_rows < 0 || rows != static_cast<std::uint64_t>(metadata.num_rows)) {
    fail("the row groups hold " + std::to_string(rows) + " rows, the footer's num_rows is " +
         std::to_string(metadata.num_rows));
  }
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
      read_column_chunk(group.columns[c], optional_[c], schema_[c].name, group.num_rows, values);
    } catch (const std::bad_alloc&) {
      fail("row group " + std::to_string(index) + ", column '" + schema_[c].name +
           "': not enough memory for its " + std::to_string(group.num_rows) + " values");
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
    append_rows(all, group);
  }
  return all;
}

void ParquetReader::read_column_chunk(const ColumnChunkMetaData& chunk, bool optional,
                                      const std::string& name, std::int64_t rows,
                                      ColumnValues& values) {
  const std::int64_t start = chunk_start(chunk);
  chunk_buffer_.resize(static_cast<std::size_t>(chunk.total_compressed_size));
  file_.clear();
  file_.seekg(start);
  file_.read(chunk_buffer_.data(), static_cast<std::streamsize>(chunk_buffer_.size()));
  if (!file_) throw std::runtime_error("cannot read the chunk");

  ColumnValues dictionary;
  bool have_dictionary = false;
  std::int64_t nulls = 0;
  const std::string_view data(chunk_buffer_);
  std::size_t pos = 0;
  std::int64_t values_read = 0;
  for (std::size_t page = 0; pos < data.size(); ++page) {
    const std::string where = "page " + std::to_string(page) + " (offset " +
                              std::to_string(start + static_cast<std::int64_t>(pos)) + "): ";
    const auto page_error = [&](const std::string& what) {
      return std::runtime_error(where + what);
    };
    DecodedPageHeader header;
    try {
      header = parquet_format::decode_page_header(data.substr(pos));
    } catch (const std::runtime_error& e) {
      throw page_error(std::string("header: ") + e.what());
    }
    if (header.type != kPageTypeData && header.type != kPageTypeDataV2 &&
        header.type != kPageTypeDictionary) {
      throw page_error("page type " + std::to_string(header.type) +
                       " (data pages v1 and v2 and dictionary pages are supported)");
    }
    const std::int32_t encoding = header.encoding.value_or(-1);
    const std::int32_t count = header.num_values.value_or(-1);
    if (count < 0) throw page_error("missing or negative num_values");
    const bool is_data = header.type != kPageTypeDictionary;
    if (count > kMaxPageValues) {
      throw page_error(std::to_string(count) + " values exceed the reader's limit of " +
                       std::to_string(kMaxPageValues) + " per page");
    }
    if (is_data && count > rows - values_read) {
      throw page_error(std::to_string(count) + " values, but only " +
                       std::to_string(rows - values_read) + " rows of the row group are left");
    }
    if (header.compressed_page_size < 0 || header.uncompressed_page_size < 0) {
      throw page_error("negative page size");
    }
    try {
      if (header.uncompressed_page_size > kMaxPageBodyBytes) {
        throw std::runtime_error(
            "uncompressed page of " + std::to_string(header.uncompressed_page_size) +
            " bytes exceeds the reader's limit of " + std::to_string(kMaxPageBodyBytes));
      }
      // Our own pages (PLAIN, no levels) have an exact size: checked before decompressing.
      if (header.type == kPageTypeData && encoding == kEncodingPlain && !optional) {
        check_page_size(values, count, header.uncompressed_page_size);
      }
    } catch (const std::runtime_error& e) {
      throw page_error(e.what());
    }
    pos += header.header_size;
    if (static_cast<std::size_t>(header.compressed_page_size) > data.size() - pos) {
      throw page_error("body of " + std::to_string(header.compressed_page_size) +
                       " bytes runs past the chunk (" + std::to_string(data.size() - pos) +
                       " bytes left)");
    }
    const std::string_view stored =
        data.substr(pos, static_cast<std::size_t>(header.compressed_page_size));
    pos += stored.size();
    if (header.crc) {
      const auto crc = static_cast<std::uint32_t>(crc32_z(
          crc32_z(0, nullptr, 0), reinterpret_cast<const Bytef*>(stored.data()), stored.size()));
      if (crc != *header.crc) {
        throw page_error("CRC mismatch (stored " + hex32(*header.crc) + ", computed " + hex32(crc) +
                         "): the page is damaged");
      }
    }
    try {
      if (!is_data) {
        if (have_dictionary) throw std::runtime_error("a second dictionary page");
        if (encoding != kEncodingPlain && encoding != kEncodingPlainDictionary) {
          throw std::runtime_error("dictionary encoding " + std::to_string(encoding) +
                                   " (only PLAIN is supported)");
        }
        const std::string_view body =
            decompress_page(chunk.codec, stored,
                            static_cast<std::size_t>(header.uncompressed_page_size), page_buffer_);
        // An empty column of the same type (the dictionary page comes before any values).
        dictionary = values;
        std::visit([](auto& v) { v.clear(); }, dictionary);
        parquet_format::decode_plain(body, static_cast<std::size_t>(count), dictionary);
        have_dictionary = true;
        continue;
      }
      // The values section, and how many values are present (not null).
      std::string_view body;
      std::size_t present = static_cast<std::size_t>(count);
      if (header.type == kPageTypeData) {
        body =
            decompress_page(chunk.codec, stored,
                            static_cast<std::size_t>(header.uncompressed_page_size), page_buffer_);
        if (optional) {
          // v1: RLE levels behind a 4-byte length, inside the compressed body.
          if (header.definition_level_encoding.value_or(kEncodingRle) != kEncodingRle) {
            throw std::runtime_error("definition level encoding " +
                                     std::to_string(*header.definition_level_encoding) +
                                     " (only RLE is supported)");
          }
          if (body.size() < 4) throw std::runtime_error("definition levels without their length");
          std::uint32_t length = load_u32_le(body.data());
          if (length > body.size() - 4) {
            throw std::runtime_error("definition levels of " + std::to_string(length) +
                                     " bytes run past the page");
          }
          present = count_present(body.substr(4, length), present);
          body = body.substr(4 + length);
        }
      } else {
        // v2: levels first, never compressed, then the values (compressed when is_compressed).
        const std::int64_t levels = std::int64_t{header.definition_levels_byte_length} +
                                    header.repetition_levels_byte_length;
        if (header.repetition_levels_byte_length != 0) {
          throw std::runtime_error("repetition levels in a flat column");
        }
        if (header.definition_levels_byte_length < 0 || levels > header.compressed_page_size ||
            levels > header.uncompressed_page_size) {
          throw std::runtime_error("definition levels of " +
                                   std::to_string(header.definition_levels_byte_length) +
                                   " bytes do not fit the page");
        }
        if (!optional && levels != 0) {
          throw std::runtime_error("definition levels in a REQUIRED column");
        }
        const auto level_bytes = static_cast<std::size_t>(levels);
        if (optional) present = count_present(stored.substr(0, level_bytes), present);
        const std::size_t values_size =
            static_cast<std::size_t>(header.uncompressed_page_size) - level_bytes;
        body = header.is_compressed
                   ? decompress_page(chunk.codec, stored.substr(level_bytes), values_size,
                                     page_buffer_)
                   : decompress_page(parquet_format::Codec::uncompressed,
                                     stored.substr(level_bytes), values_size, page_buffer_);
      }
      nulls += count - static_cast<std::int64_t>(present);
      // Once a null is seen the column cannot be returned: only the count matters from here.
      if (nulls == 0) decode_values(encoding, body, present, have_dictionary, dictionary, values);
    } catch (const std::runtime_error& e) {
      throw page_error(e.what());
    }
    values_read += count;
  }
  if (nulls > 0)
    throw std::runtime_error(null_column_message(name, nulls) + " (in this row group)");
  if (values_read != rows) {
    throw std::runtime_error(std::to_string(values_read) + " values for " + std::to_string(rows) +
                             " rows");
  }
}

void ParquetReader::decode_values(std::int32_t encoding, std::string_view body, std::size_t count,
                                  bool have_dictionary, const ColumnValues& dictionary,
                                  ColumnValues& values) {
  switch (encoding) {
    case kEncodingPlain:
      parquet_format::decode_plain(body, count, values);
      return;
    case kEncodingPlainDictionary:
    case kEncodingRleDictionary:
      if (!have_dictionary)
        throw std::runtime_error("dictionary indices without a dictionary page");
      parquet_format::decode_dictionary_indices(body, count, dictionary, values);
      return;
    case kEncodingByteStreamSplit:
      parquet_format::decode_byte_stream_split(body, count, values);
      return;
    case kEncodingDeltaBinaryPacked:
      if (auto* int64s = std::get_if<std::vector<std::int64_t>>(&values)) {
        if (parquet_format::decode_delta_binary_packed(body, count, *int64s) != body.size()) {
          throw std::runtime_error("bytes left over after the delta-encoded values");
        }
        return;
      }
      if (auto* int32s = std::get_if<std::vector<std::int32_t>>(&values)) {
        std::vector<std::int64_t> wide;
        if (parquet_format::decode_delta_binary_packed(body, count, wide) != body.size()) {
          throw std::runtime_error("bytes left over after the delta-encoded values");
        }
        // INT32 deltas wrap modulo 2^32: the low 32 bits are the value.
        for (const std::int64_t v : wide) int32s->push_back(static_cast<std::int32_t>(v));
        return;
      }
      break;
    case kEncodingDeltaLengthByteArray:
      if (auto* strings = std::get_if<std::vector<std::string>>(&values)) {
        parquet_format::decode_delta_length_byte_array(body, count, *strings);
        return;
      }
      break;
    case kEncodingRle:
      if (auto* booleans = std::get_if<std::vector<bool>>(&values)) {
        parquet_format::decode_rle_booleans(body, count, *booleans);
        return;
      }
      break;
    default:
      break;
  }
  throw std::runtime_error(
      "encoding " + std::to_string(encoding) +
      " (PLAIN, dictionary, RLE booleans, BYTE_STREAM_SPLIT and the delta encodings of integers "
      "and strings are supported)");
}

}  // namespace gwsweep
