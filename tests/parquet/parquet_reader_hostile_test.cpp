// ParquetReader on hostile files: a valid file from our writer with its footer re-encoded with
// lying fields (row counts that wrap, chunks past the footer, negative sizes), its footer length
// word patched, its footer replaced by hand-made Thrift bombs, or a page damaged. Each must fail
// with a std::runtime_error naming the file and what is wrong, before any allocation a field
// could size (never std::bad_alloc, never a misread).

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <fstream>
#include <limits>
#include <string>

#include "parquet/parquet_metadata.hpp"
#include "parquet/parquet_metadata_decoder.hpp"
#include "parquet/parquet_reader.hpp"
#include "parquet/parquet_writer.hpp"
#include "tests/support/file_bytes.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

using parquet_format::FileMetaData;
using testing_support::file_bytes;

const TableSchema kSchema = {int64_column("sample", "", "index"),
                             double_column("q_w", "N", "a value"), string_column("status", "text")};

RowBatch rows(std::int64_t n) {
  RowBatch b = RowBatch::for_schema(kSchema);
  for (std::int64_t i = 0; i < n; ++i) {
    b.values<std::int64_t>(0).push_back(i);
    b.values<double>(1).push_back(0.1 * static_cast<double>(i * i));
    b.values<std::string>(2).push_back(i % 3 ? "ok" : "projection_failed");
  }
  return b;
}

std::uint32_t load_u32(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + at, 4);
  return value;
}

// A valid file split into its data section and its decoded footer, for patching.
struct ValidFile {
  std::string bytes;
  std::size_t footer_start = 0;
  parquet_format::DecodedFileMetaData footer;

  std::string data() const { return bytes.substr(0, footer_start); }

  // The footer as the writer encodes it, from the decoded fields (possibly patched).
  FileMetaData metadata(const parquet_format::DecodedFileMetaData& m) const {
    FileMetaData out;
    out.schema = &kSchema;
    out.num_rows = m.num_rows;
    out.row_groups = m.row_groups;
    out.key_value_metadata = m.key_value_metadata;
    out.created_by = m.created_by;
    return out;
  }
};

// The data section followed by `footer` and a tail whose length word is `length`.
std::string with_footer(const std::string& data, const std::string& footer, std::uint64_t length) {
  std::string out = data + footer;
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((length >> (8 * i)) & 0xFF));
  return out + "PAR1";
}

std::string with_footer(const std::string& data, const std::string& footer) {
  return with_footer(data, footer, footer.size());
}

class ParquetReaderHostile : public ::testing::Test {
 protected:
  void SetUp() override {
    ParquetWriterOptions options;
    options.row_group_rows = 100;
    options.compression = ParquetCompression::uncompressed;  // values lie in the file as they are
    ParquetWriter writer;
    writer.open(path("valid.parquet"), kSchema, options);
    writer.append(rows(400));
    writer.close();
    valid_.bytes = file_bytes(path("valid.parquet"));
    const std::size_t size = valid_.bytes.size();
    const std::uint32_t footer_size = load_u32(valid_.bytes, size - 8);
    valid_.footer_start = size - 8 - footer_size;
    valid_.footer = parquet_format::decode_file_metadata(
        std::string_view(valid_.bytes).substr(valid_.footer_start, footer_size));
    // The re-encoding is exact, so any difference below is the patch alone.
    std::string footer;
    parquet_format::append_file_metadata(footer, valid_.metadata(valid_.footer));
    ASSERT_EQ(with_footer(valid_.data(), footer), valid_.bytes);
  }

  std::string path(const std::string& name) const { return temp_.file(name).string(); }

  // The message of the runtime_error that reading `bytes` (footer and every row group) gives.
  std::string error_reading(const std::string& bytes) const {
    const std::string file = path("hostile.parquet");
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
    try {
      ParquetReader(file).read_all();
    } catch (const std::runtime_error& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(file + ": ", 0), 0u) << "the message must name the file";
      return message;
    }
    ADD_FAILURE() << "the hostile file was read without an error";
    return "";
  }

  // The file with its footer re-encoded from `patched`.
  std::string patched_file(const parquet_format::DecodedFileMetaData& patched) const {
    std::string footer;
    parquet_format::append_file_metadata(footer, valid_.metadata(patched));
    return with_footer(valid_.data(), footer);
  }

  testing_support::TempDir temp_{"hostile"};
  ValidFile valid_;
};

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

