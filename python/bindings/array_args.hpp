#pragma once
// Checking what Python hands the module: numbers and numeric arrays with the expected shape,
// values within gwsweep's input limits (engine/formats/input_limits.hpp). A bad argument raises
// TypeError (wrong kind of value) or ValueError (wrong shape or value) naming the argument and,
// for an array, the index of the first bad element; nothing is computed before the check.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

#include "kernels/wrench.hpp"

namespace gwsweep::python {

/// A C-contiguous float64 array of `value`, which must be a number or an array (or nested
/// sequence) of real numbers: int, unsigned and float dtypes convert; bool, complex, strings and
/// objects raise TypeError naming `name` and the dtype.
pybind11::array_t<double, pybind11::array::c_style> numeric_array(pybind11::handle value,
                                                                  const std::string& name);

/// "name[i, j, k]" for flat index `flat` of an array of `shape`.
std::string element_name(const std::string& name, std::size_t flat,
                         const std::vector<std::size_t>& shape);

/// The shape of `a` as a vector.
std::vector<std::size_t> shape_of(const pybind11::array& a);

/// "(2, 3)" for a shape.
std::string shape_text(const std::vector<std::size_t>& shape);

/// One finite number in [lo, hi]; TypeError / ValueError naming `name` otherwise.
double number_arg(pybind11::handle value, const std::string& name, double lo, double hi);

/// An integer in [lo, hi] (a Python int, not a bool or a float).
int integer_arg(pybind11::handle value, const std::string& name, int lo, int hi);

/// A string among `allowed`; ValueError listing them otherwise.
std::string choice_arg(pybind11::handle value, const std::string& name,
                       const std::vector<std::string>& allowed);

/// Three finite numbers each within +-max_abs (a point, slice values).
Vec3 triple_arg(pybind11::handle value, const std::string& name, double max_abs);

/// Every element of `a` finite and within +-max_abs (`unit` is said in the message, e.g. "mm");
/// ValueError naming the first element that is not.
void require_finite_within(const pybind11::array_t<double, pybind11::array::c_style>& a,
                           const std::string& name, double max_abs, const std::string& unit);

}  // namespace gwsweep::python
