// The `_gwsweep` extension module: the compiled half of the gwsweep Python package
// (python/gwsweep/__init__.py re-exports it; docs/python.md is the guide).

#include "bindings/bindings.hpp"

PYBIND11_MODULE(_gwsweep, m) {
  m.doc() =
      "gwsweep's engine: grasp quality (force closure, Q_eps, Q_w), markers, results, studies";
  m.attr("__version__") = GWSWEEP_VERSION;
  gwsweep::python::bind_errors(m);
  gwsweep::python::bind_evaluation(m);
  gwsweep::python::bind_markers(m);
  gwsweep::python::bind_results(m);
  gwsweep::python::bind_study(m);
}