TEST_F(ParquetReaderHostile, RowCountsThatWrapAroundAreRefused) {
  // Four groups of 2^62 rows add up to 2^64, i.e. to 0 in 64-bit arithmetic: num_rows 0.
  parquet_format::DecodedFileMetaData m = valid_.footer;
  ASSERT_EQ(m.row_groups.size(), 4u);
  for (parquet_format::RowGroupMetaData& g : m.row_groups) {
    g.num_rows = std::int64_t{1} << 62;
    for (auto& c : g.columns) c.num_values = g.num_rows;
  }
  m.num_rows = 0;
  const std::string message = error_reading(patched_file(m));
  // Caught at the second group already: 2^62 + 2^62 is past the largest int64.
  EXPECT_CONTAINS(message, "row group 1: the row counts add up to more than 2^63 - 1");
}

TEST_F(ParquetReaderHostile, ColumnNamesWithControlCharactersAreRefusedUnprinted) {
  // A newline in a name would split the one-line error message (and a CSV header) in two: the
  // name is refused by its position, without being printed (a fuzzer finding, 2026-12-17).
  const auto file_with_names = [&](const std::string& name) {
    TableSchema schema = kSchema;
    schema[1].name = name;
    FileMetaData m = valid_.metadata(valid_.footer);
    m.schema = &schema;
    std::string footer;
    parquet_format::append_file_metadata(footer, m);
    return with_footer(valid_.data(), footer);
  };
  for (const std::string bad : {"q\nw", "q_w\r", "\x01", "q\x7f"}) {
    const std::string message = error_reading(file_with_names(bad));
    EXPECT_CONTAINS(message, "the name of schema column 2 contains the control character 0x");
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.find(bad), std::string::npos) << message;
  }
  EXPECT_CONTAINS(error_reading(file_with_names("")), "schema column 2 has an empty name");
}

TEST_F(ParquetReaderHostile, ChunkOffsetPastTheFooterIsRefusedBeforeAllocating) {
  // The chunk starts inside the footer (or far past the file) and claims gigabytes: the size
  // check must not underflow into accepting it and sizing a buffer from it.
  for (const std::int64_t offset :
       {static_cast<std::int64_t>(valid_.footer_start) + 10, std::int64_t{1} << 40}) {
    for (const std::int64_t size : {std::int64_t{6} << 30, std::int64_t{1} << 62}) {
      parquet_format::DecodedFileMetaData m = valid_.footer;
      m.row_groups[1].columns[2].data_page_offset = offset;
      m.row_groups[1].columns[2].total_compressed_size = size;
      const std::string message = error_reading(patched_file(m));
      EXPECT_CONTAINS(message, "row group 1, column 'status': chunk offset " +
                                   std::to_string(offset) + " lies outside the data");
    }
  }
}

TEST_F(ParquetReaderHostile, ChunkRunningPastTheDataIsRefused) {
  parquet_format::DecodedFileMetaData m = valid_.footer;
  m.row_groups[0].columns[1].total_compressed_size = static_cast<std::int64_t>(valid_.footer_start);
  EXPECT_CONTAINS(error_reading(patched_file(m)), "row group 0, column 'q_w': chunk of ");
}

TEST_F(ParquetReaderHostile, NegativeSizesAndCountsAreRefused) {
  {
    parquet_format::DecodedFileMetaData m = valid_.footer;
    m.row_groups[2].columns[0].total_compressed_size = -1;
    EXPECT_CONTAINS(error_reading(patched_file(m)), "row group 2, column 'sample': chunk of -1");
  }
  {
    parquet_format::DecodedFileMetaData m = valid_.footer;
    m.row_groups[2].columns[1].total_uncompressed_size = -5;
    EXPECT_CONTAINS(error_reading(patched_file(m)), "negative uncompressed size -5");
  }
  {
    parquet_format::DecodedFileMetaData m = valid_.footer;
    m.row_groups[1].num_rows = -100;
    for (auto& c : m.row_groups[1].columns) c.num_values = -100;
    EXPECT_CONTAINS(error_reading(patched_file(m)), "row group 1: negative row count -100");
  }
  {
    parquet_format::DecodedFileMetaData m = valid_.footer;
    m.row_groups[0].columns[0].data_page_offset = -8;
    EXPECT_CONTAINS(error_reading(patched_file(m)), "chunk offset -8 lies outside the data");
  }
}

