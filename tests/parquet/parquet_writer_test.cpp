// ParquetWriter checked against DuckDB, an independent reader: files with every column type,
// several row groups and pages, +-inf, signed zeros and unicode strings, with and without ZSTD,
// and zero rows, are read back and compared value by value, together with the schema, the
// column-chunk statistics, offsets and the key-value metadata. Also: atomic output (no file
// under the final name until close(), nothing left by an abandoned writer), checkpoints, and the
// rejection of NaN and other bad input.

#include "parquet/parquet_writer.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "tests/support/duckdb_reader.hpp"

#include "tests/support/file_bytes.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;
using test::JsonValue;
using test::read_with_duckdb;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A scratch directory per test, removed afterwards.
using ScratchDir = testing_support::TempDir;
using testing_support::file_bytes;

// One column of every supported type, with units and descriptions to travel as metadata.
TableSchema all_types_schema() {
  return {
      bool_column("force_closure", "whether the grasp resists every disturbance"),
      int32_column("contact_count", "", "contacts in the grasp"),
      int64_column("sample_id", "", "index of the Monte Carlo sample"),
      double_column("q_w", "N", "task-oriented quality; +inf when unbounded"),
      string_column("object", "object name (UTF-8)"),
  };
}

const std::vector<std::string>& sample_strings() {
  static const std::vector<std::string> strings = {
      "",
      "box",
      "h\xC3\xA9llo w\xC3\xB6rld",             // héllo wörld
      "\xE6\x97\xA5\xE6\x9C\xAC\xE8\xAA\x9E",  // 日本語
      "duck \xF0\x9F\xA6\x86",                 // 🦆 (4-byte UTF-8)
      "quote\" backslash\\ tab\t newline\n",
      "zzz",
  };
  return strings;
}

// `rows` deterministic rows (fixed seed). The awkward doubles sit where each row group of 3,000
// gets a different mix: both zeros and the subnormal everywhere, +inf only in rows 3000..5999,
// -inf only in rows 6000..8999, the finite extremes only in rows 9000 and up.
RowBatch make_rows(std::size_t rows, std::uint64_t seed) {
  const TableSchema schema = all_types_schema();
  RowBatch batch = RowBatch::for_schema(schema);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> uniform(-100.0, 100.0);
  const auto q_w = [&](std::size_t r) {
    if (r % 101 == 3) return 0.0;
    if (r % 101 == 4) return -0.0;
    if (r % 101 == 5) return std::numeric_limits<double>::denorm_min();
    if (r % 997 == 6 && r >= 3000 && r < 6000) return kInf;
    if (r % 997 == 7 && r >= 6000 && r < 9000) return -kInf;
    if (r == 9001) return std::numeric_limits<double>::max();
    if (r == 9002) return std::numeric_limits<double>::lowest();
    return uniform(random);
  };
  for (std::size_t r = 0; r < rows; ++r) {
    batch.values<bool>(0).push_back(random() % 3 == 0);
    batch.values<std::int32_t>(1).push_back(static_cast<std::int32_t>(random() % 2001) - 1000);
    batch.values<std::int64_t>(2).push_back(static_cast<std::int64_t>(random() >> 1) *
                                            (r % 2 == 0 ? 1 : -1));
    batch.values<double>(3).push_back(q_w(r));
    batch.values<std::string>(4).push_back(sample_strings()[r % sample_strings().size()] +
                                           (r % 5 == 0 ? "" : std::to_string(r)));
  }
  return batch;
}

// Rows [begin, end) of `batch`.
RowBatch slice(const RowBatch& batch, std::size_t begin, std::size_t end) {
  RowBatch out;
  for (const ColumnValues& column : batch.columns) {
    out.columns.push_back(std::visit(
        [&](const auto& v) -> ColumnValues {
          return std::decay_t<decltype(v)>(v.begin() + static_cast<std::ptrdiff_t>(begin),
                                           v.begin() + static_cast<std::ptrdiff_t>(end));
        },
        column));
  }
  return out;
}

// Chunk statistics as DuckDB prints them (parquet_metadata's stats_min_value / max_value), for
// rows [begin, end) of one column, computed independently of the writer.
struct ExpectedStats {
  std::string min_text, max_text;  // for booleans, integers and strings
  double min_double = 0, max_double = 0;
};

