// ParquetReader on data pages v2 (DATA_PAGE_V2 headers: definition levels stored uncompressed
// before the values, is_compressed). DuckDB never writes them (its PARQUET_VERSION v2 keeps v1
// page headers), so these files are built here, byte by byte from parquet.thrift: one OPTIONAL
// DOUBLE column "q" in one page. Without statistics, so nulls must be caught from the levels.

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "parquet/page_compressor.hpp"
#include "parquet/parquet_reader.hpp"
#include "parquet/thrift_compact.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

using parquet_format::Codec;
using thrift::CompactEncoder;
using thrift::CompactType;

// RLE definition levels (bit width 1): runs of (count, level).
std::string rle_levels(const std::vector<std::pair<int, int>>& runs) {
  std::string out;
  for (const auto& [count, level] : runs) {
    thrift::append_varint(out, static_cast<std::uint64_t>(count) << 1);  // a run, not bit-packed
    out += static_cast<char>(level);
  }
  return out;
}

struct V2File {
  std::vector<double> present;  // the non-null values, PLAIN
  std::vector<std::pair<int, int>> level_runs;
  Codec codec = Codec::uncompressed;
  bool is_compressed = true;
  int extra_rows = 0;  // rows the header claims beyond those of the levels
};

std::string build_file(const V2File& f) {
  int rows = 0, nulls = 0;
  for (const auto& [count, level] : f.level_runs) {
    rows += count;
    if (level == 0) nulls += count;
  }
  rows += f.extra_rows;
  const std::string levels = rle_levels(f.level_runs);
  std::string values(f.present.size() * sizeof(double), '\0');
  std::memcpy(values.data(), f.present.data(), values.size());
  PageCompressor compressor(
      f.codec == Codec::zstd && f.is_compressed ? Codec::zstd : Codec::uncompressed, 3);
  const std::string stored_values(compressor.compress(values));

  std::string page;
  CompactEncoder h(page);
  h.begin_struct();
  h.i32_field(1, 3);  // DATA_PAGE_V2
  h.i32_field(2, static_cast<std::int32_t>(levels.size() + values.size()));
  h.i32_field(3, static_cast<std::int32_t>(levels.size() + stored_values.size()));
  h.begin_struct_field(8);
  h.i32_field(1, rows);
  h.i32_field(2, nulls);
  h.i32_field(3, rows);
  h.i32_field(4, 0);  // PLAIN
  h.i32_field(5, static_cast<std::int32_t>(levels.size()));
  h.i32_field(6, 0);
  h.bool_field(7, f.is_compressed);
  h.end_struct();
  h.end_struct();
  page += levels + stored_values;

  std::string file = "PAR1";
  const std::int64_t offset = static_cast<std::int64_t>(file.size());
  file += page;
  std::string footer;
  CompactEncoder m(footer);
  m.begin_struct();
  m.i32_field(1, 2);
  m.begin_list_field(2, CompactType::struct_, 2);
  m.begin_struct();
  m.binary_field(4, "schema");
  m.i32_field(5, 1);
  m.end_struct();
  m.begin_struct();
  m.i32_field(1, 5);  // DOUBLE
  m.i32_field(3, 1);  // OPTIONAL
  m.binary_field(4, "q");
  m.end_struct();
  m.i64_field(3, rows);
  m.begin_list_field(4, CompactType::struct_, 1);
  m.begin_struct();
  m.begin_list_field(1, CompactType::struct_, 1);
  m.begin_struct();
  m.i64_field(2, offset);
  m.begin_struct_field(3);
  m.i32_field(1, 5);
  m.begin_list_field(2, CompactType::i32, 1);
  m.i32_element(0);
  m.begin_list_field(3, CompactType::binary, 1);
  m.binary_element("q");
  m.i32_field(4, static_cast<std::int32_t>(f.codec));
  m.i64_field(5, rows);
  m.i64_field(6, static_cast<std::int64_t>(page.size()));
  m.i64_field(7, static_cast<std::int64_t>(page.size()));
  m.i64_field(9, offset);
  m.end_struct();
  m.end_struct();
  m.i64_field(2, static_cast<std::int64_t>(page.size()));
  m.i64_field(3, rows);
  m.end_struct();
  m.end_struct();
  file += footer;
  const auto size = static_cast<std::uint32_t>(footer.size());
  file.append(reinterpret_cast<const char*>(&size), 4);
  return file + "PAR1";
}

class ParquetReaderPageV2 : public ::testing::Test {
 protected:
  std::string write(const V2File& f) {
    const std::string path = (dir_.path() / "v2.parquet").string();
    std::ofstream(path, std::ios::binary) << build_file(f);
    return path;
  }
  testing_support::TempDir dir_{"page_v2"};
};

TEST_F(ParquetReaderPageV2, ReadsLevelsThenValuesUncompressedAndZstd) {
  const std::vector<double> q = {0.5, -1.25, 3.0, 1e300, -0.0};
  for (const Codec codec : {Codec::uncompressed, Codec::zstd}) {
    for (const bool is_compressed : {true, false}) {
      SCOPED_TRACE(std::to_string(static_cast<int>(codec)) + (is_compressed ? " compressed" : ""));
      ParquetReader reader(write({q, {{5, 1}}, codec, is_compressed}));
      ASSERT_EQ(reader.num_rows(), 5u);
      EXPECT_EQ(reader.read_all().values<double>(0), q);
    }
  }
}

TEST_F(ParquetReaderPageV2, NullsInTheLevelsAreRefusedWithTheCount) {
  // No statistics in this file: the reader counts the nulls from the definition levels.
  const std::string path = write({{0.5, 2.0, 3.0}, {{2, 1}, {2, 0}, {1, 1}}, Codec::zstd, true});
  ParquetReader reader(path);
  try {
    reader.read_all();
    FAIL() << "nulls accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              path +
                  ": row group 0, column 'q': column 'q' has 2 nulls: gwsweep needs complete "
                  "columns; filter them out, e.g. WHERE q IS NOT NULL (in this row group)");
  }
}

TEST_F(ParquetReaderPageV2, LevelsLongerThanThePageAreRefused) {
  // Levels of 4 values in a page of 5: the RLE data ends before the page's count.
  const std::string path = write({{0.5, 2.0, 3.0, 4.0}, {{4, 1}}, Codec::uncompressed, true, 1});
  try {
    ParquetReader(path).read_all();
    FAIL() << "short levels accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("page 0 (offset 4): RLE data ends 1 values before"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ParquetReaderPageV2, PagesOfMoreThan2To24ValuesAreRefusedBeforeDecoding) {
  // One run of levels could stand for 2^31 values; the page's count is refused first.
  const std::string path = write({{0.5}, {{1, 1}}, Codec::uncompressed, true, 1 << 24});
  try {
    ParquetReader(path).read_all();
    FAIL() << "a page of 2^24 + 1 values accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "page 0 (offset 4): 16777217 values exceed the reader's limit of 16777216"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gwsweep
