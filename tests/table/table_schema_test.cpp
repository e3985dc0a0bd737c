// The column list: constructors, validation messages, and the metadata entries for units and
// descriptions.

#include "table/table_schema.hpp"

#include <gtest/gtest.h>

#include <string>

namespace gwsweep {
namespace {

// The message of the std::invalid_argument that validate_schema throws, or "" if none.
std::string validation_error(const TableSchema& schema) {
  try {
    validate_schema(schema);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(TableSchema, ConstructorsSetTypes) {
  EXPECT_EQ(bool_column("a", "").type, PhysicalType::boolean);
  EXPECT_EQ(int32_column("a", "", "").type, PhysicalType::int32);
  EXPECT_EQ(int64_column("a", "", "").type, PhysicalType::int64);
  const ColumnSpec d = double_column("q_w", "N", "quality");
  EXPECT_EQ(d.type, PhysicalType::float64);
  EXPECT_EQ(d.logical, LogicalType::none);
  EXPECT_EQ(d.unit, "N");
  EXPECT_EQ(d.description, "quality");
  const ColumnSpec s = string_column("object", "name");
  EXPECT_EQ(s.type, PhysicalType::byte_array);
  EXPECT_EQ(s.logical, LogicalType::string);
}

TEST(TableSchema, ValidationNamesTheProblem) {
  EXPECT_EQ(validation_error({double_column("a", "", ""), string_column("b", "")}), "");
  EXPECT_NE(validation_error({}).find("no columns"), std::string::npos);
  EXPECT_NE(validation_error({double_column("", "", "")}).find("no name"), std::string::npos);
  EXPECT_NE(validation_error({double_column("a", "", ""), int32_column("a", "", "")})
                .find("duplicate column name 'a'"),
            std::string::npos);
  ColumnSpec bad = int32_column("n", "", "");
  bad.logical = LogicalType::string;
  EXPECT_NE(validation_error({bad}).find("'n' is a string"), std::string::npos);
}

TEST(TableSchema, TypeNamesFollowTheSpec) {
  EXPECT_EQ(physical_type_name(PhysicalType::boolean), "BOOLEAN");
  EXPECT_EQ(physical_type_name(PhysicalType::int32), "INT32");
  EXPECT_EQ(physical_type_name(PhysicalType::int64), "INT64");
  EXPECT_EQ(physical_type_name(PhysicalType::float64), "DOUBLE");
  EXPECT_EQ(physical_type_name(PhysicalType::byte_array), "BYTE_ARRAY");
}

TEST(TableSchema, UnitsAndDescriptionsBecomeMetadata) {
  const TableSchema schema = {double_column("q_w", "N", "quality"), int32_column("n", "", ""),
                              string_column("object", "name")};
  const std::vector<KeyValue> expected = {{"gwsweep.unit.q_w", "N"},
                                          {"gwsweep.description.q_w", "quality"},
                                          {"gwsweep.description.object", "name"}};
  EXPECT_EQ(schema_key_value_metadata(schema), expected);
}

}  // namespace
}  // namespace gwsweep