TEST_F(ParquetReaderHostile, FooterLengthWordIsChecked) {
  const std::string data = valid_.data();
  const std::string footer =
      valid_.bytes.substr(valid_.footer_start, valid_.bytes.size() - 8 - valid_.footer_start);
  EXPECT_CONTAINS(error_reading(with_footer(data, footer, 0)), "footer length is 0");
  EXPECT_CONTAINS(error_reading(with_footer(data, footer, valid_.bytes.size() + 1)),
                  "footer length " + std::to_string(valid_.bytes.size() + 1) + " exceeds the");
  EXPECT_CONTAINS(error_reading(with_footer(data, footer, 0xFFFFFFFFu)),
                  "footer length 4294967295 exceeds the");
  // A truncated footer whose length word matches what is left: the Thrift runs out.
  const std::string half = footer.substr(0, footer.size() / 2);
  const std::string cut = error_reading(with_footer(data, half));
  EXPECT_CONTAINS(cut, ": thrift: ");
  EXPECT_CONTAINS(cut, "(in the footer: " + std::to_string(half.size()) + " bytes at offset " +
                           std::to_string(valid_.footer_start) + ")");
}

TEST_F(ParquetReaderHostile, ThriftBombsInTheFooterFailCleanly) {
  const std::string data = valid_.data();
  // FileMetaData whose schema list claims 2^31 elements (field 2, list of structs, size varint).
  const std::string huge_list = std::string("\x15\x02\x19\xFC\x80\x80\x80\x80\x08", 9) + '\0';
  EXPECT_CONTAINS(error_reading(with_footer(data, huge_list)), "list of 2147483648 elements");
  // A binary field (created_by, id 6) claiming 2^40 bytes.
  const std::string huge_string = std::string("\x68\x80\x80\x80\x80\x80\x20", 7) + '\0';
  EXPECT_CONTAINS(error_reading(with_footer(data, huge_string)), "runs past the end");
  // 100,000 nested structs (an unknown field id 15 holding a struct holding a struct ...).
  const std::string deep_structs = std::string(100000, '\xFC') + std::string(100001, '\0');
  EXPECT_CONTAINS(error_reading(with_footer(data, deep_structs)), "nested too deeply");
  // 100,000 nested lists: an unknown field holding a list of one list of one list ...
  std::string deep_lists(1, '\xF9');
  deep_lists += std::string(100000, '\x19') + std::string(2, '\0');
  EXPECT_CONTAINS(error_reading(with_footer(data, deep_lists)), "nested too deeply");
  // A varint of 10 bytes whose last byte carries bits beyond 64.
  const std::string wide_varint = std::string("\xF6\xFF\xFF\xFF\xFF\xFF\xFF\xFF\xFF\xFF\x7F", 11);
  EXPECT_CONTAINS(error_reading(with_footer(data, wide_varint + '\0')), "does not fit 64 bits");
}

// The 16 bytes of 0xff that used to give a mean of -4.7e228: the page CRC names the place.
TEST_F(ParquetReaderHostile, DamagedPageIsRefusedByItsCrc) {
  const std::int64_t chunk = valid_.footer.row_groups[2].columns[1].data_page_offset;
  const parquet_format::DecodedPageHeader header = parquet_format::decode_page_header(
      std::string_view(valid_.bytes).substr(static_cast<std::size_t>(chunk)));
  ASSERT_TRUE(header.crc.has_value()) << "the writer stores page CRCs";
  const std::size_t body = static_cast<std::size_t>(chunk) + header.header_size;
  // The standard CRC-32 (zlib's; its check value is that of "123456789") of the body as stored.
  ASSERT_EQ(crc32_z(0, reinterpret_cast<const Bytef*>("123456789"), 9), 0xCBF43926u);
  EXPECT_EQ(*header.crc, crc32_z(0, reinterpret_cast<const Bytef*>(valid_.bytes.data() + body),
                                 static_cast<std::size_t>(header.compressed_page_size)));
  std::string damaged = valid_.bytes;
  std::memset(damaged.data() + body + 8, 0xFF, 16);
  const std::string message = error_reading(damaged);
  EXPECT_CONTAINS(message, "row group 2, column 'q_w': page 0 (offset " + std::to_string(chunk) +
                               "): CRC mismatch");
  EXPECT_CONTAINS(message, "the page is damaged");
}

