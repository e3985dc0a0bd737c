#pragma once
// Bootstrap confidence intervals (percentile and BCa) for the mean and the median of a sample, and
// for the difference of two independent means. Pure functions of their inputs: resample b of a
// stream draws its random numbers from a counter-based generator (Random123 Philox4x64-10, header
// only) with key (seed, 0) and counter (block, b, stream.group, stream.metric) for the mean's
// indices, key (seed, 1) and counter (tree node, b, group, metric) for the median's binomials, so
// every replicate is a pure function of (seed, group, metric, b) and the intervals do not depend
// on the thread count. The resample loop (OpenMP) is the file's one parallel loop.
//
// Choices (see docs/summarize.md for the user-facing version):
// - Index draws: each 64-bit Philox word gives 3 indices in [0, n) (2 when n > 2^21) by batched
//   multiply-shift with rejection (Lemire), which is exactly uniform; rejections are rare and
//   consume further words of the same stream. (Philox4x64 gives 12 indices per call against 4 for
//   Philox4x32 with one 32-bit word per index: 2.7x less generator time, measured.)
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
// - Speed: the mean sums n drawn values per replicate (four partial sums in a fixed order). The
//   median draws no indices: a resample is a multinomial count per rank of the sorted sample, and
//   the rank of the middle order statistic is found by splitting the ranks in halves with one
//   conditional binomial per level (about log2(n) draws per replicate, each binomial by exact
//   inversion from its mode); see MedianResampler in bootstrap.cpp.
// - Reproducibility: a replicate depends only on (seed, stream, b) and is computed in a fixed
//   order, so intervals are bit-identical for any thread count. The median's binomials use
//   lgamma, so another libm could in principle move a draw that lies within ~1e-10 of a boundary.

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

/// Which counter stream a bootstrap uses: two 32-bit words of the Philox counter. Different
/// (group, metric) pairs give independent resamples under the same seed.
struct BootstrapStream {
  std::uint32_t group = 0;
  std::uint32_t metric = 0;
};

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

/// Percentile and BCa intervals of mean(b) - mean(a), resampling a and b independently (each from
/// its own stream). Both samples non-empty and finite; errors as for bootstrap_interval.
BootstrapInterval bootstrap_mean_difference(std::span<const double> a, std::span<const double> b,
                                            const BootstrapOptions& options,
                                            BootstrapStream stream_a, BootstrapStream stream_b);

/// The standard normal distribution function and its inverse (p in (0, 1); +-inf at 0 and 1).
double normal_cdf(double z);
double normal_quantile(double p);

}  // namespace gwsweep
