// Bootstrap speed: 10,000 resamples of 100,000 values (issue 19: summarize under a second on 2
// cores), for the mean and the median, on 1 and 2 threads; 200 groups of 200 values (small groups
// must cost no more per value); and, beside each, the resampling as it was before issue 19
// (bench/bootstrap_baseline.*), one thread. Items are resampled values (B * n).
// Results and the command: results/summarize-benchmarks.md.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "bench/bootstrap_baseline.hpp"
#include "stats/bootstrap.hpp"
#include "stats/median_resample.hpp"
#include "stats/resample_sum.hpp"

namespace {

constexpr std::size_t kValues = 100000;
constexpr std::size_t kResamples = 10000;
constexpr std::uint64_t kDataSeed = 20261213;
constexpr std::size_t kSmallGroups = 200;
constexpr std::size_t kSmallGroupValues = 200;

// Q-like data: lognormal, with a few ties from rounding, fixed seed.
std::vector<double> lognormal_values(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::lognormal_distribution<double> lognormal(0.0, 0.75);
  std::vector<double> v(n);
  for (double& x : v) x = std::round(lognormal(engine) * 1e4) / 1e4;
  return v;
}

const std::vector<double>& sample() {
  static const std::vector<double> values = lognormal_values(kValues, kDataSeed);
  return values;
}

const std::vector<std::vector<double>>& small_groups() {
  static const std::vector<std::vector<double>> groups = [] {
    std::vector<std::vector<double>> g;
    for (std::size_t i = 0; i < kSmallGroups; ++i)
      g.push_back(lognormal_values(kSmallGroupValues, kDataSeed + 1 + i));
    return g;
  }();
  return groups;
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

// Both intervals (mean and median) of 200 groups of 200 values: what summarize does per metric for
// small groups. Items: resampled values of both statistics (2 * B * n per group).
void BM_SmallGroupsMeanAndMedian(benchmark::State& state) {
  gwsweep::BootstrapOptions options;
  options.resamples = kResamples;
  options.seed = 7;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    for (std::size_t g = 0; g < kSmallGroups; ++g) {
      for (auto statistic :
           {gwsweep::BootstrapStatistic::mean, gwsweep::BootstrapStatistic::median})
        benchmark::DoNotOptimize(
            gwsweep::bootstrap_interval(small_groups()[g], statistic, options, {g}));
    }
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) *
                          std::int64_t(2 * kSmallGroups * kSmallGroupValues * kResamples));
  state.counters["threads"] = double(options.threads);
}

// The replicates alone, one thread, new against old (Arg 0: the fast path, 1: the baseline), for
// the mean of n values and the median's rank(s) of n values (Arg n). Items: B * n.
void BM_MeanReplicates(benchmark::State& state) {
  const std::vector<double> values = lognormal_values(std::size_t(state.range(1)), kDataSeed);
  const std::size_t resamples = values.size() >= kValues ? 1000 : kResamples;
  for (auto _ : state) {
    double total = 0.0;
    for (std::uint32_t b = 0; b < resamples; ++b) {
      total += state.range(0) == 0 ? gwsweep::resample_sum(values, 7, 0, b) / double(values.size())
                                   : gwsweep::bench::baseline_mean_replicate(values, 7, b);
    }
    benchmark::DoNotOptimize(total);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) *
                          std::int64_t(values.size() * resamples));
}

void BM_MedianRanks(benchmark::State& state) {
  const auto n = std::uint64_t(state.range(1));
  for (auto _ : state) {
    std::uint64_t total = 0;
    for (std::uint32_t b = 0; b < kResamples; ++b) {
      if (state.range(0) == 0) {
        const gwsweep::MiddleRanks r = gwsweep::resample_middle_ranks(n, 7, 0, b);
        total += r.low + r.high;
      } else {
        total += gwsweep::bench::baseline_median_rank(n, (n - 1) / 2, 7, b);
        if (n % 2 == 0) total += gwsweep::bench::baseline_median_rank(n, n / 2, 7, b);
      }
    }
    benchmark::DoNotOptimize(total);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n * kResamples));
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
BENCHMARK(BM_SmallGroupsMeanAndMedian)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_MeanReplicates)
    ->ArgNames({"baseline", "n"})
    ->Args({0, 100000})
    ->Args({1, 100000})
    ->Args({0, 200})
    ->Args({1, 200})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MedianRanks)
    ->ArgNames({"baseline", "n"})
    ->Args({0, 100000})
    ->Args({1, 100000})
    ->Args({0, 200})
    ->Args({1, 200})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MedianNthElementBaseline)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
