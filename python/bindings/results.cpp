// gwsweep.read_results: every column of a Parquet file as a numpy array, read with the project's
// own reader (parquet/parquet_reader.hpp: gwsweep's files and what DuckDB, pandas and polars
// write for the same types; Debian 12 has no pyarrow). The package's read_results wraps it and
// makes a pandas DataFrame on request.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <variant>

#include "bindings/bindings.hpp"
#include "parquet/parquet_reader.hpp"

namespace py = pybind11;

namespace gwsweep::python {
namespace {

// The numpy array that receives a column of `type` and `rows` rows (strings: dtype object).
py::array column_array(PhysicalType type, std::size_t rows) {
  const auto n = static_cast<py::ssize_t>(rows);
  switch (type) {
    case PhysicalType::boolean:
      return py::array_t<bool>(n);
    case PhysicalType::int32:
      return py::array_t<std::int32_t>(n);
    case PhysicalType::int64:
      return py::array_t<std::int64_t>(n);
    case PhysicalType::float64:
      return py::array_t<double>(n);
    case PhysicalType::byte_array:
      return py::array(py::dtype("O"), std::vector<py::ssize_t>{n});
  }
  throw std::logic_error("column_array: unknown physical type");
}

// Copies one row group's values of a column into `out` from row `first`. A string that is not
// UTF-8 (the reader passes BYTE_ARRAY bytes through) raises ValueError naming the file, column
// and row rather than a half-made str.
void copy_values(const ColumnValues& values, py::array& out, std::size_t first,
                 const std::string& path, const std::string& column) {
  std::visit(
      [&](const auto& v) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        if constexpr (std::is_same_v<T, bool>) {
          auto* dst = static_cast<bool*>(out.mutable_data()) + first;
          for (std::size_t i = 0; i < v.size(); ++i) dst[i] = v[i];
        } else if constexpr (std::is_same_v<T, std::string>) {
          auto* dst = static_cast<PyObject**>(out.mutable_data()) + first;
          for (std::size_t i = 0; i < v.size(); ++i) {
            PyObject* s =
                PyUnicode_DecodeUTF8(v[i].data(), static_cast<Py_ssize_t>(v[i].size()), nullptr);
            if (s == nullptr) {
              PyErr_Clear();
              throw py::value_error(path + ": column '" + column + "', row " +
                                    std::to_string(first + i) + ": the text is not valid UTF-8");
            }
            Py_XDECREF(dst[i]);  // numpy filled the object array with None
            dst[i] = s;
          }
        } else {
          std::memcpy(static_cast<T*>(out.mutable_data()) + first, v.data(), v.size() * sizeof(T));
        }
      },
      values);
}

py::tuple read_columns(const std::string& path) {
  ParquetReader reader(path);
  const TableSchema& schema = reader.schema();
  const auto rows = static_cast<std::size_t>(reader.num_rows());
  py::list names, arrays, units;
  std::vector<py::array> columns;
  for (const ColumnSpec& spec : schema) {
    columns.push_back(column_array(spec.type, rows));
    names.append(spec.name);
    units.append(spec.unit);
  }
  // One row group at a time: the file's values are in memory twice only for one row group.
  RowBatch batch;
  std::size_t first = 0;
  for (std::size_t g = 0; g < reader.num_row_groups(); ++g) {
    {
      py::gil_scoped_release release;
      reader.read_row_group(g, batch);
    }
    const std::size_t count = batch.num_rows();
    if (first + count > rows)
      throw std::runtime_error(path + ": row group " + std::to_string(g) +
                               " goes past the file's row count");
    for (std::size_t c = 0; c < columns.size(); ++c)
      copy_values(batch.columns[c], columns[c], first, path, schema[c].name);
    first += count;
  }
  if (first != rows)
    throw std::runtime_error(path + ": the row groups hold " + std::to_string(first) +
                             " rows, the footer says " + std::to_string(rows));
  for (py::array& a : columns) arrays.append(a);
  py::dict metadata;
  for (const KeyValue& kv : reader.key_value_metadata()) metadata[py::str(kv.key)] = kv.value;
  return py::make_tuple(names, arrays, units, metadata);
}

}  // namespace

void bind_results(py::module_& m) {
  m.def("_read_columns", &read_columns, py::arg("path"),
        "(names, arrays, units, metadata) of a Parquet file: the columns in file order as numpy "
        "arrays (bool, int32, int64, float64; strings as dtype object), their units, and the "
        "file's key-value metadata. gwsweep.read_results is the public form.");
}

}  // namespace gwsweep::python
