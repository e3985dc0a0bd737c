#pragma once
// The columns of a result file, defined once as a list of ColumnSpec. The list drives the Parquet
// writer (types, order, statistics) and travels inside the file as key-value metadata (units and
// descriptions), so a reader can rebuild it.

#include <string>
#include <string_view>
#include <vector>

namespace gwsweep {

/// The Parquet physical types the writer supports. The values are those of the Parquet `Type`
/// enum, so they go into the file as they are.
enum class PhysicalType : int {
  boolean = 0,     ///< BOOLEAN, bit-packed on disk
  int32 = 1,       ///< INT32, little endian
  int64 = 2,       ///< INT64, little endian
  float64 = 5,     ///< DOUBLE, IEEE 754 binary64; +-inf allowed, NaN rejected by the writer
  byte_array = 6,  ///< BYTE_ARRAY: length-prefixed bytes
};

/// How the bytes of a column are to be read beyond their physical type.
enum class LogicalType {
  none,    ///< the physical type says it all
  string,  ///< UTF-8 text (Parquet LogicalType STRING, ConvertedType UTF8); only on byte_array
};

/// One column of a result file. All columns are REQUIRED: every row has a value.
struct ColumnSpec {
  std::string name;  ///< unique within the schema, non-empty
  PhysicalType type = PhysicalType::float64;
  LogicalType logical = LogicalType::none;
  std::string unit;         ///< physical unit ("N", "mm", "N*mm"); empty when dimensionless
  std::string description;  ///< one line for people who open the file
};

/// A result file's columns, in file order.
using TableSchema = std::vector<ColumnSpec>;

/// A key-value pair of Parquet file metadata.
struct KeyValue {
  std::string key;
  std::string value;
  friend bool operator==(const KeyValue&, const KeyValue&) = default;
};

/// Column constructors, so a schema reads as a list: {double_column("q_eps", "", "..."), ...}.
ColumnSpec bool_column(std::string name, std::string description);
ColumnSpec int32_column(std::string name, std::string unit, std::string description);
ColumnSpec int64_column(std::string name, std::string unit, std::string description);
ColumnSpec double_column(std::string name, std::string unit, std::string description);
ColumnSpec string_column(std::string name, std::string description);

/// Checks that `schema` can be written: at least one column, names non-empty and unique, and
/// LogicalType::string only on byte_array columns. Throws std::invalid_argument naming the
/// offending column otherwise.
void validate_schema(const TableSchema& schema);

/// The name of `type` as the Parquet spec spells it ("DOUBLE", "BYTE_ARRAY", ...).
std::string_view physical_type_name(PhysicalType type);

/// Metadata keys under which the writer stores each column's unit and description (only when
/// non-empty): "gwsweep.unit.<column>" and "gwsweep.description.<column>".
std::string unit_metadata_key(std::string_view column_name);
std::string description_metadata_key(std::string_view column_name);

/// The key-value entries that carry `schema`'s units and descriptions, in column order.
std::vector<KeyValue> schema_key_value_metadata(const TableSchema& schema);

}  // namespace gwsweep
