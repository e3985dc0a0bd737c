// RowBatch construction and validation against a schema.

#include "table/row_batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace gwsweep {
namespace {

const TableSchema& schema() {
  static const TableSchema s = {bool_column("ok", ""), int32_column("n", "", ""),
                                int64_column("id", "", ""), double_column("q", "N", ""),
                                string_column("name", "")};
  return s;
}

RowBatch two_rows() {
  RowBatch batch = RowBatch::for_schema(schema());
  batch.values<bool>(0) = {true, false};
  batch.values<std::int32_t>(1) = {1, 2};
  batch.values<std::int64_t>(2) = {3, 4};
  batch.values<double>(3) = {std::numeric_limits<double>::infinity(), -0.0};
  batch.values<std::string>(4) = {"a", "\xC3\xA9"};
  return batch;
}

std::string validation_error(const RowBatch& batch, std::uint64_t first_row = 0) {
  try {
    validate_batch(schema(), batch, first_row);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RowBatch, ForSchemaMakesTypedEmptyColumns) {
  const RowBatch batch = RowBatch::for_schema(schema());
  ASSERT_EQ(batch.columns.size(), schema().size());
  for (std::size_t c = 0; c < schema().size(); ++c) {
    EXPECT_EQ(batch.columns[c].index(), column_values_index(schema()[c].type));
  }
  EXPECT_EQ(batch.num_rows(), 0u);
  EXPECT_THROW(RowBatch::for_schema(schema()).values<double>(0), std::bad_variant_access);
}

TEST(RowBatch, ClearKeepsColumns) {
  RowBatch batch = two_rows();
  EXPECT_EQ(batch.num_rows(), 2u);
  batch.clear();
  EXPECT_EQ(batch.num_rows(), 0u);
  EXPECT_EQ(batch.columns.size(), schema().size());
  EXPECT_GE(batch.values<double>(3).capacity(), 2u);
}

TEST(RowBatch, ValidBatchPasses) { EXPECT_EQ(validation_error(two_rows()), ""); }

TEST(RowBatch, ErrorsNameColumnAndFileRow) {
  RowBatch nan = two_rows();
  nan.values<double>(3)[1] = std::nan("");
  EXPECT_EQ(validation_error(nan, 100), "column 'q', row 101: NaN is not allowed");

  RowBatch utf8 = two_rows();
  utf8.values<std::string>(4)[0] = "ok\xFF";
  EXPECT_EQ(validation_error(utf8), "column 'name', row 0: invalid UTF-8 at byte 2");

  RowBatch type = two_rows();
  type.columns[2] = std::vector<std::int32_t>{1, 2};
  EXPECT_NE(validation_error(type).find("column 'id' is INT64"), std::string::npos);

  RowBatch length = two_rows();
  length.values<std::int32_t>(1).push_back(3);
  EXPECT_NE(validation_error(length).find("column 'n' has 3 values"), std::string::npos);

  RowBatch count = two_rows();
  count.columns.pop_back();
  EXPECT_NE(validation_error(count).find("4 columns"), std::string::npos);
}

// Only string columns must be UTF-8; a plain byte_array may hold any bytes.
TEST(RowBatch, RawByteArraysNeedNotBeUtf8) {
  ColumnSpec blob;
  blob.name = "blob";
  blob.type = PhysicalType::byte_array;
  const TableSchema raw = {blob};
  RowBatch batch = RowBatch::for_schema(raw);
  batch.values<std::string>(0) = {"\xFF\xFE"};
  EXPECT_NO_THROW(validate_batch(raw, batch, 0));
}

}  // namespace
}  // namespace gwsweep
