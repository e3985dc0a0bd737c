#pragma once
// Many grasps given as contacts in memory (the Python module's batch call), evaluated on all
// threads into flat result arrays: the in-memory twin of `eval`'s pipeline (eval_pipeline.hpp),
// with one GraspEvaluator per thread as there, so each grasp gets the numbers `eval` prints for
// it, whatever the thread count.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/evaluation/grasp_evaluation.hpp"

namespace gwsweep {

/// The grasps: grasp g is contacts[offsets[g], offsets[g + 1]). offsets has one more element
/// than there are grasps, starts at 0, never decreases and ends at contacts.size().
struct GraspBatch {
  std::span<const Contact> contacts;
  std::span<const std::size_t> offsets;

  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
};

/// Where the results go, one element per grasp (q_w: one row of disturbance_count values per
/// grasp, row-major). Every span must have exactly that length.
struct GraspBatchResults {
  std::span<std::uint8_t> force_closure;  ///< 0 or 1
  std::span<double> q_eps;
  std::span<double> q_eps_signed;
  std::span<std::int64_t> n_facets;
  std::span<double> q_w;
};

/// Evaluates every grasp of `batch` with `options` and `disturbances` on `threads` threads
/// (<= 0: OpenMP's default) into `results`. Throws std::invalid_argument, before any work, when
/// the offsets or the result spans do not fit the batch. Never lets an exception out of the
/// parallel region: the first by grasp index is rethrown after it.
void evaluate_grasp_batch(const GraspBatch& batch, const GraspEvalOptions& options,
                          const std::vector<Disturbance>& disturbances,
                          const GraspBatchResults& results, int threads = 0);

}  // namespace gwsweep
