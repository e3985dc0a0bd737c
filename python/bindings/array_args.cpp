#include "bindings/array_args.hpp"

#include <cmath>
#include <cstdio>

#include "engine/formats/input_limits.hpp"

namespace py = pybind11;

namespace gwsweep::python {
namespace {

// A number as messages print it (%g, as the file readers do).
std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::string type_name(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

}  // namespace

py::array_t<double, py::array::c_style> numeric_array(py::handle value, const std::string& name) {
  const py::module_ numpy = py::module_::import("numpy");
  py::array a;
  try {
    a = numpy.attr("asarray")(value);
  } catch (py::error_already_set&) {
    // Ragged nested lists: numpy itself refuses them.
    throw py::value_error(name + ": not an array of numbers (" + type_name(value) +
                          " with rows of different lengths?)");
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(name + ": expected real numbers, got an array of dtype " +
                         py::str(a.dtype()).cast<std::string>());
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}

std::vector<std::size_t> shape_of(const py::array& a) {
  std::vector<std::size_t> shape;
  for (py::ssize_t d = 0; d < a.ndim(); ++d) shape.push_back(static_cast<std::size_t>(a.shape(d)));
  return shape;
}

std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string text = "(";
  for (std::size_t d = 0; d < shape.size(); ++d) text += (d ? ", " : "") + std::to_string(shape[d]);
  return text + (shape.size() == 1 ? ",)" : ")");
}

std::string element_name(const std::string& name, std::size_t flat,
                         const std::vector<std::size_t>& shape) {
  std::vector<std::size_t> index(shape.size());
  for (std::size_t d = shape.size(); d-- > 0;) {
    index[d] = shape[d] ? flat % shape[d] : 0;
    flat = shape[d] ? flat / shape[d] : 0;
  }
  std::string text = name + "[";
  for (std::size_t d = 0; d < index.size(); ++d) text += (d ? ", " : "") + std::to_string(index[d]);
  return text + "]";
}

double number_arg(py::handle value, const std::string& name, double lo, double hi) {
  if (py::isinstance<py::bool_>(value) ||
      !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) ||
        py::hasattr(value, "__float__")))
    throw py::type_error(name + ": expected a number, got " + type_name(value));
  const double v = value.cast<double>();
  if (!std::isfinite(v)) throw py::value_error(name + ": " + number_text(v) + " is not finite");
  const std::string problem = input_limits::range_problem(v, lo, hi);
  if (!problem.empty()) throw py::value_error(name + " " + problem);
  return v;
}

int integer_arg(py::handle value, const std::string& name, int lo, int hi) {
  if (py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value))
    throw py::type_error(name + ": expected an integer, got " + type_name(value));
  const long long v = value.cast<long long>();
  if (v < lo || v > hi)
    throw py::value_error(name + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          "], got " + std::to_string(v));
  return static_cast<int>(v);
}

std::string choice_arg(py::handle value, const std::string& name,
                       const std::vector<std::string>& allowed) {
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "'" : ", '") + a + "'";
  if (!py::isinstance<py::str>(value))
    throw py::type_error(name + ": expected one of " + list + ", got " + type_name(value));
  const std::string text = value.cast<std::string>();
  for (const std::string& a : allowed)
    if (text == a) return text;
  throw py::value_error(name + ": '" + text + "' is not one of " + list);
}

Vec3 triple_arg(py::handle value, const std::string& name, double max_abs) {
  const auto a = numeric_array(value, name);
  if (a.ndim() != 1 || a.shape(0) != 3)
    throw py::value_error(name + ": expected 3 numbers, got shape " + shape_text(shape_of(a)));
  require_finite_within(a, name, max_abs, "");
  return Vec3(a.at(0), a.at(1), a.at(2));
}

void require_finite_within(const py::array_t<double, py::array::c_style>& a,
                           const std::string& name, double max_abs, const std::string& unit) {
  const double* v = a.data();
  const auto n = static_cast<std::size_t>(a.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(v[i]) && std::abs(v[i]) <= max_abs) continue;
    const std::string where = element_name(name, i, shape_of(a));
    if (!std::isfinite(v[i]))
      throw py::value_error(where + ": " + number_text(v[i]) + " is not finite");
    throw py::value_error(where + ": " + number_text(v[i]) + (unit.empty() ? "" : " " + unit) +
                          " " + input_limits::range_problem(v[i], -max_abs, max_abs));
  }
}

}  // namespace gwsweep::python
