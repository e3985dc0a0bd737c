// ParquetReader against ParquetWriter: every value bit for bit (signed zeros included), the
// schema with units and descriptions, metadata and statistics bytes (including the infinite
// bounds DuckDB does not show). Also: damaged files fail with std::runtime_error, never a crash,
// and a foreign file (DuckDB's own, with OPTIONAL columns) is refused clearly.

#include "parquet/parquet_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>

#include "tests/support/duckdb_reader.hpp"
#include "parquet/parquet_metadata_decoder.hpp"
#include "parquet/parquet_writer.hpp"

#include "tests/support/file_bytes.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

class ParquetReaderTest : public ::testing::Test {
 protected:
  std::string file(const std::string& name) const { return temp_.file(name).string(); }

  testing_support::TempDir temp_{"reader"};
  const fs::path dir_ = temp_.path();
};

TableSchema schema() {
  return {bool_column("force_closure", "resists every disturbance"),
          int32_column("contacts", "", "contact count"), int64_column("sample", "", "sample index"),
          double_column("q_w", "N", "task quality"), string_column("object", "object name")};
}

RowBatch rows(std::size_t n, std::uint64_t seed) {
  RowBatch batch = RowBatch::for_schema(schema());
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const std::vector<double> special = {kInf, -kInf, 0.0, -0.0,
                                       std::numeric_limits<double>::denorm_min()};
  const std::vector<std::string> names = {"", "box", "h\xC3\xA9llo", "\xF0\x9F\xA6\x86"};
  for (std::size_t r = 0; r < n; ++r) {
    batch.values<bool>(0).push_back(random() % 2 == 0);
    batch.values<std::int32_t>(1).push_back(static_cast<std::int32_t>(random()));
    batch.values<std::int64_t>(2).push_back(static_cast<std::int64_t>(random()));
    batch.values<double>(3).push_back(r % 13 < special.size() ? special[r % 13] : uniform(random));
    batch.values<std::string>(4).push_back(names[r % names.size()] + std::to_string(r % 7));
  }
  return batch;
}

std::string write(const std::string& path, const RowBatch& batch, ParquetWriterOptions options,
                  std::vector<KeyValue> metadata = {}) {
  ParquetWriter writer;
  writer.open(path, schema(), options, std::move(metadata));
  writer.append(batch);
  writer.close();
  return path;
}

using testing_support::file_bytes;

void expect_same_columns(const RowBatch& expected, const RowBatch& actual) {
  ASSERT_EQ(actual.columns.size(), expected.columns.size());
  EXPECT_EQ(actual.values<bool>(0), expected.values<bool>(0));
  EXPECT_EQ(actual.values<std::int32_t>(1), expected.values<std::int32_t>(1));
  EXPECT_EQ(actual.values<std::int64_t>(2), expected.values<std::int64_t>(2));
  EXPECT_EQ(actual.values<std::string>(4), expected.values<std::string>(4));
  // Doubles bit for bit, so -0.0 and +0.0 differ.
  const auto& a = actual.values<double>(3);
  const auto& e = expected.values<double>(3);
  ASSERT_EQ(a.size(), e.size());
  EXPECT_EQ(std::memcmp(a.data(), e.data(), a.size() * sizeof(double)), 0);
}

std::string plain_double(double x) {
  std::string out(8, '\0');
  std::memcpy(out.data(), &x, 8);
  return out;
}

TEST_F(ParquetReaderTest, ReadsBackWhatTheWriterWrote) {
  for (const ParquetCompression compression :
       {ParquetCompression::zstd, ParquetCompression::uncompressed}) {
    SCOPED_TRACE(compression == ParquetCompression::zstd ? "zstd" : "uncompressed");
    const RowBatch expected = rows(2500, 7);
    ParquetWriterOptions options;
    options.row_group_rows = 1000;
    options.compression = compression;
    options.page_bytes = 2048;
    ParquetReader reader(write(file("a.parquet"), expected, options, {{"study", "s1"}}));

    // Schema, metadata and row groups.
    const TableSchema written = schema();
    ASSERT_EQ(reader.schema().size(), written.size());
    for (std::size_t c = 0; c < written.size(); ++c) {
      EXPECT_EQ(reader.schema()[c].name, written[c].name);
      EXPECT_EQ(reader.schema()[c].type, written[c].type);
      EXPECT_EQ(reader.schema()[c].logical, written[c].logical);
      EXPECT_EQ(reader.schema()[c].unit, written[c].unit);
      EXPECT_EQ(reader.schema()[c].description, written[c].description);
    }
    std::vector<KeyValue> metadata = schema_key_value_metadata(written);
    metadata.push_back({"study", "s1"});
    EXPECT_EQ(reader.key_value_metadata(), metadata);
    EXPECT_EQ(reader.created_by(), parquet_created_by());
    EXPECT_EQ(reader.num_rows(), 2500u);
    ASSERT_EQ(reader.num_row_groups(), 3u);
    EXPECT_EQ(reader.row_group(2).num_rows, 500);

    // Every row group has +-inf (row r % 13 == 0, 1): the stored bounds are infinite, which
    // DuckDB reports as NULL. nan_count is 0 for the DOUBLE column only.
    const parquet_format::Statistics& q = reader.row_group(0).columns[3].statistics;
    EXPECT_EQ(q.min_value, plain_double(-kInf));
    EXPECT_EQ(q.max_value, plain_double(kInf));
    EXPECT_EQ(q.nan_count, 0);
    EXPECT_EQ(q.null_count, 0);
    EXPECT_FALSE(reader.row_group(0).columns[2].statistics.nan_count.has_value());

    // Values, one row group at a time into a reused batch, and all at once.
    RowBatch group;
    for (std::size_t g = 0; g < reader.num_row_groups(); ++g) {
      reader.read_row_group(g, group);
      const std::size_t begin = g * 1000;
      EXPECT_EQ(group.num_rows(), std::min<std::size_t>(1000, 2500 - begin));
      EXPECT_EQ(group.values<std::string>(4).front(), expected.values<std::string>(4)[begin]);
    }
    expect_same_columns(expected, reader.read_all());
  }
}

