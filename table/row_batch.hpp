#pragma once
// Rows handed to the Parquet writer, column by column: one vector of values per schema column.

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "table/table_schema.hpp"

namespace gwsweep {

/// One column's values. The alternative must match the column's PhysicalType:
/// boolean -> vector<bool>, int32 -> vector<int32_t>, int64 -> vector<int64_t>,
/// float64 -> vector<double>, byte_array -> vector<string>.
using ColumnValues =
    std::variant<std::vector<bool>, std::vector<std::int32_t>, std::vector<std::int64_t>,
                 std::vector<double>, std::vector<std::string>>;

/// The ColumnValues alternative (its index) that holds values of `type`.
std::size_t column_values_index(PhysicalType type);

/// Empty values of the alternative that matches `type`.
ColumnValues empty_column_values(PhysicalType type);

/// Number of values in `values`, whatever the alternative.
std::size_t column_size(const ColumnValues& values);

/// A block of rows: columns[i] holds the values of schema column i; all columns equally long.
struct RowBatch {
  std::vector<ColumnValues> columns;

  /// A batch with one empty column of the right type per schema column.
  static RowBatch for_schema(const TableSchema& schema);

  /// Rows in the batch: the size of the first column (0 without columns).
  std::size_t num_rows() const;

  /// Empties every column, keeping its capacity, so one batch can be refilled without allocating.
  void clear();

  /// Typed access: batch.values<double>(3).push_back(q). Throws std::bad_variant_access when T
  /// does not match the column's alternative.
  template <typename T>
  std::vector<T>& values(std::size_t column) {
    return std::get<std::vector<T>>(columns.at(column));
  }
  template <typename T>
  const std::vector<T>& values(std::size_t column) const {
    return std::get<std::vector<T>>(columns.at(column));
  }
};

/// Appends the rows of `from` to `to`. Precondition: the same column types in the same order.
/// Throws std::bad_variant_access when a column's type differs, std::invalid_argument when the
/// column counts do.
void append_rows(RowBatch& to, const RowBatch& from);

/// Checks `batch` against `schema` before anything is written: one column per schema column,
/// matching types, equal lengths, no NaN in float64 columns, valid UTF-8 in string columns, and
/// byte_array values of at most 1 GiB. `first_row` (the file row of the batch's first row) only
/// numbers rows in messages. Throws std::invalid_argument naming the column and the row.
void validate_batch(const TableSchema& schema, const RowBatch& batch, std::uint64_t first_row);

}  // namespace gwsweep
