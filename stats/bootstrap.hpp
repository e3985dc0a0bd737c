#pragma once
// Bootstrap confidence intervals (percentile and BCa) for the mean and the median of a sample, and
// for the difference of two independent means. Pure functions of their inputs: resample b of a
// stream draws its random numbers from counter-based generators (Random123, header only) keyed by
// the seed, with (b, stream.id) in the counter, so every replicate is a pure function of
// (seed, stream, b) and the intervals do not depend on the thread count. The resample loop
// (OpenMP) is the file's one parallel loop.
//
// Choices (see docs/summarize.md for the user-facing version):
// - The mean's index draws: Philox4x32-10, one index per 32-bit word by multiply-shift with
//   rejection (Lemire), exactly uniform; 8 Philox blocks at a time in SIMD lanes (AVX-512F or
//   AVX2, bit-identical to the scalar reference): stats/resample_sum.hpp.
// - Percentile interval: the alpha/2 and 1-alpha/2 quantiles of the B replicates, with linear
//   interpolation between order statistics (Hyndman-Fan type 7); +inf endpoints stay +inf.
// - BCa (Efron 1987): z0 = Phi^-1((#{t* < t} + #{t* = t}/2) / B), the tie-corrected proportion
//   (the median of discrete data has many ties with the estimate); acceleration
//   a = sum d^3 / (6 (sum d^2)^1.5) with d the jackknife deviations (theta_bar - theta_(i)).
//   For the mean d_i is proportional to x_i - mean (O(n)); for the median the leave-one-out
//   medians of the sorted sample take at most three distinct values and are computed in O(n)
//   after an O(n log n) sort; for a difference of means d is the empirical influence of each value
//   ((y - mean_B)/n_B and -(x - mean_A)/n_A).
// - Fallbacks, reported in BootstrapInterval::bca_status: all replicates equal (constant data, a
//   single value): both intervals are [t, t] (`degenerate`); the jackknife spread is zero or
//   non-finite (n = 1, +inf values): a = 0, i.e. bias-corrected percentile (`no_acceleration`);
//   z0 infinite (the estimate lies outside all replicates), a non-finite estimate, or an adjusted
//   level that is undefined (1 - a (z0 + z) <= 0): BCa = percentile (`percentile_fallback`).
// - Median of an even number of values: the mean of the two middle values (+inf if either is).
// - Speed: the mean sums n drawn values per replicate (16 partial sums in a fixed order). The
//   median draws no indices: the ranks of the resample's middle order statistics are drawn
//   directly (a Beta order statistic of uniforms, from two Gamma variates; about 3 Philox calls
//   per replicate for any n): stats/median_resample.hpp. (Before: a conditional binomial per
//   level of a binary split of the ranks, ~17 per replicate at n = 10^5, each with 3 lgamma, 2 log
//   and an exp; slower per value than the mean for small samples.)
// - Reproducibility: a replicate depends only on (seed, stream, b) and is computed in a fixed
//   order, so intervals are bit-identical for any thread count and instruction set. The median's
//   draws use log, cos, sqrt and expm1, so another libm could in principle move a rank whose
//   n u lies within ~1e-16 n of an integer.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace gwsweep {

enum class BootstrapStatistic { mean, median };

/// How the BCa interval was obtained (see the file comment).
enum class BcaStatus { ok, no_acceleration, percentile_fallback, degenerate };

/// "ok", "no_acceleration", "percentile_fallback", "degenerate".
std::string_view bca_status_name(BcaStatus status);

struct BootstrapOptions {
  std::size_t resamples = 10000;  ///< B >= 1 (the CLI asks for at least 100)
  double level = 0.95;            ///< two-sided confidence level, in (0, 1)
  std::uint64_t seed = 0;
  int threads = 0;  ///< OpenMP threads for the resample loop; 0 = OpenMP's default
};

/// Which counter stream a bootstrap uses: 64 bits of the Philox counter. Different ids give
/// independent resamples under the same seed.
struct BootstrapStream {
  std::uint64_t id = 0;
};

/// The stream of a named quantity (summarize: the group's values, the metric and the role), so
/// that an interval follows what is resampled, not where it stands in a table: a 64-bit FNV-1a
/// hash of `identity`.
BootstrapStream bootstrap_stream(std::string_view identity);

struct ConfidenceInterval {
  double lower = 0.0;
  double upper = 0.0;
  friend bool operator==(const ConfidenceInterval&, const ConfidenceInterval&) = default;
};

struct BootstrapInterval {
  double estimate = 0.0;  ///< the statistic on the original sample(s)
  ConfidenceInterval percentile;
  ConfidenceInterval bca;
  double z0 = 0.0;            ///< BCa bias correction (0 when not computed)
  double acceleration = 0.0;  ///< BCa acceleration (0 when not computed)
  BcaStatus bca_status = BcaStatus::ok;
};

/// Mean of `values`, summed as deviations from the first value and that value added back (all
/// equal values give exactly that value). Precondition: non-empty.
double sample_mean(std::span<const double> values);
/// Median of `values` (mean of the two middle values for even n; may be +inf). Precondition:
/// non-empty, no NaN.
double sample_median(std::span<const double> values);

/// The B bootstrap replicates of `statistic`, replicate b at index b (not sorted). The mean needs
/// finite values; the median accepts +-inf. Throws std::invalid_argument for an empty sample, a
/// NaN (or, for the mean, an infinite value), more than 2^32 - 1 values, or resamples == 0.
std::vector<double> bootstrap_replicates(std::span<const double> values,
                                         BootstrapStatistic statistic,
                                         const BootstrapOptions& options, BootstrapStream stream);

/// Percentile and BCa intervals of `statistic` over `values`. Preconditions and errors as for
/// bootstrap_replicates, plus std::invalid_argument for a level outside (0, 1).
BootstrapInterval bootstrap_interval(std::span<const double> values, BootstrapStatistic statistic,
                                     const BootstrapOptions& options, BootstrapStream stream);

/// One interval of a batch: `values` must outlive the call; `context` (e.g. "metric 'q_eps'")
/// prefixes the message of an error from this job.
struct BootstrapJob {
  std::span<const double> values;
  BootstrapStatistic statistic = BootstrapStatistic::mean;
  BootstrapStream stream;
  std::string_view context;
};

/// bootstrap_interval of every job, result k for job k, bit for bit what one call per job gives.
/// Samples under 2^16 values are run a whole job per thread (one parallel loop over the jobs,
/// none over their resamples: many small groups would otherwise pay a thread team's start and
/// barrier per interval), larger ones one at a time with the resample loop in parallel. Errors:
/// the first failing job's, in job order, as std::invalid_argument "CONTEXT: message".
std::vector<BootstrapInterval> bootstrap_intervals(std::span<const BootstrapJob> jobs,
                                                   const BootstrapOptions& options);

/// Percentile and BCa intervals of mean(b) - mean(a), resampling a and b independently (each from
/// its own stream). Both samples non-empty and finite; errors as for bootstrap_interval.
BootstrapInterval bootstrap_mean_difference(std::span<const double> a, std::span<const double> b,
                                            const BootstrapOptions& options,
                                            BootstrapStream stream_a, BootstrapStream stream_b);

/// The standard normal distribution function and its inverse (p in (0, 1); +-inf at 0 and 1).
double normal_cdf(double z);
double normal_quantile(double p);

}  // namespace gwsweep
