// gwsweep's exceptions as Python exceptions. The message is what() unchanged, which is exactly
// what the CLI prints after "gwsweep: error: ", so a script can match the same text either way.

#include <pybind11/pybind11.h>

#include "bindings/bindings.hpp"
#include "engine/formats/input_error.hpp"

namespace gwsweep::python {

void bind_errors(pybind11::module_& m) {
  // A ValueError, since bad input data is a bad value; other std::runtime_errors (I/O, a Parquet
  // file that cannot be read) stay pybind11's RuntimeError, std::invalid_argument ValueError.
  pybind11::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  m.attr("InputError").attr("__doc__") =
      "Bad data in an input file. The message names the file, and the line and field where one "
      "is to blame (FILE:LINE: field 'NAME': problem), exactly as `gwsweep` prints it.";
}

}  // namespace gwsweep::python
