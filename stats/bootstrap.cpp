#include "stats/bootstrap.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "parallel/first_error.hpp"
#include "stats/median_resample.hpp"
#include "stats/quantile.hpp"
#include "stats/resample_sum.hpp"

namespace gwsweep {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxValues = std::numeric_limits<std::uint32_t>::max();
void check_resamples(const BootstrapOptions& options) {
  if (options.resamples == 0 || options.resamples > kMaxValues) {
    throw std::invalid_argument(
        "bootstrap: the number of resamples must be in [1, 2^32 - 1], not " +
        std::to_string(options.resamples));
  }
}

void check_options(const BootstrapOptions& options) {
  check_resamples(options);
  if (!(options.level > 0.0 && options.level < 1.0)) {
    throw std::invalid_argument("bootstrap: the confidence level must be in (0, 1), not " +
                                std::to_string(options.level));
  }
}

void check_sample(std::span<const double> values, BootstrapStatistic statistic) {
  if (values.empty()) throw std::invalid_argument("bootstrap: empty sample");
  if (values.size() > kMaxValues)
    throw std::invalid_argument("bootstrap: more than 2^32 - 1 values");
  bool minus_inf = false, plus_inf = false;
  for (double v : values) {
    if (std::isnan(v)) throw std::invalid_argument("bootstrap: NaN in the sample");
    minus_inf |= v == -kInf;
    plus_inf |= v == kInf;
  }
  if (statistic == BootstrapStatistic::mean && (minus_inf || plus_inf)) {
    throw std::invalid_argument("bootstrap: the mean needs finite values");
  }
  if (minus_inf && plus_inf) {
    throw std::invalid_argument("bootstrap: a sample holding both -inf and +inf has no median");
  }
}

// The one parallel loop: out[b] = replicate(b). Each replicate depends only on b, so the result
// is the same for any thread count and schedule.
template <typename Replicate>
std::vector<double> parallel_replicates(std::size_t resamples, int threads, Replicate replicate) {
  std::vector<double> out(resamples);
  const int team = threads > 0 ? threads : omp_get_max_threads();
  if (team == 1) {  // no thread team (bootstrap_intervals runs small jobs one per thread)
    for (std::size_t b = 0; b < resamples; ++b) out[b] = replicate(static_cast<std::uint32_t>(b));
    return out;
  }
  const auto count = static_cast<std::int64_t>(resamples);
  FirstError error;  // exceptions never leave the parallel region
#pragma omp parallel for num_threads(team) schedule(static)
  for (std::int64_t b = 0; b < count; ++b) {
    if (error.any()) continue;
    run_keeping_errors(error, static_cast<std::size_t>(b), [&] {
      out[static_cast<std::size_t>(b)] = replicate(static_cast<std::uint32_t>(b));
    });
  }
  error.rethrow_if_any();
  return out;
}

// Values as deviations from their first one. Means are summed on this scale and the origin added
// back: a group whose values are all equal then has exactly that mean, sd 0 and the interval
// [value, value] (summing the raw values left the mean off in its last digits and the interval
// excluding its own estimate), and nearby values lose less to cancellation.
struct Deviations {
  double origin = 0.0;
  std::vector<double> values;
};

Deviations deviations_of(std::span<const double> values) {
  Deviations d;
  d.origin = values.empty() ? 0.0 : values.front();
  d.values.reserve(values.size());
  for (double v : values) d.values.push_back(v - d.origin);
  return d;
}

// Mean of one resample of `values` (stats/resample_sum.hpp: the index stream and the fixed order
// of the additions, so the result does not depend on threads or on the instruction set).
double mean_replicate(std::span<const double> values, std::uint64_t seed, BootstrapStream stream,
                      std::uint32_t b) {
  return resample_sum(values, seed, stream.id, b) / double(values.size());
}

// The median of one resample from the ranks of its middle order statistics, drawn directly
// (stats/median_resample.hpp): a few random numbers per resample, whatever n.
double median_replicate(std::span<const double> sorted, const MiddleRankSampler& sampler,
                        std::uint64_t seed, BootstrapStream stream, std::uint32_t b) {
  const MiddleRanks ranks = sampler(seed, stream.id, b);
  return midpoint(sorted[ranks.low], sorted[ranks.high]);
}

// Efron's acceleration from jackknife (or influence) deviations d; false when it is undefined
// (zero spread or non-finite deviations), in which case a = 0.
bool acceleration_from(const std::vector<double>& deviations, double& a) {
  double s2 = 0.0, s3 = 0.0;
  for (double d : deviations) {
    s2 += d * d;
    s3 += d * d * d;
  }
  a = 0.0;
  if (!std::isfinite(s2) || !std::isfinite(s3) || s2 <= 0.0) return false;
  a = s3 / (6.0 * std::pow(s2, 1.5));
  return std::isfinite(a) ? true : (a = 0.0, false);
}

// Deviations theta_bar - theta_(i) of jackknife values; empty if any is non-finite.
std::vector<double> jackknife_deviations(const std::vector<double>& theta) {
  double sum = 0.0;
  for (double t : theta) {
    if (!std::isfinite(t)) return {};
    sum += t;
  }
  const double mean = sum / double(theta.size());
  std::vector<double> d(theta.size());
  for (std::size_t i = 0; i < theta.size(); ++i) d[i] = mean - theta[i];
  return d;
}

bool mean_acceleration(std::span<const double> values, double& a) {
  // theta_bar - theta_(i) = (x_i - mean) / (n - 1); the positive factor cancels in a.
  if (values.size() < 2) return (a = 0.0, false);
  const double mean = sample_mean(values);
  std::vector<double> d(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) d[i] = values[i] - mean;
  return acceleration_from(d, a);
}

// Leave-one-out medians of the sorted sample, O(n): removing rank i shifts the ranks above it.
bool median_acceleration(std::span<const double> sorted, double& a) {
  const std::size_t n = sorted.size();
  if (n < 2) return (a = 0.0, false);
  const std::size_t m = n - 1;
  std::vector<double> theta(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto at = [&](std::size_t j) { return j < i ? sorted[j] : sorted[j + 1]; };
    theta[i] = (m % 2 == 1) ? at(m / 2) : midpoint(at(m / 2 - 1), at(m / 2));
  }
  const std::vector<double> d = jackknife_deviations(theta);
  if (d.empty()) return (a = 0.0, false);
  return acceleration_from(d, a);
}

// Percentile and BCa intervals from the replicates, the estimate and the acceleration. The
// replicates are not sorted: one pass counts what BCa needs, then only the order statistics the
// four quantiles read are selected (a sort of 10^4 replicates per interval was a fifth of the
// time for many small groups); the quantiles are the sorted vector's, bit for bit.
BootstrapInterval intervals(std::vector<double> replicates, double estimate, double a,
                            bool acceleration_ok, double level) {
  const double alpha = 1.0 - level;
  const std::size_t count = replicates.size();
  double lowest = replicates.front(), highest = replicates.front();
  std::size_t below = 0, ties = 0;
  for (double r : replicates) {
    lowest = std::min(lowest, r);
    highest = std::max(highest, r);
    below += r < estimate;
    ties += r == estimate;
  }
  const double p_pct[2] = {alpha / 2, 1 - alpha / 2};
  // BCa's levels, when defined (else BCa = percentile, status as set here).
  BootstrapInterval result;
  result.estimate = estimate;
  bool bca = false;
  double adjusted[2] = {0.0, 0.0};
  double z0 = 0.0;
  if (lowest == highest) {
    result.bca_status = BcaStatus::degenerate;
  } else {
    result.bca_status = BcaStatus::percentile_fallback;
    const double p0 = (double(below) + 0.5 * double(ties)) / double(count);
    if (std::isfinite(estimate) && p0 > 0.0 && p0 < 1.0) {
      z0 = normal_quantile(p0);
      bca = true;
      for (int k = 0; k < 2 && bca; ++k) {
        const double w = z0 + normal_quantile(p_pct[k]);
        const double denominator = 1.0 - a * w;
        bca = denominator > 0.0;
        if (bca) adjusted[k] = normal_cdf(z0 + w / denominator);
      }
    }
  }
  std::vector<std::size_t> ranks;
  for (int k = 0; k < (bca ? 4 : 2); ++k) {
    const std::size_t lo = quantile_low_rank(count, k < 2 ? p_pct[k] : adjusted[k - 2]);
    ranks.push_back(lo);
    ranks.push_back(std::min(lo + 1, count - 1));
  }
  select_ranks(replicates, ranks);
  result.percentile = {quantile(replicates, p_pct[0]), quantile(replicates, p_pct[1])};
  result.bca = result.percentile;
  if (!bca) return result;
  result.bca = {quantile(replicates, adjusted[0]), quantile(replicates, adjusted[1])};
  result.z0 = z0;
  result.acceleration = a;
  result.bca_status = acceleration_ok ? BcaStatus::ok : BcaStatus::no_acceleration;
  return result;
}

std::vector<double> sorted_copy(std::span<const double> values) {
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

std::vector<double> median_replicates(std::span<const double> sorted,
                                      const BootstrapOptions& options, BootstrapStream stream) {
  const MiddleRankSampler sampler(sorted.size());  // small samples: tables built once, here
  return parallel_replicates(options.resamples, options.threads, [&](std::uint32_t b) {
    return median_replicate(sorted, sampler, options.seed, stream, b);
  });
}

}  // namespace

std::string_view bca_status_name(BcaStatus status) {
  switch (status) {
    case BcaStatus::ok:
      return "ok";
    case BcaStatus::no_acceleration:
      return "no_acceleration";
    case BcaStatus::percentile_fallback:
      return "percentile_fallback";
    case BcaStatus::degenerate:
      return "degenerate";
  }
  return "unknown";
}

BootstrapStream bootstrap_stream(std::string_view identity) {
  // FNV-1a, 64 bits: any fixed injective-in-practice map will do, since Philox turns distinct
  // counters into independent words; a collision only makes two intervals share resamples.
  std::uint64_t hash = 0xcbf29ce484222325u;
  for (const char c : identity) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3u;
  }
  return {hash};
}

