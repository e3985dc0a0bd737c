#include "jobs/grasp_batch.hpp"

#include <omp.h>

#include <stdexcept>
#include <string>

#include "parallel/first_error.hpp"

namespace gwsweep {
namespace {

void check_shapes(std::size_t n, std::size_t disturbance_count, const GraspBatchResults& results) {
  if (results.force_closure.size() != n || results.q_eps.size() != n ||
      results.q_eps_signed.size() != n || results.n_facets.size() != n ||
      results.q_w.size() != n * disturbance_count)
    throw std::invalid_argument("evaluate_grasp_batch: result arrays do not match the batch");
}

// Per thread: the evaluator (it owns the kernel's workspaces) and the grasp's contacts.
struct Worker {
  Worker(const GraspEvalOptions& options, const std::vector<Disturbance>& disturbances)
      : evaluator(options, disturbances) {
    // On the calling thread, before the loop: the threads then allocate only what the kernel
    // grows itself, as in eval's pipeline (results can change in the last bit with the heap
    // addresses of the kernel's buffers; see results/python.md).
    contacts.reserve(64);
  }
  GraspEvaluator evaluator;
  std::vector<Contact> contacts;
};

}  // namespace

void evaluate_grasp_batch(std::size_t count, const FillGrasp& fill, const GraspEvalOptions& options,
                          const std::vector<Disturbance>& disturbances,
                          const GraspBatchResults& results, int threads) {
  const std::size_t k = disturbances.size();
  check_shapes(count, k, results);
  const int team = threads > 0 ? threads : omp_get_max_threads();
  // Made once per thread, before the loop.
  std::vector<Worker> workers;
  workers.reserve(static_cast<std::size_t>(team));
  for (int t = 0; t < team; ++t) workers.emplace_back(options, disturbances);

  FirstError error;
  const auto n = static_cast<std::int64_t>(count);
  // Grasps cost alike (same contact count in the Python batch), but hulls vary: dynamic chunks
  // of 16 keep both threads busy without a synchronisation per grasp.
#pragma omp parallel for num_threads(team) schedule(dynamic, 16)
  for (std::int64_t i = 0; i < n; ++i) {
    if (error.any()) continue;
    const auto g = static_cast<std::size_t>(i);
    run_keeping_errors(error, g, [&] {
      Worker& worker = workers[static_cast<std::size_t>(omp_get_thread_num())];
      fill(g, worker.contacts);
      const QualityResult r =
          worker.evaluator.evaluate(worker.contacts, results.q_w.subspan(g * k, k));
      results.force_closure[g] = r.force_closure ? 1 : 0;
      results.q_eps[g] = r.q_eps;
      results.q_eps_signed[g] = r.q_eps_signed;
      results.n_facets[g] = r.n_facets;
    });
  }
  error.rethrow_if_any();
}

}  // namespace gwsweep