ExpectedStats expected_stats(const ColumnValues& values, std::size_t begin, std::size_t end) {
  ExpectedStats s;
  if (const auto* v = std::get_if<std::vector<bool>>(&values)) {
    bool any_false = false, any_true = false;
    for (std::size_t i = begin; i < end; ++i) ((*v)[i] ? any_true : any_false) = true;
    s.min_text = any_false ? "false" : "true";
    s.max_text = any_true ? "true" : "false";
  } else if (const auto* v32 = std::get_if<std::vector<std::int32_t>>(&values)) {
    const auto [lo, hi] = std::minmax_element(v32->begin() + begin, v32->begin() + end);
    s.min_text = std::to_string(*lo);
    s.max_text = std::to_string(*hi);
  } else if (const auto* v64 = std::get_if<std::vector<std::int64_t>>(&values)) {
    const auto [lo, hi] = std::minmax_element(v64->begin() + begin, v64->begin() + end);
    s.min_text = std::to_string(*lo);
    s.max_text = std::to_string(*hi);
  } else if (const auto* vd = std::get_if<std::vector<double>>(&values)) {
    const auto [lo, hi] = std::minmax_element(vd->begin() + begin, vd->begin() + end);
    // The spec's rule: a zero minimum is stored as -0.0, a zero maximum as +0.0.
    s.min_double = *lo == 0 ? -0.0 : *lo;
    s.max_double = *hi == 0 ? +0.0 : *hi;
  } else {
    const auto& vs = std::get<std::vector<std::string>>(values);
    // std::string compares bytes as unsigned char: the BYTE_ARRAY order.
    const auto [lo, hi] = std::minmax_element(vs.begin() + begin, vs.begin() + end);
    s.min_text = *lo;
    s.max_text = *hi;
  }
  return s;
}

// Bit-exact double comparison, so -0.0 != +0.0.
::testing::AssertionResult same_double(double expected, double actual) {
  if (std::signbit(expected) == std::signbit(actual) &&
      (expected == actual || (std::isnan(expected) && std::isnan(actual)))) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "expected " << expected << " (signbit "
                                       << std::signbit(expected) << "), got " << actual;
}

// A double statistic as DuckDB reports it. DuckDB shows (and uses) only finite floating-point
// bounds: an infinite min or max comes back as NULL (DuckDB's parquet_statistics.cpp,
// ConvertValueInternal), so those are checked by the filter counts instead.
void expect_double_stat(double expected, const JsonValue& reported) {
  if (std::isinf(expected)) {
    EXPECT_TRUE(reported.is_null()) << reported.text;
  } else {
    EXPECT_TRUE(same_double(expected, reported.as_double())) << "DuckDB says " << reported.text;
  }
}

const char* duckdb_type(PhysicalType type) {
  switch (type) {
    case PhysicalType::boolean:
      return "BOOLEAN";
    case PhysicalType::int32:
      return "INTEGER";
    case PhysicalType::int64:
      return "BIGINT";
    case PhysicalType::float64:
      return "DOUBLE";
    case PhysicalType::byte_array:
      return "VARCHAR";
  }
  return "?";
}

// Every value of `read` (DuckDB's rows, in file order) equals `expected`. JSON cannot carry the
// sign of a zero, so zeros' signs are checked by the caller with a query.
void expect_rows_equal(const RowBatch& expected, const JsonValue& rows) {
  ASSERT_EQ(rows.size(), expected.num_rows());
  const auto& b = expected.values<bool>(0);
  const auto& i32 = expected.values<std::int32_t>(1);
  const auto& i64 = expected.values<std::int64_t>(2);
  const auto& d = expected.values<double>(3);
  const auto& s = expected.values<std::string>(4);
  for (std::size_t r = 0; r < expected.num_rows(); ++r) {
    const JsonValue& row = rows[r];
    ASSERT_EQ(row[0].boolean, static_cast<bool>(b[r])) << "row " << r;
    ASSERT_EQ(row[1].as_int64(), i32[r]) << "row " << r;
    ASSERT_EQ(row[2].as_int64(), i64[r]) << "row " << r;
    ASSERT_EQ(row[3].as_double(), d[r]) << "row " << r << " text " << row[3].text;
    ASSERT_EQ(row[4].as_string(), s[r]) << "row " << r;
  }
}