double sample_mean(std::span<const double> values) {
  // Summed as deviations from the first value (see Deviations).
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double origin = values.front();
  double sum = 0.0;
  for (double v : values) sum += v - origin;
  return origin + sum / double(values.size());
}

double sample_median(std::span<const double> values) {
  std::vector<double> copy(values.begin(), values.end());
  const std::size_t n = copy.size();
  auto upper = copy.begin() + std::ptrdiff_t(n / 2);
  std::nth_element(copy.begin(), upper, copy.end());
  if (n % 2 == 1) return *upper;
  const double high = *upper;
  const double low = *std::max_element(copy.begin(), upper);
  return midpoint(low, high);
}

std::vector<double> bootstrap_replicates(std::span<const double> values,
                                         BootstrapStatistic statistic,
                                         const BootstrapOptions& options, BootstrapStream stream) {
  check_sample(values, statistic);
  check_resamples(options);
  if (statistic == BootstrapStatistic::median) {
    const std::vector<double> sorted = sorted_copy(values);
    return median_replicates(sorted, options, stream);
  }
  const Deviations d = deviations_of(values);
  return parallel_replicates(options.resamples, options.threads, [&](std::uint32_t b) {
    return d.origin + mean_replicate(d.values, options.seed, stream, b);
  });
}

