#include "parquet/column_chunk_writer.hpp"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

namespace gwsweep {
namespace {

using parquet_format::ColumnChunkMetaData;

// PLAIN encoding is little endian; on a little-endian host it is a plain copy of the values.
static_assert(std::endian::native == std::endian::little,
              "the Parquet writer copies values as they are in memory");

template <typename T>
void append_plain(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

template <typename T>
std::string plain_bytes(T value) {
  std::string out;
  append_plain(out, value);
  return out;
}

// The finished pages of one chunk, and the page being filled. Type-independent.
class PageSequence {
 public:
  explicit PageSequence(PageCompressor& compressor) : compressor_(compressor) {}

  std::string& body() { return body_; }
  std::int32_t body_values() const { return body_values_; }
  void count_values(std::size_t n) {
    body_values_ += static_cast<std::int32_t>(n);
    chunk_values_ += static_cast<std::int64_t>(n);
  }
  std::int64_t chunk_values() const { return chunk_values_; }

  // Compresses the page being filled and appends header and body to the chunk.
  void end_page() {
    if (body_values_ == 0) return;
    const std::string_view stored = compressor_.compress(body_);
    parquet_format::DataPageHeader header;
    header.num_values = body_values_;
    header.uncompressed_page_size = static_cast<std::int32_t>(body_.size());
    header.compressed_page_size = static_cast<std::int32_t>(stored.size());
    header.crc = static_cast<std::uint32_t>(crc32_z(
        crc32_z(0, nullptr, 0), reinterpret_cast<const Bytef*>(stored.data()), stored.size()));
    const std::size_t header_start = chunk_.size();
    parquet_format::append_page_header(chunk_, header);
    const auto header_size = static_cast<std::int64_t>(chunk_.size() - header_start);
    chunk_.append(stored);
    uncompressed_size_ += header_size + header.uncompressed_page_size;
    compressed_size_ += header_size + header.compressed_page_size;
    body_.clear();
    body_values_ = 0;
  }

  // Writes the chunk (after end_page()) and fills in the size fields of `meta`.
  void write(PartialFile& file, ColumnChunkMetaData& meta) {
    end_page();
    meta.codec = compressor_.codec();
    meta.num_values = chunk_values_;
    meta.total_uncompressed_size = uncompressed_size_;
    meta.total_compressed_size = compressed_size_;
    meta.data_page_offset = static_cast<std::int64_t>(file.size());
    file.write(chunk_);
    chunk_.clear();
    chunk_values_ = 0;
    uncompressed_size_ = 0;
    compressed_size_ = 0;
  }

 private:
  PageCompressor& compressor_;
  std::string body_;  // PLAIN values of the page being filled
  std::int32_t body_values_ = 0;
  std::string chunk_;  // finished pages, headers included, ready to write
  std::int64_t chunk_values_ = 0;
  std::int64_t uncompressed_size_ = 0;
  std::int64_t compressed_size_ = 0;
};

// Min and max under the column's TYPE_ORDER: signed for integers, numeric for doubles (no NaN
// reaches here), false < true, unsigned bytewise for byte arrays (std::string's order).
template <typename T>
struct MinMax {
  bool any = false;
  T min{};
  T max{};
  void add(const T& value) {
    if (!any) {
      min = max = value;
      any = true;
      return;
    }
    if (value < min) min = value;
    if (max < value) max = value;
  }
};

// Fixed-width types: INT32, INT64, DOUBLE. Pages hold page_bytes / sizeof(T) values.
template <typename T>
class FixedWidthChunkWriter final : public ColumnChunkWriter {
 public:
  FixedWidthChunkWriter(PageCompressor& compressor, std::size_t page_bytes)
      : pages_(compressor), values_per_page_(std::max<std::size_t>(1, page_bytes / sizeof(T))) {}

  void append(const ColumnValues& values, std::size_t begin, std::size_t end) override {
    const std::vector<T>& v = std::get<std::vector<T>>(values);
    for (std::size_t i = begin; i < end; ++i) stats_.add(v[i]);
    while (begin < end) {
      const std::size_t room = values_per_page_ - static_cast<std::size_t>(pages_.body_values());
      const std::size_t n = std::min(room, end - begin);
      pages_.body().append(reinterpret_cast<const char*>(v.data() + begin), n * sizeof(T));
      pages_.count_values(n);
      begin += n;
      if (static_cast<std::size_t>(pages_.body_values()) == values_per_page_) pages_.end_page();
    }
  }

  std::int64_t num_values() const override { return pages_.chunk_values(); }

  ColumnChunkMetaData finish(PartialFile& file) override {
    ColumnChunkMetaData meta;
    pages_.write(file, meta);
    if (stats_.any) {
      T min = stats_.min;
      T max = stats_.max;
      if constexpr (std::is_floating_point_v<T>) {
        // The spec's rule for TYPE_ORDER: a zero min is written as -0.0, a zero max as +0.0,
        // because readers cannot tell which zero the chunk holds.
        if (min == 0) min = -0.0;
        if (max == 0) max = +0.0;
        meta.statistics.nan_count = 0;
      }
      meta.statistics.min_value = plain_bytes(min);
      meta.statistics.max_value = plain_bytes(max);
    } else if constexpr (std::is_floating_point_v<T>) {
      meta.statistics.nan_count = 0;
    }
    stats_ = {};
    return meta;
  }

 private:
  PageSequence pages_;
  std::size_t values_per_page_;
  MinMax<T> stats_;
};

// BOOLEAN: PLAIN is bit-packed, least significant bit first, restarting in every page.
class BooleanChunkWriter final : public ColumnChunkWriter {
 public:
  BooleanChunkWriter(PageCompressor& compressor, std::size_t page_bytes)
      : pages_(compressor), values_per_page_(std::max<std::size_t>(8, page_bytes * 8)) {}

  void append(const ColumnValues& values, std::size_t begin, std::size_t end) override {
    const std::vector<bool>& v = std::get<std::vector<bool>>(values);
    for (std::size_t i = begin; i < end; ++i) {
      const int bit = pages_.body_values() % 8;
      if (bit == 0) pages_.body().push_back('\0');
      if (v[i]) pages_.body().back() = static_cast<char>(pages_.body().back() | (1 << bit));
      stats_.add(v[i]);
      pages_.count_values(1);
      if (static_cast<std::size_t>(pages_.body_values()) == values_per_page_) pages_.end_page();
    }
  }

  std::int64_t num_values() const override { return pages_.chunk_values(); }

  ColumnChunkMetaData finish(PartialFile& file) override {
    ColumnChunkMetaData meta;
    pages_.write(file, meta);
    if (stats_.any) {
      // A statistics boolean is PLAIN-encoded as a single byte.
      meta.statistics.min_value = std::string(1, stats_.min ? '\1' : '\0');
      meta.statistics.max_value = std::string(1, stats_.max ? '\1' : '\0');
    }
    stats_ = {};
    return meta;
  }

 private:
  PageSequence pages_;
  std::size_t values_per_page_;
  MinMax<bool> stats_;
};

// BYTE_ARRAY: a 4-byte little-endian length, then the bytes; a page ends once it reaches
// page_bytes. Statistics are the bytes themselves, without the length.
class ByteArrayChunkWriter final : public ColumnChunkWriter {
 public:
  ByteArrayChunkWriter(PageCompressor& compressor, std::size_t page_bytes)
      : pages_(compressor), page_bytes_(page_bytes) {}

  void append(const ColumnValues& values, std::size_t begin, std::size_t end) override {
    const std::vector<std::string>& v = std::get<std::vector<std::string>>(values);
    for (std::size_t i = begin; i < end; ++i) {
      const std::string& value = v[i];
      // A long value would push the page past i32 sizes: give it a page of its own.
      if (pages_.body_values() > 0 && pages_.body().size() + 4 + value.size() > kMaxPageBytes) {
        pages_.end_page();
      }
      append_plain(pages_.body(), static_cast<std::uint32_t>(value.size()));
      pages_.body().append(value);
      stats_.add(value);
      pages_.count_values(1);
      if (pages_.body().size() >= page_bytes_) pages_.end_page();
    }
  }

  std::int64_t num_values() const override { return pages_.chunk_values(); }

  ColumnChunkMetaData finish(PartialFile& file) override {
    ColumnChunkMetaData meta;
    pages_.write(file, meta);
    if (stats_.any) {
      meta.statistics.min_value = stats_.min;
      meta.statistics.max_value = stats_.max;
    }
    stats_ = {};
    return meta;
  }

 private:
  static constexpr std::size_t kMaxPageBytes = std::numeric_limits<std::int32_t>::max() / 2;
  PageSequence pages_;
  std::size_t page_bytes_;
  MinMax<std::string> stats_;
};

}  // namespace

std::unique_ptr<ColumnChunkWriter> make_column_chunk_writer(const ColumnSpec& column,
                                                            PageCompressor& compressor,
                                                            std::size_t page_bytes) {
  std::unique_ptr<ColumnChunkWriter> writer;
  switch (column.type) {
    case PhysicalType::boolean:
      writer = std::make_unique<BooleanChunkWriter>(compressor, page_bytes);
      break;
    case PhysicalType::int32:
      writer = std::make_unique<FixedWidthChunkWriter<std::int32_t>>(compressor, page_bytes);
      break;
    case PhysicalType::int64:
      writer = std::make_unique<FixedWidthChunkWriter<std::int64_t>>(compressor, page_bytes);
      break;
    case PhysicalType::float64:
      writer = std::make_unique<FixedWidthChunkWriter<double>>(compressor, page_bytes);
      break;
    case PhysicalType::byte_array:
      writer = std::make_unique<ByteArrayChunkWriter>(compressor, page_bytes);
      break;
  }
  return writer;
}

}  // namespace gwsweep