// Schema, row groups, statistics, offsets and metadata of `read` against what was written.
void expect_file_matches(const JsonValue& read, const TableSchema& schema, const RowBatch& expected,
                         std::size_t row_group_rows, const std::string& codec,
                         const std::vector<KeyValue>& user_metadata) {
  // Schema as DuckDB sees it, and as stored: REQUIRED leaves, UTF8 strings.
  ASSERT_EQ(read["describe"].size(), schema.size());
  for (std::size_t c = 0; c < schema.size(); ++c) {
    EXPECT_EQ(read["describe"][c]["column_name"].as_string(), schema[c].name);
    EXPECT_EQ(read["describe"][c]["column_type"].as_string(), duckdb_type(schema[c].type));
    const JsonValue& element = read["schema"][c + 1];
    EXPECT_EQ(element["name"].as_string(), schema[c].name);
    EXPECT_EQ(element["type"].as_string(), physical_type_name(schema[c].type));
    EXPECT_EQ(element["repetition_type"].as_string(), "REQUIRED");
    if (schema[c].logical == LogicalType::string) {
      EXPECT_EQ(element["converted_type"].as_string(), "UTF8");
      EXPECT_EQ(element["logical_type"].as_string(), "StringType()");
    } else {
      EXPECT_TRUE(element["converted_type"].is_null());
    }
  }
  EXPECT_EQ(read["schema"][0]["num_children"].as_int64(), static_cast<std::int64_t>(schema.size()));

  const std::size_t rows = expected.num_rows();
  const std::size_t groups = (rows + row_group_rows - 1) / row_group_rows;
  EXPECT_EQ(read["row_count"].as_int64(), static_cast<std::int64_t>(rows));
  const JsonValue& file = read["file_metadata"];
  EXPECT_EQ(file["created_by"].as_string(), parquet_created_by());
  EXPECT_EQ(file["num_rows"].as_int64(), static_cast<std::int64_t>(rows));
  EXPECT_EQ(file["num_row_groups"].as_int64(), static_cast<std::int64_t>(groups));
  EXPECT_EQ(file["format_version"].as_int64(), 1);

  // One metadata row per column chunk, ordered by row group then column.
  const JsonValue& chunks = read["metadata"];
  ASSERT_EQ(chunks.size(), groups * schema.size());
  std::int64_t expected_offset = 4;  // chunks follow "PAR1" back to back
  for (std::size_t g = 0; g < groups; ++g) {
    const std::size_t begin = g * row_group_rows;
    const std::size_t end = std::min(rows, begin + row_group_rows);
    std::int64_t group_bytes = 0;
    std::int64_t group_compressed_bytes = 0;
    for (std::size_t c = 0; c < schema.size(); ++c) {
      const JsonValue& chunk = chunks[g * schema.size() + c];
      SCOPED_TRACE("row group " + std::to_string(g) + ", column " + schema[c].name);
      EXPECT_EQ(chunk["row_group_id"].as_int64(), static_cast<std::int64_t>(g));
      EXPECT_EQ(chunk["row_group_num_rows"].as_int64(), static_cast<std::int64_t>(end - begin));
      EXPECT_EQ(chunk["path_in_schema"].as_string(), schema[c].name);
      EXPECT_EQ(chunk["type"].as_string(), physical_type_name(schema[c].type));
      EXPECT_EQ(chunk["num_values"].as_int64(), static_cast<std::int64_t>(end - begin));
      EXPECT_EQ(chunk["compression"].as_string(), codec);
      EXPECT_EQ(chunk["encodings"].as_string(), "PLAIN");
      EXPECT_TRUE(chunk["dictionary_page_offset"].is_null());
      EXPECT_EQ(chunk["data_page_offset"].as_int64(), expected_offset);
      const std::int64_t compressed = chunk["total_compressed_size"].as_int64();
      const std::int64_t uncompressed = chunk["total_uncompressed_size"].as_int64();
      if (codec == "UNCOMPRESSED") {
        EXPECT_EQ(compressed, uncompressed);
      }
      expected_offset += compressed;
      group_bytes += uncompressed;
      group_compressed_bytes += compressed;

      EXPECT_EQ(chunk["stats_null_count"].as_int64(), 0);
      EXPECT_TRUE(chunk["min_is_exact"].boolean);
      EXPECT_TRUE(chunk["max_is_exact"].boolean);
      const ExpectedStats stats = expected_stats(expected.columns[c], begin, end);
      if (schema[c].type == PhysicalType::float64) {
        expect_double_stat(stats.min_double, chunk["stats_min_value"]);
        expect_double_stat(stats.max_double, chunk["stats_max_value"]);
      } else {
        EXPECT_EQ(chunk["stats_min_value"].as_string(), stats.min_text);
        EXPECT_EQ(chunk["stats_max_value"].as_string(), stats.max_text);
      }
    }
    EXPECT_EQ(chunks[g * schema.size()]["row_group_bytes"].as_int64(), group_bytes);
    EXPECT_EQ(chunks[g * schema.size()]["row_group_compressed_bytes"].as_int64(),
              group_compressed_bytes);
  }
  // The footer starts where the last chunk ends: size = chunks + footer + length + "PAR1".
  EXPECT_EQ(file["file_size_bytes"].as_int64(),
            expected_offset + file["footer_size"].as_int64() + 8);

  // Key-value metadata: the schema's units and descriptions, then the caller's entries.
  std::vector<KeyValue> expected_metadata = schema_key_value_metadata(schema);
  expected_metadata.insert(expected_metadata.end(), user_metadata.begin(), user_metadata.end());
  const JsonValue& kv = read["kv_metadata"];
  ASSERT_EQ(kv.size(), expected_metadata.size());
  for (std::size_t i = 0; i < kv.size(); ++i) {
    EXPECT_EQ(kv[i]["key"].as_string(), expected_metadata[i].key);
    EXPECT_EQ(kv[i]["value"].as_string(), expected_metadata[i].value);
  }
}

