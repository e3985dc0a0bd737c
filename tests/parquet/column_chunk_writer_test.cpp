// Column chunks byte for byte: PLAIN layout, page splitting, page CRCs, and the statistics bytes,
// including the infinite bounds and nan_count that DuckDB does not report.

#include "parquet/column_chunk_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "tests/support/file_bytes.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;
using parquet_format::Codec;
using parquet_format::ColumnChunkMetaData;

template <typename T>
std::string plain(const std::vector<T>& values) {
  std::string out(values.size() * sizeof(T), '\0');
  std::memcpy(out.data(), values.data(), out.size());
  return out;
}

// One uncompressed page as the writer lays it out: its header, with the CRC-32 of `body` (the
// page's bytes as stored), then `body`.
std::string page_of(std::int32_t values, const std::string& body) {
  const auto size = static_cast<std::int32_t>(body.size());
  std::string out;
  parquet_format::append_page_header(
      out, {.num_values = values,
            .uncompressed_page_size = size,
            .compressed_page_size = size,
            .crc = static_cast<std::uint32_t>(
                crc32_z(0, reinterpret_cast<const Bytef*>(body.data()), body.size()))});
  return out + body;
}

// Writes one chunk of `values` (uncompressed) and returns its metadata and bytes.
struct Chunk {
  ColumnChunkMetaData meta;
  std::string bytes;
};

Chunk write_chunk(const ColumnSpec& column, const ColumnValues& values, std::size_t page_bytes) {
  const testing_support::TempDir dir("chunk");
  const fs::path path = dir.file("chunk.bin");
  PageCompressor compressor(Codec::uncompressed, 0);
  auto writer = make_column_chunk_writer(column, compressor, page_bytes);
  // Two appends, to cover a chunk built from several batches.
  const std::size_t n = column_size(values);
  writer->append(values, 0, n / 2);
  writer->append(values, n / 2, n);
  EXPECT_EQ(writer->num_values(), static_cast<std::int64_t>(n));
  Chunk chunk;
  {
    PartialFile file(regular_file_target(path.string()));
    file.write("PAR1");
    chunk.meta = writer->finish(file);
    EXPECT_EQ(writer->num_values(), 0);  // ready for the next row group
    file.commit();
  }
  chunk.bytes = testing_support::file_bytes(path).substr(4);
  return chunk;
}

TEST(ColumnChunkWriter, DoublesOnePage) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> values = {1.5, -inf, 2.0, inf, -0.0};
  const Chunk chunk = write_chunk(double_column("x", "", ""), values, 1 << 20);
  const std::string body = plain(values);
  ASSERT_EQ(body.size(), 40u);
  EXPECT_EQ(chunk.bytes, page_of(5, body));
  EXPECT_EQ(chunk.meta.data_page_offset, 4);
  EXPECT_EQ(chunk.meta.num_values, 5);
  EXPECT_EQ(chunk.meta.total_uncompressed_size, static_cast<std::int64_t>(chunk.bytes.size()));
  EXPECT_EQ(chunk.meta.total_compressed_size, static_cast<std::int64_t>(chunk.bytes.size()));
  EXPECT_EQ(chunk.meta.statistics.min_value, plain(std::vector<double>{-inf}));
  EXPECT_EQ(chunk.meta.statistics.max_value, plain(std::vector<double>{inf}));
  EXPECT_EQ(chunk.meta.statistics.null_count, 0);
  EXPECT_EQ(chunk.meta.statistics.nan_count, 0);  // the spec requires it for DOUBLE
}

// 1 KiB pages hold 128 doubles: 300 values make pages of 128, 128 and 44.
TEST(ColumnChunkWriter, SplitsFixedWidthPagesByCount) {
  std::vector<std::int64_t> values(300);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<std::int64_t>(i) - 7;
  const Chunk chunk = write_chunk(int64_column("n", "", ""), values, 1024);
  const auto part = [&](std::size_t begin, std::size_t end) {
    return plain(std::vector<std::int64_t>(values.begin() + begin, values.begin() + end));
  };
  EXPECT_EQ(chunk.bytes, page_of(128, part(0, 128)) + page_of(128, part(128, 256)) +
                             page_of(44, part(256, 300)));
  EXPECT_EQ(chunk.meta.statistics.min_value, plain(std::vector<std::int64_t>{-7}));
  EXPECT_EQ(chunk.meta.statistics.max_value, plain(std::vector<std::int64_t>{292}));
  EXPECT_FALSE(chunk.meta.statistics.nan_count.has_value());
}

// BOOLEAN is bit-packed, least significant bit first: 1,0,1,1,0,0,0,0, 1 -> 0x0D 0x01.
TEST(ColumnChunkWriter, BooleansAreBitPacked) {
  const std::vector<bool> values = {true, false, true, true, false, false, false, false, true};
  const Chunk chunk = write_chunk(bool_column("b", ""), values, 1 << 20);
  EXPECT_EQ(chunk.bytes, page_of(9, std::string("\x0D\x01", 2)));
  EXPECT_EQ(chunk.meta.statistics.min_value, std::string(1, '\0'));
  EXPECT_EQ(chunk.meta.statistics.max_value, std::string(1, '\1'));
}

// BYTE_ARRAY: a 4-byte length before each value; statistics are the bare bytes in unsigned
// order, so "\xC3\xA9" (é) sorts after "z".
TEST(ColumnChunkWriter, ByteArraysAreLengthPrefixed) {
  const std::vector<std::string> values = {"z", "", "\xC3\xA9", "ab"};
  const Chunk chunk = write_chunk(string_column("s", ""), values, 1 << 20);
  const std::string body = std::string("\x01\0\0\0z", 5) + std::string("\0\0\0\0", 4) +
                           std::string("\x02\0\0\0\xC3\xA9", 6) + std::string("\x02\0\0\0ab", 6);
  ASSERT_EQ(body.size(), 21u);
  EXPECT_EQ(chunk.bytes, page_of(4, body));
  EXPECT_EQ(chunk.meta.statistics.min_value, "");
  EXPECT_EQ(chunk.meta.statistics.max_value, "\xC3\xA9");
}

// Strings end a page once it reaches the page size (here after each 1,500-byte value).
TEST(ColumnChunkWriter, SplitsByteArrayPagesBySize) {
  const std::vector<std::string> values = {std::string(1500, 'a'), std::string(1500, 'b'), "c"};
  const Chunk chunk = write_chunk(string_column("s", ""), values, 1024);
  const auto page = [&](const std::string& v) {
    const auto size = static_cast<std::uint32_t>(v.size());
    return page_of(1, std::string(reinterpret_cast<const char*>(&size), 4) + v);
  };
  EXPECT_EQ(chunk.bytes, page(values[0]) + page(values[1]) + page(values[2]));
}

}  // namespace
}  // namespace gwsweep