// Page headers that lie about their sizes, re-encoded in place of the first page of a chunk of
// a one-group file (the chunk's sizes adjusted so only the page is wrong).
TEST_F(ParquetReaderHostile, LyingPageHeadersAreRefused) {
  ParquetWriterOptions options;
  options.compression = ParquetCompression::zstd;
  ParquetWriter writer;
  writer.open(path("one.parquet"), kSchema, options);
  writer.append(rows(50));
  writer.close();
  const std::string bytes = file_bytes(path("one.parquet"));
  const std::uint32_t footer_size = load_u32(bytes, bytes.size() - 8);
  const std::size_t footer_start = bytes.size() - 8 - footer_size;
  const parquet_format::DecodedFileMetaData footer = parquet_format::decode_file_metadata(
      std::string_view(bytes).substr(footer_start, footer_size));
  const parquet_format::ColumnChunkMetaData& q = footer.row_groups[0].columns[1];
  const auto offset = static_cast<std::size_t>(q.data_page_offset);
  const parquet_format::DecodedPageHeader original =
      parquet_format::decode_page_header(std::string_view(bytes).substr(offset));
  const std::string body =
      bytes.substr(offset + original.header_size,
                   static_cast<std::size_t>(q.total_compressed_size) - original.header_size);

  const auto with_page = [&](const parquet_format::DataPageHeader& h) {
    std::string page;
    parquet_format::append_page_header(page, h);
    page += body;
    parquet_format::DecodedFileMetaData m = footer;
    const auto growth = static_cast<std::int64_t>(page.size()) - q.total_compressed_size;
    m.row_groups[0].columns[1].total_compressed_size += growth;
    m.row_groups[0].columns[2].data_page_offset += growth;
    std::string data =
        bytes.substr(0, offset) + page +
        bytes.substr(offset + static_cast<std::size_t>(q.total_compressed_size),
                     footer_start - offset - static_cast<std::size_t>(q.total_compressed_size));
    FileMetaData meta;
    meta.schema = &kSchema;
    meta.num_rows = m.num_rows;
    meta.row_groups = m.row_groups;
    meta.key_value_metadata = m.key_value_metadata;
    meta.created_by = m.created_by;
    std::string encoded;
    parquet_format::append_file_metadata(encoded, meta);
    return with_footer(data, encoded);
  };
  const parquet_format::DataPageHeader good{
      .num_values = 50,
      .uncompressed_page_size = 400,
      .compressed_page_size = static_cast<std::int32_t>(body.size()),
      .crc = original.crc};
  {
    // The re-encoding itself is faithful: the same page reads.
    const std::string file = path("good.parquet");
    std::ofstream(file, std::ios::binary) << with_page(good);
    EXPECT_EQ(ParquetReader(file).read_all().values<double>(1), rows(50).values<double>(1));
  }
  const std::string where =
      "row group 0, column 'q_w': page 0 (offset " + std::to_string(offset) + "): ";
  parquet_format::DataPageHeader h = good;
  h.uncompressed_page_size = std::numeric_limits<std::int32_t>::max();  // a zstd bomb's claim
  EXPECT_CONTAINS(error_reading(with_page(h)),
                  where + "uncompressed page of 2147483647 bytes exceeds the reader's limit");
  h = good;
  h.uncompressed_page_size = 1 << 29;  // within the limit, but not 50 doubles
  EXPECT_CONTAINS(error_reading(with_page(h)), where +
                                                   "uncompressed page of 536870912 bytes "
                                                   "cannot hold 50 values");
  h = good;
  h.compressed_page_size = -1;
  EXPECT_CONTAINS(error_reading(with_page(h)), where + "negative page size");
  h = good;
  h.compressed_page_size = 1 << 30;
  EXPECT_CONTAINS(error_reading(with_page(h)), where + "body of 1073741824 bytes runs past");
  h = good;
  h.num_values = 51;
  EXPECT_CONTAINS(error_reading(with_page(h)), where + "51 values, but only 50 rows");
  h = good;
  h.num_values = -1;
  EXPECT_CONTAINS(error_reading(with_page(h)), where + "missing or negative num_values");
  h = good;
  *h.crc ^= 1;
  EXPECT_CONTAINS(error_reading(with_page(h)), where + "CRC mismatch");
}

}  // namespace
}  // namespace gwsweep
