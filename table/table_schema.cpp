#include "table/table_schema.hpp"

#include <stdexcept>
#include <unordered_set>
#include <utility>

namespace gwsweep {

ColumnSpec bool_column(std::string name, std::string description) {
  return {std::move(name), PhysicalType::boolean, LogicalType::none, "", std::move(description)};
}

ColumnSpec int32_column(std::string name, std::string unit, std::string description) {
  return {std::move(name), PhysicalType::int32, LogicalType::none, std::move(unit),
          std::move(description)};
}

ColumnSpec int64_column(std::string name, std::string unit, std::string description) {
  return {std::move(name), PhysicalType::int64, LogicalType::none, std::move(unit),
          std::move(description)};
}

ColumnSpec double_column(std::string name, std::string unit, std::string description) {
  return {std::move(name), PhysicalType::float64, LogicalType::none, std::move(unit),
          std::move(description)};
}

ColumnSpec string_column(std::string name, std::string description) {
  return {std::move(name), PhysicalType::byte_array, LogicalType::string, "",
          std::move(description)};
}

void validate_schema(const TableSchema& schema) {
  if (schema.empty()) throw std::invalid_argument("parquet schema: no columns");
  std::unordered_set<std::string_view> names;
  for (std::size_t i = 0; i < schema.size(); ++i) {
    const ColumnSpec& column = schema[i];
    if (column.name.empty()) {
      throw std::invalid_argument("parquet schema: column " + std::to_string(i) + " has no name");
    }
    if (!names.insert(column.name).second) {
      throw std::invalid_argument("parquet schema: duplicate column name '" + column.name + "'");
    }
    if (column.logical == LogicalType::string && column.type != PhysicalType::byte_array) {
      throw std::invalid_argument("parquet schema: column '" + column.name +
                                  "' is a string but its physical type is " +
                                  std::string(physical_type_name(column.type)));
    }
  }
}

std::string_view physical_type_name(PhysicalType type) {
  switch (type) {
    case PhysicalType::boolean:
      return "BOOLEAN";
    case PhysicalType::int32:
      return "INT32";
    case PhysicalType::int64:
      return "INT64";
    case PhysicalType::float64:
      return "DOUBLE";
    case PhysicalType::byte_array:
      return "BYTE_ARRAY";
  }
  return "UNKNOWN";
}

std::string unit_metadata_key(std::string_view column_name) {
  return "gwsweep.unit." + std::string(column_name);
}

std::string description_metadata_key(std::string_view column_name) {
  return "gwsweep.description." + std::string(column_name);
}

std::vector<KeyValue> schema_key_value_metadata(const TableSchema& schema) {
  std::vector<KeyValue> entries;
  for (const ColumnSpec& column : schema) {
    if (!column.unit.empty()) entries.push_back({unit_metadata_key(column.name), column.unit});
    if (!column.description.empty()) {
      entries.push_back({description_metadata_key(column.name), column.description});
    }
  }
  return entries;
}

}  // namespace gwsweep
