#include "jobs/grasp_batch.hpp"

#include <omp.h>

#include <stdexcept>
#include <string>

#include "parallel/first_error.hpp"

namespace gwsweep {
namespace {

void check_shapes(const GraspBatch& batch, std::size_t disturbance_count,
                  const GraspBatchResults& results) {
  const std::size_t n = batch.size();
  if (batch.offsets.empty() || batch.offsets.front() != 0 ||
      batch.offsets.back() != batch.contacts.size())
    throw std::invalid_argument("evaluate_grasp_batch: offsets must run from 0 to the contacts");
  for (std::size_t g = 0; g < n; ++g)
    if (batch.offsets[g + 1] < batch.offsets[g])
      throw std::invalid_argument("evaluate_grasp_batch: offsets decrease at grasp " +
                                  std::to_string(g));
  if (results.force_closure.size() != n || results.q_eps.size() != n ||
      results.q_eps_signed.size() != n || results.n_facets.size() != n ||
      results.q_w.size() != n * disturbance_count)
    throw std::invalid_argument("evaluate_grasp_batch: result arrays do not match the batch");
}

}  // namespace

void evaluate_grasp_batch(const GraspBatch& batch, const GraspEvalOptions& options,
                          const std::vector<Disturbance>& disturbances,
                          const GraspBatchResults& results, int threads) {
  const std::size_t k = disturbances.size();
  check_shapes(batch, k, results);
  const int team = threads > 0 ? threads : omp_get_max_threads();
  // Evaluators hold the kernel's workspaces: made once per thread, before the loop.
  std::vector<GraspEvaluator> evaluators;
  evaluators.reserve(static_cast<std::size_t>(team));
  for (int t = 0; t < team; ++t) evaluators.emplace_back(options, disturbances);

  FirstError error;
  const auto count = static_cast<std::int64_t>(batch.size());
  // Grasps cost alike (same contact count in the Python batch), but hulls vary: dynamic chunks
  // of 16 keep both threads busy without a synchronisation per grasp.
#pragma omp parallel for num_threads(team) schedule(dynamic, 16)
  for (std::int64_t i = 0; i < count; ++i) {
    if (error.any()) continue;
    const auto g = static_cast<std::size_t>(i);
    run_keeping_errors(error, g, [&] {
      GraspEvaluator& evaluator = evaluators[static_cast<std::size_t>(omp_get_thread_num())];
      const std::span<const Contact> contacts =
          batch.contacts.subspan(batch.offsets[g], batch.offsets[g + 1] - batch.offsets[g]);
      const QualityResult r = evaluator.evaluate(contacts, results.q_w.subspan(g * k, k));
      results.force_closure[g] = r.force_closure ? 1 : 0;
      results.q_eps[g] = r.q_eps;
      results.q_eps_signed[g] = r.q_eps_signed;
      results.n_facets[g] = r.n_facets;
    });
  }
  error.rethrow_if_any();
}

}  // namespace gwsweep