// Asserts the DuckDB reader is installed: a missing install is a failure, never a skip.
#define ASSERT_DUCKDB_READER() GWSWEEP_REQUIRE_DUCKDB()

struct CompressionCase {
  ParquetCompression compression;
  const char* duckdb_name;
};

void PrintTo(const CompressionCase& c, std::ostream* os) { *os << c.duckdb_name; }

class ParquetRoundTrip : public ::testing::TestWithParam<CompressionCase> {};

// 10,000 rows in row groups of 3,000 (so 3,000 x 3 + 1,000), appended in uneven batches that
// straddle row-group boundaries, with small pages so chunks span several pages.
TEST_P(ParquetRoundTrip, EveryTypeSeveralRowGroupsAndPages) {
  ASSERT_DUCKDB_READER();
  ScratchDir dir;
  const fs::path path = dir.file("results.parquet");
  const TableSchema schema = all_types_schema();
  const RowBatch rows = make_rows(10000, 20240611);
  const std::vector<KeyValue> metadata = {
      {"study", "round trip"}, {"seed", "20240611"}, {"note", "unicode \xE2\x9C\x93"}};
  ParquetWriterOptions options;
  options.row_group_rows = 3000;
  options.compression = GetParam().compression;
  options.page_bytes = 4096;
  ParquetWriter writer;
  writer.open(path.string(), schema, options, metadata);
  // Batches of 1, 10, 37, 118, ... rows.
  for (std::size_t begin = 0, step = 1; begin < rows.num_rows(); step = step * 3 + 7) {
    const std::size_t end = std::min(rows.num_rows(), begin + step);
    writer.append(slice(rows, begin, end));
    begin = end;
  }
  EXPECT_EQ(writer.num_rows(), 10000u);
  writer.close();
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(PartialFile::partial_path_for(path.string())));

  const JsonValue read = read_with_duckdb(path);
  expect_rows_equal(rows, read["rows"]);
  expect_file_matches(read, schema, rows, options.row_group_rows, GetParam().duckdb_name, metadata);

  // Zero signs (lost in JSON) and filters that DuckDB answers with the help of the chunk
  // statistics: a wrong min/max would make it skip row groups and miscount.
  const auto& q = rows.values<double>(3);
  const auto& ids = rows.values<std::int64_t>(2);
  const auto& names = rows.values<std::string>(4);
  const auto count = [](auto begin, auto end, auto predicate) {
    return static_cast<std::int64_t>(std::count_if(begin, end, predicate));
  };
  const JsonValue counts = read_with_duckdb(
      path,
      "select count(*) filter (where q_w = 0 and signbit(q_w)),"
      " count(*) filter (where q_w = 'inf'::double), count(*) filter (where q_w > 50),"
      " count(*) filter (where sample_id < -4611686018427387904),"
      " count(*) filter (where object >= 'zzz'), count(*) filter (where force_closure)"
      " from t")["rows"][0];
  EXPECT_EQ(counts[0].as_int64(),
            count(q.begin(), q.end(), [](double x) { return x == 0 && std::signbit(x); }));
  EXPECT_EQ(counts[1].as_int64(), count(q.begin(), q.end(), [](double x) { return x == kInf; }));
  EXPECT_EQ(counts[2].as_int64(), count(q.begin(), q.end(), [](double x) { return x > 50; }));
  EXPECT_EQ(counts[3].as_int64(), count(ids.begin(), ids.end(),
                                        [](std::int64_t x) { return x < -4611686018427387904LL; }));
  EXPECT_EQ(counts[4].as_int64(),
            count(names.begin(), names.end(), [](const std::string& x) { return x >= "zzz"; }));
  const auto& closure = rows.values<bool>(0);
  EXPECT_EQ(counts[5].as_int64(), count(closure.begin(), closure.end(), [](bool x) { return x; }));
}

