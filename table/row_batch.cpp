#include "table/row_batch.hpp"

#include <cmath>
#include <stdexcept>

#include "table/utf8.hpp"

namespace gwsweep {

std::size_t column_values_index(PhysicalType type) {
  switch (type) {
    case PhysicalType::boolean:
      return 0;
    case PhysicalType::int32:
      return 1;
    case PhysicalType::int64:
      return 2;
    case PhysicalType::float64:
      return 3;
    case PhysicalType::byte_array:
      return 4;
  }
  throw std::invalid_argument("unknown physical type");
}

ColumnValues empty_column_values(PhysicalType type) {
  switch (type) {
    case PhysicalType::boolean:
      return std::vector<bool>{};
    case PhysicalType::int32:
      return std::vector<std::int32_t>{};
    case PhysicalType::int64:
      return std::vector<std::int64_t>{};
    case PhysicalType::float64:
      return std::vector<double>{};
    case PhysicalType::byte_array:
      return std::vector<std::string>{};
  }
  throw std::invalid_argument("unknown physical type");
}

std::size_t column_size(const ColumnValues& values) {
  return std::visit([](const auto& v) { return v.size(); }, values);
}

RowBatch RowBatch::for_schema(const TableSchema& schema) {
  RowBatch batch;
  batch.columns.reserve(schema.size());
  for (const ColumnSpec& column : schema) batch.columns.push_back(empty_column_values(column.type));
  return batch;
}

std::size_t RowBatch::num_rows() const {
  return columns.empty() ? 0 : column_size(columns.front());
}

void RowBatch::clear() {
  for (ColumnValues& values : columns) std::visit([](auto& v) { v.clear(); }, values);
}

void append_rows(RowBatch& to, const RowBatch& from) {
  if (to.columns.size() != from.columns.size())
    throw std::invalid_argument("append_rows: batches with different column counts");
  for (std::size_t c = 0; c < to.columns.size(); ++c) {
    std::visit(
        [&](auto& into) {
          const auto& values = std::get<std::decay_t<decltype(into)>>(from.columns[c]);
          into.insert(into.end(), values.begin(), values.end());
        },
        to.columns[c]);
  }
}

namespace {

std::string where(const ColumnSpec& column, std::uint64_t row) {
  return "column '" + column.name + "', row " + std::to_string(row);
}

// A page's sizes are i32, and a value needs a page of at most that size even after compression
// (which can grow incompressible data slightly): 1 GiB leaves ample margin.
constexpr std::size_t kMaxByteArraySize = std::size_t{1} << 30;

}  // namespace

void validate_batch(const TableSchema& schema, const RowBatch& batch, std::uint64_t first_row) {
  if (batch.columns.size() != schema.size()) {
    throw std::invalid_argument("row batch has " + std::to_string(batch.columns.size()) +
                                " columns, the schema " + std::to_string(schema.size()));
  }
  const std::size_t rows = batch.num_rows();
  for (std::size_t c = 0; c < schema.size(); ++c) {
    const ColumnSpec& column = schema[c];
    const ColumnValues& values = batch.columns[c];
    if (values.index() != column_values_index(column.type)) {
      throw std::invalid_argument("column '" + column.name + "' is " +
                                  std::string(physical_type_name(column.type)) +
                                  " but the batch holds values of another type");
    }
    if (column_size(values) != rows) {
      throw std::invalid_argument("column '" + column.name + "' has " +
                                  std::to_string(column_size(values)) + " values, column '" +
                                  schema.front().name + "' " + std::to_string(rows));
    }
    if (const auto* doubles = std::get_if<std::vector<double>>(&values)) {
      for (std::size_t r = 0; r < rows; ++r) {
        if (std::isnan((*doubles)[r])) {
          throw std::invalid_argument(where(column, first_row + r) + ": NaN is not allowed");
        }
      }
    }
    if (const auto* strings = std::get_if<std::vector<std::string>>(&values)) {
      for (std::size_t r = 0; r < rows; ++r) {
        const std::string& s = (*strings)[r];
        if (s.size() > kMaxByteArraySize) {
          throw std::invalid_argument(where(column, first_row + r) + ": value of " +
                                      std::to_string(s.size()) + " bytes is too long");
        }
        if (column.logical == LogicalType::string) {
          const std::size_t bad = find_invalid_utf8(s);
          if (bad != s.size()) {
            throw std::invalid_argument(where(column, first_row + r) + ": invalid UTF-8 at byte " +
                                        std::to_string(bad));
          }
        }
      }
    }
  }
}

}  // namespace gwsweep
