#pragma once
// Many grasps given as contacts in memory (the Python module's batch call), evaluated on all
// threads into flat result arrays: the in-memory twin of `eval`'s pipeline (eval_pipeline.hpp),
// with one GraspEvaluator per thread as there, so each grasp gets the numbers `eval` prints for
// it, whatever the thread count.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "engine/evaluation/grasp_evaluation.hpp"

namespace gwsweep {

/// Writes grasp `index`'s contacts into `contacts` (resizing it; its storage is the thread's and
/// reused from grasp to grasp). Called on the evaluating threads, several at a time, so it must
/// only read shared data. The Python module builds each grasp's contacts from its arrays here,
/// in parallel, rather than all of them first.
using FillGrasp = std::function<void(std::size_t index, std::vector<Contact>& contacts)>;

/// Where the results go, one element per grasp (q_w: one row of disturbance_count values per
/// grasp, row-major). Every span must have exactly that length.
struct GraspBatchResults {
  std::span<std::uint8_t> force_closure;  ///< 0 or 1
  std::span<double> q_eps;
  std::span<double> q_eps_signed;
  std::span<std::int64_t> n_facets;
  std::span<double> q_w;
};

/// Evaluates grasps 0..count-1, made by `fill`, with `options` and `disturbances` on `threads`
/// threads (<= 0: OpenMP's default) into `results`. Throws std::invalid_argument, before any
/// work, when the result spans do not have `count` elements (q_w: count x disturbances). Never
/// lets an exception out of the parallel region: one from `fill` or the evaluation is rethrown
/// after it (of several, the one of the lowest grasp among those that ran; once one is kept,
/// the remaining grasps are skipped).
void evaluate_grasp_batch(std::size_t count, const FillGrasp& fill, const GraspEvalOptions& options,
                          const std::vector<Disturbance>& disturbances,
                          const GraspBatchResults& results, int threads = 0);

}  // namespace gwsweep
