// gwsweep.run_study: a study file run by the engine's runner (jobs/study_runner.hpp), as
// `gwsweep run` runs it: the same Parquet file, byte for byte, checkpoints and --resume included.
// The package's run_study wraps it with a progress bar.

#include <pybind11/functional.h>
#include <pybind11/pybind11.h>

#include <string>

#include "bindings/array_args.hpp"
#include "bindings/bindings.hpp"
#include "jobs/study_runner.hpp"
#include "jobs/study_spec.hpp"

namespace py = pybind11;

namespace gwsweep::python {
namespace {

py::dict run(const std::string& study_path, const std::string& out, py::handle threads_arg,
             bool resume, py::handle row_group_rows_arg, py::object on_progress) {
  RunOptions options;
  options.out = out;
  options.threads = integer_arg(threads_arg, "threads", 0, 1024);
  options.row_group_rows =
      static_cast<std::uint64_t>(integer_arg(row_group_rows_arg, "row_group_rows", 1, 1 << 30));
  options.resume = resume;
  // Ctrl-C stops at the next checkpoint (the runner's handler, in place of Python's for the
  // run), and the run can be resumed: raised below as KeyboardInterrupt with the way to go on.
  options.handle_signals = true;
  if (!on_progress.is_none()) {
    // Called on the thread that writes; the GIL is taken for the call only.
    options.on_progress = [on_progress](std::uint64_t done, std::uint64_t total) {
      py::gil_scoped_acquire gil;
      on_progress(done, total);
    };
  }
  const StudySpec spec = load_study_spec(study_path);
  RunOutcome outcome;
  {
    py::gil_scoped_release release;
    outcome = run_study(spec, options);
  }
  if (!outcome.completed && !outcome.already_complete) {
    PyErr_SetString(PyExc_KeyboardInterrupt,
                    ("interrupted after " + std::to_string(outcome.samples_written) + " of " +
                     std::to_string(outcome.total_samples) + " samples; " + outcome.partial_path +
                     " is kept; continue with run_study(..., resume=True)")
                        .c_str());
    throw py::error_already_set();
  }
  py::dict result;
  result["out"] = out;
  result["samples_written"] = outcome.samples_written;
  result["total_samples"] = outcome.total_samples;
  result["resumed_from"] = outcome.resumed_from;
  result["already_complete"] = outcome.already_complete;
  return result;
}

}  // namespace

void bind_study(py::module_& m) {
  m.def("_run_study", &run, py::arg("study"), py::arg("out"), py::arg("threads"), py::arg("resume"),
        py::arg("row_group_rows"), py::arg("on_progress"),
        "Runs a study file into a Parquet file (gwsweep.run_study is the public form).");
}

}  // namespace gwsweep::python
