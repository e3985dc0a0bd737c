// The C++ side of bench/tools/python_batch_vs_cpp.py: the grasps of a grasps CSV evaluated by
// the loop a C++ user of gwsweep_engine writes (one GraspEvaluator per thread, an OpenMP loop
// over the grasps), timed, so that the Python module's batch call can be held to it.
//
//   build/bench/grasp_loop GRASPS.csv THREADS REPEATS
//
// Evaluates in the projection space (fz, tx, ty), pcwf with 8 edges, rho = 40 mm, with the four
// disturbances the script passes to Python too: a 200 g weight, a 50 N*mm twist, a sideways push
// and a tilting torque. Reading the file is not timed. Prints one line per repeat, "seconds S",
// then "checksum C" (the sum of the finite q_eps and Q_w: the script checks it against Python's).

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/evaluation/grasp_evaluation.hpp"
#include "engine/formats/grasp_csv.hpp"

namespace {

using namespace gwsweep;

GraspEvalOptions bench_options() {
  GraspEvalOptions options;
  options.frame.torque_scale = 40.0;
  options.space.kind = SpaceKind::projection;
  return options;
}

std::vector<Disturbance> bench_disturbances() {
  return {{"weight", Vec3(0, 0, -1.962), Vec3::Zero()},
          {"twist", Vec3::Zero(), Vec3(0, 0, 50)},
          {"push", Vec3(0.5, 0, 0), Vec3::Zero()},
          {"tilt", Vec3::Zero(), Vec3(20, 0, 0)}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: grasp_loop GRASPS.csv THREADS REPEATS\n");
    return 2;
  }
  const std::vector<GraspRecord> grasps = read_grasps_csv(argv[1], 0.5);
  const int threads = std::atoi(argv[2]);
  const int repeats = std::atoi(argv[3]);
  const std::vector<Disturbance> loads = bench_disturbances();
  const std::size_t k = loads.size();
  std::vector<double> q_eps(grasps.size()), q_w(grasps.size() * k);

  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    // What a C++ caller writes: evaluators made per thread, the grasps shared out dynamically.
    std::vector<GraspEvaluator> evaluators;
    for (int t = 0; t < threads; ++t) evaluators.emplace_back(bench_options(), loads);
    const auto n = static_cast<std::int64_t>(grasps.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 16)
    for (std::int64_t i = 0; i < n; ++i) {
      const auto g = static_cast<std::size_t>(i);
      GraspEvaluator& evaluator = evaluators[static_cast<std::size_t>(omp_get_thread_num())];
      q_eps[g] = evaluator.evaluate(grasps[g].contacts, std::span(q_w).subspan(g * k, k)).q_eps;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("seconds %.6f\n", seconds);
  }
  double checksum = 0;
  for (double v : q_eps) checksum += v;
  for (double v : q_w)
    if (std::isfinite(v)) checksum += v;
  std::printf("checksum %.17g\n", checksum);
  return 0;
}
