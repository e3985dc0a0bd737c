// Where `gwsweep eval`'s time goes on a grasps CSV, per grasp: parsing the CSV, the kernel
// (evaluation), formatting the rows, and the whole pipeline on 1 and 2 threads. The issue's
// target is parse + format <= 25% of the kernel's time (the ratio is printed by
// bench/tools/eval_before_after.sh from these counters; see results/end-to-end.md).
//
// The input is the benchmark's own: random tripods on a sphere of radius 40 mm with inward
// normals, 17 significant digits per number (as a file written by another program would have),
// four disturbances, projection space (fz, tx, ty), no facet count: the 3-D case of the issue.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "engine/formats/eval_table.hpp"
#include "engine/formats/grasp_csv.hpp"
#include "io/durable_file.hpp"
#include "jobs/eval_pipeline.hpp"

namespace gwsweep {
namespace {

constexpr int kGrasps = 20000;

const std::string& tripods_csv() {
  static const std::string csv = [] {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::string text = "grasp,x,y,z,nx,ny,nz\n";
    char line[256];
    for (int g = 0; g < kGrasps; ++g)
      for (int c = 0; c < 3; ++c) {
        Vec3 u(gauss(rng), gauss(rng), gauss(rng));
        u.normalize();
        std::snprintf(line, sizeof line, "g%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", g,
                      40 * u.x(), 40 * u.y(), 40 * u.z(), -u.x(), -u.y(), -u.z());
        text += line;
      }
    return text;
  }();
  return csv;
}

EvalPipelineModel tripod_model() {
  EvalPipelineModel model;
  model.eval.frame.torque_scale = 40.0;
  model.eval.space.kind = SpaceKind::projection;
  model.eval.quality.count_facets = false;
  model.disturbances = {Disturbance{"0", Vec3(0, 0, -9.81), Vec3::Zero()},
                        Disturbance{"1", Vec3(0, 0, -9.81), Vec3(100, 0, 0)},
                        Disturbance{"2", Vec3(0, 0, -9.81), Vec3(0, 100, 0)},
                        Disturbance{"3", Vec3(0, 0, -9.81), Vec3(-100, -100, 0)}};
  model.layout = indexed_layout(model.disturbances.size());
  return model;
}

std::vector<GraspRecord> parsed_grasps() {
  std::istringstream in(tripods_csv());
  return parse_grasps_csv(in, "bench.csv", 0.5);
}

// items_per_second is grasps per second (of CPU time, or of real time for the pipeline).
void per_grasp(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kGrasps);
}

void BM_Parse(benchmark::State& state) {
  std::vector<GraspRecord> block(4096);
  for (auto _ : state) {
    std::istringstream in(tripods_csv());
    GraspCsvReader reader(in, "bench.csv", 0.5);
    std::size_t total = 0;
    while (const std::size_t n = reader.read(block)) total += n;
    benchmark::DoNotOptimize(total);
  }
  per_grasp(state);
}
BENCHMARK(BM_Parse)->Unit(benchmark::kMillisecond);

void BM_Kernel(benchmark::State& state) {
  const std::vector<GraspRecord> grasps = parsed_grasps();
  const EvalPipelineModel model = tripod_model();
  GraspEvaluator evaluator(model.eval, model.disturbances);
  std::vector<double> q_w(model.disturbances.size());
  for (auto _ : state) {
    for (const GraspRecord& grasp : grasps) {
      benchmark::DoNotOptimize(evaluator.evaluate(grasp.contacts, q_w));
    }
  }
  per_grasp(state);
}
BENCHMARK(BM_Kernel)->Unit(benchmark::kMillisecond);

void BM_Format(benchmark::State& state) {
  const std::vector<GraspRecord> grasps = parsed_grasps();
  const EvalPipelineModel model = tripod_model();
  GraspEvaluator evaluator(model.eval, model.disturbances);
  std::vector<EvalRow> rows(grasps.size());
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    rows[i].grasp = grasps[i].id;
    rows[i].q_w.resize(model.disturbances.size());
    rows[i].quality = evaluator.evaluate(grasps[i].contacts, rows[i].q_w);
  }
  std::string text;
  for (auto _ : state) {
    text.clear();
    for (const EvalRow& row : rows) append_eval_row(text, row, model.layout);
    benchmark::DoNotOptimize(text.data());
  }
  per_grasp(state);
}
BENCHMARK(BM_Format)->Unit(benchmark::kMillisecond);

// The whole pipeline (parse, evaluate, format, write to /dev/null) on state.range(0) threads.
void BM_Pipeline(benchmark::State& state) {
  const EvalPipelineModel model = tripod_model();
  EvalPipelineOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    std::istringstream in(tripods_csv());
    GraspCsvReader reader(in, "bench.csv", 0.5);
    PartialFile out(OutputTarget{OutputKind::stream, "/dev/null", "/dev/null"});
    benchmark::DoNotOptimize(evaluate_grasps_csv(reader, model, out, options));
    out.commit();
  }
  per_grasp(state);
}
BENCHMARK(BM_Pipeline)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace gwsweep

BENCHMARK_MAIN();
