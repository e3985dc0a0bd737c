// Bootstrap speed: 10,000 resamples of 100,000 values (the target of issue 6: under a second on
// 2 cores), for the mean and the median, on 1 and 2 threads. Items are resampled values (B * n).
// Results and the command: results/bootstrap-benchmarks.md.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "stats/bootstrap.hpp"

namespace {

constexpr std::size_t kValues = 100000;
constexpr std::size_t kResamples = 10000;
constexpr std::uint64_t kDataSeed = 20261213;

// Q-like data: lognormal, with a few ties from rounding, fixed seed.
const std::vector<double>& sample() {
  static const std::vector<double> values = [] {
    std::mt19937_64 engine(kDataSeed);
    std::lognormal_distribution<double> lognormal(0.0, 0.75);
    std::vector<double> v(kValues);
    for (double& x : v) x = std::round(lognormal(engine) * 1e4) / 1e4;
    return v;
  }();
  return values;
}

void run(benchmark::State& state, gwsweep::BootstrapStatistic statistic) {
  gwsweep::BootstrapOptions options;
  options.resamples = kResamples;
  options.seed = 7;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const gwsweep::BootstrapInterval interval =
        gwsweep::bootstrap_interval(sample(), statistic, options, {0});
    benchmark::DoNotOptimize(interval);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(kValues * kResamples));
  state.counters["threads"] = double(options.threads);
}

void BM_BootstrapMean(benchmark::State& state) { run(state, gwsweep::BootstrapStatistic::mean); }
void BM_BootstrapMedian(benchmark::State& state) {
  run(state, gwsweep::BootstrapStatistic::median);
}

// Baseline beside the fast path: the median of each resample by copying it and nth_element
// (a selection algorithm per resample), 1 thread, 100 resamples only (~280x slower per resample
// than the binomial-splitting median of bootstrap.cpp).
void BM_MedianNthElementBaseline(benchmark::State& state) {
  const std::vector<double>& values = sample();
  std::mt19937_64 engine(1);
  std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
  std::vector<double> resample(values.size());
  for (auto _ : state) {
    for (int b = 0; b < 100; ++b) {
      for (double& x : resample) x = values[pick(engine)];
      std::nth_element(resample.begin(), resample.begin() + std::ptrdiff_t(kValues / 2),
                       resample.end());
      benchmark::DoNotOptimize(resample[kValues / 2]);
    }
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(kValues * 100));
}

}  // namespace

BENCHMARK(BM_BootstrapMean)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BootstrapMedian)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MedianNthElementBaseline)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