TEST_F(ParquetReaderTest, ZeroRows) {
  ParquetReader reader(write(file("empty.parquet"), RowBatch::for_schema(schema()), {}));
  EXPECT_EQ(reader.num_rows(), 0u);
  EXPECT_EQ(reader.num_row_groups(), 0u);
  EXPECT_EQ(reader.schema().size(), schema().size());
  EXPECT_EQ(reader.read_all().num_rows(), 0u);
  RowBatch batch;
  EXPECT_THROW(reader.read_row_group(0, batch), std::out_of_range);
}

TEST_F(ParquetReaderTest, RefusesWhatIsNotParquet) {
  std::ofstream(file("text.parquet")) << "this is not a parquet file at all";
  EXPECT_THROW(ParquetReader(file("text.parquet")), std::runtime_error);
  EXPECT_THROW(ParquetReader(file("missing.parquet")), std::runtime_error);
}

// Every truncation of a valid file fails cleanly: the tail magic or the footer is gone.
TEST_F(ParquetReaderTest, TruncatedFilesFailCleanly) {
  const std::string whole = file_bytes(write(file("t.parquet"), rows(40, 3), {}));
  for (std::size_t size = 0; size < whole.size(); ++size) {
    std::ofstream(file("cut.parquet"), std::ios::binary) << whole.substr(0, size);
    EXPECT_THROW(ParquetReader(file("cut.parquet")).read_all(), std::runtime_error) << size;
  }
}

// Damage to any single byte gives either a clean std::runtime_error or (where the byte does not
// matter, e.g. a statistics bound or a level encoding the reader skips) a file that still reads;
// never a crash or another kind of exception. Damage to a page body is always refused: the
// page's CRC no longer matches.
TEST_F(ParquetReaderTest, DamagedBytesFailCleanly) {
  for (const ParquetCompression compression :
       {ParquetCompression::zstd, ParquetCompression::uncompressed}) {
    ParquetWriterOptions options;
    options.compression = compression;
    options.row_group_rows = 16;
    const std::string path = write(file("d.parquet"), rows(24, 5), options);
    const std::string whole = file_bytes(path);
    // Where the page bodies lie.
    std::vector<bool> in_body(whole.size(), false);
    {
      ParquetReader reader(path);
      for (std::size_t g = 0; g < reader.num_row_groups(); ++g) {
        for (const auto& chunk : reader.row_group(g).columns) {
          auto pos = static_cast<std::size_t>(chunk.data_page_offset);
          const std::size_t end = pos + static_cast<std::size_t>(chunk.total_compressed_size);
          while (pos < end) {
            const parquet_format::DecodedPageHeader h =
                parquet_format::decode_page_header(std::string_view(whole).substr(pos));
            pos += h.header_size;
            for (std::int32_t b = 0; b < h.compressed_page_size; ++b) in_body[pos++] = true;
          }
        }
      }
    }
    std::size_t refused = 0, bodies = 0;
    for (std::size_t i = 0; i < whole.size(); ++i) {
      std::string damaged = whole;
      damaged[i] = static_cast<char>(~damaged[i]);
      std::ofstream(file("bad.parquet"), std::ios::binary) << damaged;
      bool was_refused = false;
      try {
        ParquetReader(file("bad.parquet")).read_all();
      } catch (const std::runtime_error&) {
        was_refused = true;
      }
      refused += was_refused;
      if (in_body[i]) {
        ++bodies;
        EXPECT_TRUE(was_refused) << "damage at byte " << i << " (a page body) was not noticed";
      }
    }
    EXPECT_GT(bodies, 0u);
    EXPECT_GT(refused, whole.size() / 2);
  }
}

// A DuckDB file with a column type gwsweep does not use (a list): refused, and the message says
// why. (What DuckDB writes for gwsweep's types is read: parquet_reader_foreign_test.cpp.)
TEST_F(ParquetReaderTest, RefusesForeignFilesClearly) {
  GWSWEEP_REQUIRE_DUCKDB();
  const std::string ours = write(file("ours.parquet"), rows(10, 1), {});
  const std::string theirs = file("duckdb.parquet");
  test::read_with_duckdb(ours, "copy (select *, [1, 2] as pair from t) to '" + theirs +
                                   "' (format parquet, compression zstd)");
  try {
    ParquetReader reader(theirs);
    FAIL() << "a DuckDB file with a list column was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nested"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gwsweep