// A file without rows still carries its schema and metadata, and has no row groups.
TEST_P(ParquetRoundTrip, ZeroRows) {
  ASSERT_DUCKDB_READER();
  ScratchDir dir;
  const fs::path path = dir.file("empty.parquet");
  const TableSchema schema = all_types_schema();
  ParquetWriterOptions options;
  options.compression = GetParam().compression;
  ParquetWriter writer;
  writer.open(path.string(), schema, options, {{"study", "empty"}});
  writer.append(RowBatch::for_schema(schema));  // an empty batch is a no-op
  writer.checkpoint();                          // and so is a checkpoint with nothing buffered
  writer.close();
  EXPECT_EQ(writer.num_row_groups(), 0u);

  const JsonValue read = read_with_duckdb(path);
  EXPECT_EQ(read["rows"].size(), 0u);
  expect_file_matches(read, schema, RowBatch::for_schema(schema), options.row_group_rows,
                      GetParam().duckdb_name, {{"study", "empty"}});
}

INSTANTIATE_TEST_SUITE_P(Compression, ParquetRoundTrip,
                         ::testing::Values(CompressionCase{ParquetCompression::zstd, "ZSTD"},
                                           CompressionCase{ParquetCompression::uncompressed,
                                                           "UNCOMPRESSED"}),
                         [](const auto& info) { return std::string(info.param.duckdb_name); });

// Long strings fill pages by bytes, not by count: a value larger than the page gets its own.
TEST(ParquetWriter, StringsLargerThanAPage) {
  ASSERT_DUCKDB_READER();
  ScratchDir dir;
  const fs::path path = dir.file("long.parquet");
  const TableSchema schema = {string_column("text", ""), int32_column("n", "", "")};
  RowBatch batch = RowBatch::for_schema(schema);
  for (int i = 0; i < 50; ++i) {
    const char letter = static_cast<char>('a' + i % 26);
    batch.values<std::string>(0).push_back(std::string(static_cast<std::size_t>(i) * 300, letter));
    batch.values<std::int32_t>(1).push_back(i);
  }
  ParquetWriterOptions options;
  options.page_bytes = 1024;
  ParquetWriter writer;
  writer.open(path.string(), schema, options);
  writer.append(batch);
  writer.close();
  const JsonValue rows = read_with_duckdb(path, "select length(text), text[1:1], n from t")["rows"];
  ASSERT_EQ(rows.size(), 50u);
  for (int i = 0; i < 50; ++i) {
    EXPECT_EQ(rows[i][0].as_int64(), i * 300);
    const char letter = static_cast<char>('a' + i % 26);
    EXPECT_EQ(rows[i][1].as_string(), i == 0 ? "" : std::string(1, letter));
    EXPECT_EQ(rows[i][2].as_int64(), i);
  }
}