BootstrapInterval bootstrap_interval(std::span<const double> values, BootstrapStatistic statistic,
                                     const BootstrapOptions& options, BootstrapStream stream) {
  check_options(options);
  check_sample(values, statistic);
  double a = 0.0;
  if (statistic == BootstrapStatistic::median) {
    const std::vector<double> sorted = sorted_copy(values);
    const bool ok = median_acceleration(sorted, a);
    const std::size_t n = sorted.size();
    const double estimate = midpoint(sorted[(n - 1) / 2], sorted[n / 2]);
    return intervals(median_replicates(sorted, options, stream), estimate, a, ok, options.level);
  }
  const bool ok = mean_acceleration(values, a);
  return intervals(bootstrap_replicates(values, statistic, options, stream), sample_mean(values), a,
                   ok, options.level);
}

std::vector<BootstrapInterval> bootstrap_intervals(std::span<const BootstrapJob> jobs,
                                                   const BootstrapOptions& options) {
  // Below this many values a job runs on one thread (see the header).
  constexpr std::size_t kSmallJobValues = std::size_t{1} << 16;
  std::vector<BootstrapInterval> results(jobs.size());
  FirstError error;
  auto run = [&](std::size_t k, const BootstrapOptions& job_options) {
    run_keeping_errors(error, k, [&] {
      try {
        results[k] =
            bootstrap_interval(jobs[k].values, jobs[k].statistic, job_options, jobs[k].stream);
      } catch (const std::invalid_argument& e) {
        if (jobs[k].context.empty()) throw;
        throw std::invalid_argument(std::string(jobs[k].context) + ": " + e.what());
      }
    });
  };
  std::vector<std::size_t> small;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (jobs[k].values.size() < kSmallJobValues) {
      small.push_back(k);
    } else {
      run(k, options);
    }
  }
  BootstrapOptions one_thread = options;
  one_thread.threads = 1;
  const int team = options.threads > 0 ? options.threads : omp_get_max_threads();
  const auto count = static_cast<std::int64_t>(small.size());
  // Every job runs (none is skipped after an error), so the error kept is the first in job order.
#pragma omp parallel for num_threads(team) schedule(dynamic)
  for (std::int64_t i = 0; i < count; ++i) run(small[static_cast<std::size_t>(i)], one_thread);
  error.rethrow_if_any();
  return results;
}

BootstrapInterval bootstrap_mean_difference(std::span<const double> a, std::span<const double> b,
                                            const BootstrapOptions& options,
                                            BootstrapStream stream_a, BootstrapStream stream_b) {
  check_options(options);
  check_sample(a, BootstrapStatistic::mean);
  check_sample(b, BootstrapStatistic::mean);
  const Deviations da = deviations_of(a), db = deviations_of(b);
  const std::vector<double> reps =
      parallel_replicates(options.resamples, options.threads, [&](std::uint32_t r) {
        return (db.origin + mean_replicate(db.values, options.seed, stream_b, r)) -
               (da.origin + mean_replicate(da.values, options.seed, stream_a, r));
      });
  // Empirical influence of each value on mean(b) - mean(a).
  const double mean_a = sample_mean(a), mean_b = sample_mean(b);
  std::vector<double> influence;
  influence.reserve(a.size() + b.size());
  for (double x : a) influence.push_back(-(x - mean_a) / double(a.size()));
  for (double y : b) influence.push_back((y - mean_b) / double(b.size()));
  // acceleration_from expects theta_bar - theta_(i), which has the sign of the influence.
  double acc = 0.0;
  const bool ok = acceleration_from(influence, acc);
  return intervals(reps, mean_b - mean_a, acc, ok, options.level);
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normal_quantile(double p) {
  if (!(p > 0.0)) return -kInf;
  if (!(p < 1.0)) return kInf;
  // Bisection on the distribution function: slow but exact to the last bit, and called only a few
  // times per interval.
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (normal_cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace gwsweep
