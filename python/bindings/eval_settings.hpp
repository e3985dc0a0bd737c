#pragma once
// The keyword arguments of evaluate / evaluate_batch turned into what the engine evaluates with:
// the same GraspEvalOptions and disturbances that `gwsweep eval GRASPS.csv` builds from its
// options, with the same defaults, ranges and "applies only to" rules (docs/cli.md), so that the
// same settings give the same numbers.

#include <pybind11/pybind11.h>

#include <vector>

#include "engine/evaluation/disturbance_sets.hpp"
#include "engine/evaluation/grasp_evaluation.hpp"

namespace gwsweep::python {

/// The keyword arguments as Python passed them; None means "not given" (the CLI's default, and
/// no complaint that the option does not apply).
struct EvalKeywords {
  pybind11::object torque_scale, model, edges, torsion_length, sampling, space, free, slice_at, ref,
      disturbances, count_facets, norm, disturbance_sets;
};

struct EvalSettings {
  GraspEvalOptions options;
  std::vector<Disturbance> disturbances;
  /// disturbance_sets={NAME: wrenches or (KIND, wrenches)}, in the dict's order; KIND is
  /// 'list' (default) or 'polytope' (the wrenches are its vertices), as eval --disturbance-set.
  std::vector<DisturbanceSet> sets;
};

/// Checks and converts the keywords; TypeError / ValueError naming the keyword on a bad one.
EvalSettings eval_settings(const EvalKeywords& keywords);

}  // namespace gwsweep::python