// The spec's rule for floating-point statistics under TYPE_ORDER: a zero minimum is stored as
// -0.0 and a zero maximum as +0.0, whichever zeros the chunk holds.
TEST(ParquetWriter, ZeroBoundsFollowTheSignedZeroRule) {
  ASSERT_DUCKDB_READER();
  ScratchDir dir;
  const fs::path path = dir.file("zeros.parquet");
  const TableSchema schema = {double_column("x", "", "")};
  // One row group each: {+0, 1} -> min -0; {-1, -0} -> max +0; {+0, -0} -> min -0, max +0.
  const std::vector<std::vector<double>> groups = {{0.0, 1.0}, {-1.0, -0.0}, {0.0, -0.0}};
  ParquetWriter writer;
  writer.open(path.string(), schema);
  for (const auto& values : groups) {
    RowBatch batch = RowBatch::for_schema(schema);
    batch.values<double>(0) = values;
    writer.append(batch);
    writer.checkpoint();  // ends the row group
  }
  writer.close();
  const JsonValue chunks = read_with_duckdb(path)["metadata"];
  ASSERT_EQ(chunks.size(), 3u);
  EXPECT_TRUE(same_double(-0.0, chunks[0]["stats_min_value"].as_double()));
  EXPECT_TRUE(same_double(1.0, chunks[0]["stats_max_value"].as_double()));
  EXPECT_TRUE(same_double(-1.0, chunks[1]["stats_min_value"].as_double()));
  EXPECT_TRUE(same_double(+0.0, chunks[1]["stats_max_value"].as_double()));
  EXPECT_TRUE(same_double(-0.0, chunks[2]["stats_min_value"].as_double()));
  EXPECT_TRUE(same_double(+0.0, chunks[2]["stats_max_value"].as_double()));
}

// NaN is refused with the column and row named; nothing of the bad batch is written, and the
// writer carries on.
TEST(ParquetWriter, RejectsNaNNamingTheColumn) {
  ASSERT_DUCKDB_READER();
  ScratchDir dir;
  const fs::path path = dir.file("nan.parquet");
  const TableSchema schema = all_types_schema();
  ParquetWriter writer;
  writer.open(path.string(), schema);
  const RowBatch good = make_rows(10, 1);
  writer.append(good);
  RowBatch bad = make_rows(10, 2);
  bad.values<double>(3)[5] = std::numeric_limits<double>::quiet_NaN();
  try {
    writer.append(bad);
    FAIL() << "NaN was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'q_w'"), std::string::npos) << message;
    EXPECT_NE(message.find("row 15"), std::string::npos) << message;  // 10 rows came before
    EXPECT_NE(message.find("NaN"), std::string::npos) << message;
  }
  EXPECT_EQ(writer.num_rows(), 10u);
  writer.close();
  const JsonValue read = read_with_duckdb(path);
  expect_rows_equal(good, read["rows"]);
}

