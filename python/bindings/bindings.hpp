#pragma once
// The parts of the `_gwsweep` extension module, one per area; module.cpp calls each once.

#include <pybind11/pybind11.h>

namespace gwsweep::python {

/// gwsweep.InputError (a ValueError) for gwsweep::InputError, with the message the CLI prints.
void bind_errors(pybind11::module_& m);
/// evaluate, evaluate_batch.
void bind_evaluation(pybind11::module_& m);
/// load_object, project_markers.
void bind_markers(pybind11::module_& m);
/// read_results (the columns of a Parquet file).
void bind_results(pybind11::module_& m);
/// run_study.
void bind_study(pybind11::module_& m);

}  // namespace gwsweep::python