TEST(ParquetWriter, RejectsMalformedBatches) {
  ScratchDir dir;
  const TableSchema schema = all_types_schema();
  ParquetWriter writer;
  writer.open(dir.file("bad.parquet").string(), schema);

  RowBatch wrong_type = make_rows(3, 1);
  wrong_type.columns[1] = std::vector<std::int64_t>{1, 2, 3};
  EXPECT_THROW(writer.append(wrong_type), std::invalid_argument);

  RowBatch short_column = make_rows(3, 1);
  short_column.values<std::string>(4).pop_back();
  EXPECT_THROW(writer.append(short_column), std::invalid_argument);

  RowBatch missing_column = make_rows(3, 1);
  missing_column.columns.pop_back();
  EXPECT_THROW(writer.append(missing_column), std::invalid_argument);

  RowBatch bad_utf8 = make_rows(3, 1);
  bad_utf8.values<std::string>(4)[2] = "caf\xC3";  // truncated two-byte sequence
  try {
    writer.append(bad_utf8);
    ADD_FAILURE() << "invalid UTF-8 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'object'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(writer.num_rows(), 0u);
}

TEST(ParquetWriter, RejectsBadSchemaOptionsAndMetadata) {
  ScratchDir dir;
  const std::string path = dir.file("x.parquet").string();
  ParquetWriter writer;
  EXPECT_THROW(writer.open(path, {}), std::invalid_argument);
  EXPECT_THROW(writer.open(path, {double_column("a", "", ""), double_column("a", "", "")}),
               std::invalid_argument);
  ParquetWriterOptions zero_rows;
  zero_rows.row_group_rows = 0;
  EXPECT_THROW(writer.open(path, all_types_schema(), zero_rows), std::invalid_argument);
  ParquetWriterOptions tiny_pages;
  tiny_pages.page_bytes = 10;
  EXPECT_THROW(writer.open(path, all_types_schema(), tiny_pages), std::invalid_argument);
  EXPECT_THROW(writer.open(path, all_types_schema(), {},
                           {{unit_metadata_key("q_w"), "kN"}}),  // clashes with the schema's
               std::invalid_argument);
  EXPECT_FALSE(writer.is_open());
  EXPECT_FALSE(fs::exists(PartialFile::partial_path_for(path)));
}

TEST(ParquetWriter, MisuseIsALogicError) {
  ScratchDir dir;
  ParquetWriter writer;
  EXPECT_THROW(writer.append(make_rows(1, 1)), std::logic_error);
  EXPECT_THROW(writer.close(), std::logic_error);
  writer.open(dir.file("a.parquet").string(), all_types_schema());
  EXPECT_THROW(writer.open(dir.file("b.parquet").string(), all_types_schema()), std::logic_error);
  writer.close();
  EXPECT_THROW(writer.close(), std::logic_error);
  EXPECT_THROW(writer.checkpoint(), std::logic_error);
  // A closed writer can start a new file.
  writer.open(dir.file("b.parquet").string(), all_types_schema());
  writer.close();
  EXPECT_TRUE(fs::exists(dir.file("b.parquet")));
}

// Until close() the rows live in "<path>.partial"; a writer dropped without close() removes it
// and never creates <path>.
TEST(ParquetWriter, UnclosedWriterLeavesNoFile) {
  ScratchDir dir;
  const fs::path path = dir.file("never.parquet");
  const fs::path partial = PartialFile::partial_path_for(path.string());
  {
    ParquetWriter writer;
    writer.open(path.string(), all_types_schema());
    EXPECT_EQ(writer.partial_path(), partial.string());
    writer.append(make_rows(100, 1));
    writer.checkpoint();
    EXPECT_TRUE(fs::exists(partial));
    EXPECT_FALSE(fs::exists(path));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(partial));
}

// An existing file at the final path stays intact until close() replaces it in one step.
TEST(ParquetWriter, CloseReplacesAnExistingFile) {
  ASSERT_DUCKDB_READER();
  ScratchDir dir;
  const fs::path path = dir.file("results.parquet");
  std::ofstream(path) << "previous contents";
  ParquetWriter writer;
  writer.open(path.string(), all_types_schema());
  const RowBatch rows = make_rows(5, 3);
  writer.append(rows);
  writer.checkpoint();
  EXPECT_EQ(file_bytes(path), "previous contents");
  writer.close();
  expect_rows_equal(rows, read_with_duckdb(path)["rows"]);
}

// Two writers cannot share one partial file.
TEST(ParquetWriter, SecondWriterOnTheSamePathIsRefused) {
  ScratchDir dir;
  const std::string path = dir.file("shared.parquet").string();
  ParquetWriter first;
  first.open(path, all_types_schema());
  ParquetWriter second;
  EXPECT_THROW(second.open(path, all_types_schema()), std::runtime_error);
  first.append(make_rows(3, 1));
  first.close();
  EXPECT_TRUE(fs::exists(path));
}

// A process killed after checkpoint() leaves "<path>.partial" holding "PAR1" and complete row
// groups: byte for byte the start of the file a clean run writes. That is what a resume would
// build on.
TEST(ParquetWriter, KilledAfterCheckpointLeavesCompleteRowGroups) {
  ScratchDir dir;
  const fs::path killed = dir.file("killed.parquet");
  const fs::path clean = dir.file("clean.parquet");
  const RowBatch rows = make_rows(2500, 4);
  ParquetWriterOptions options;
  options.row_group_rows = 1000;

  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ParquetWriter writer;
    writer.open(killed.string(), all_types_schema(), options);
    writer.append(slice(rows, 0, 2500));  // two full row groups written, 500 rows buffered
    writer.checkpoint();                  // the 500 become a third row group, fsynced
    ::kill(::getpid(), SIGKILL);
    ::_exit(1);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));

  ParquetWriter writer;
  writer.open(clean.string(), all_types_schema(), options);
  writer.append(rows);
  writer.checkpoint();
  const std::uint64_t row_group_end = fs::file_size(PartialFile::partial_path_for(clean.string()));
  EXPECT_EQ(writer.num_row_groups(), 3u);
  writer.close();

  EXPECT_FALSE(fs::exists(killed));
  const fs::path partial = PartialFile::partial_path_for(killed.string());
  ASSERT_TRUE(fs::exists(partial));
  const std::string left = file_bytes(partial);
  const std::string whole = file_bytes(clean);
  EXPECT_EQ(left.size(), row_group_end);
  EXPECT_EQ(left, whole.substr(0, left.size()));
  EXPECT_EQ(left.substr(0, 4), "PAR1");
}

}  // namespace
}  // namespace gwsweep
