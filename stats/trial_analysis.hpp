#pragma once
// The statistics of a trials analysis (Ciocarlie et al. 2009 compare grasp-quality metrics between
// the conditions of a human-subject experiment): two levels (conditions) A and B, each a list of
// recorded trials, each trial carrying one or more Monte Carlo replicates (perturbed copies of the
// grasp). Replicates of one trial are NOT independent observations: the unit of resampling and of
// permutation is the trial. Pure functions of their inputs, no file I/O.
//
// Definitions:
// - Statistics (TrialStatistic), of a set of replicate values:
//   mean:            the mean of the finite values; a value of +inf ("not resisted") is excluded
//                    and counted (CompareResult::infinite_a/_b). Undefined when no value is finite.
//   median:          the median of all values, +inf sorting last (so a median can be +inf); for
//                    an even count the mean of the two middle values (+inf if either is), as in
//                    stats/bootstrap.hpp. Always defined.
//   mean_resistance: the mean of r = 1/value over all values, r = 0 for +inf: the well-behaved
//                    scale for a heavy-tailed Q_w. A value <= 0 is an error (std::invalid_argument).
//                    Always defined; estimates and differences are on the r scale.
// - The level statistic pools all replicates of all trials of the level (the mean over all
//   finite replicate values of the level's trials, the median over all its replicate values,
//   ...), so a trial weighs by its number of replicates. With one replicate per trial this is the
//   plain statistic of the trials. (The mean is computed as the sum of per-trial sums over the
//   sum of per-trial counts.)
// - The difference is statistic(B) - statistic(A). It is undefined when either level's statistic
//   is undefined, or when both are +inf (the median: inf - inf). A difference of +-inf (one
//   median +inf) is defined.
// - Bootstrap: the cluster (trial) bootstrap, stratified by level: resample b draws trials_a
//   trials with replacement from A and trials_b from B, each drawn trial bringing all its
//   replicates; the statistic of each resampled level, then the difference. The interval is the
//   percentile interval at `level`: the alpha/2 and 1 - alpha/2 quantiles of the defined
//   differences, with linear interpolation between order statistics (Hyndman-Fan type 7, as in
//   stats/bootstrap.hpp; +-inf endpoints stay infinite). Resamples whose difference is undefined
//   are dropped and counted (resamples_undefined); if more than half are undefined the result is
//   not defined.
// - Permutation test: under H0 the labels A/B of whole trials are exchangeable: permute the labels
//   of the trials (replicates travel with their trial), keeping the level sizes. Monte Carlo:
//   p = (1 + #{|d_perm| >= |d_obs| - 1e-12 max(1, |d_obs|)}) / (1 + D), D the permutations whose
//   difference is defined (all of them, usually). When the number
//   of distinct label assignments C(trials_a + trials_b, trials_a) is <= `permutations`, all are
//   enumerated and p is exact: #{assignments with |d| >= that threshold} / #assignments, the
//   observed assignment included. For an infinite |d_obs| the threshold is +inf. Assignments whose
//   difference is undefined are left out of both counts and counted (permutations_undefined): the
//   test is then conditional on the difference being defined, which is still exact under H0
//   because definedness is a function of the assignment.
// - Random numbers: counter-based, Philox4x64-10 (Random123) as in stats/bootstrap.hpp. Bootstrap
//   resample b, level L (0 = A, 1 = B): key (seed, 2), counter (block, b, L, 0), trial indices by
//   the bootstrap's IndexStream (stats/index_stream.hpp: K indices per 64-bit word). Monte Carlo permutation p: key (seed, 3), counter (block, p, 0, 0), one bounded index
//   per word (Lemire with rejection) for a partial Fisher-Yates shuffle of the pooled trials (A's
//   first, then B's) that picks the smaller level's trials (A's when the sizes are equal).
//   Key words 2 and 3 keep these streams apart from the bootstrap's (key words 0 and 1) under the
//   same seed. Each resample / permutation is a pure function of (seed, its index) and is computed
//   in a fixed order, so results are bit-identical for any thread count (OpenMP over resamples and
//   over permutations; the p-value is an integer count).
// - Undefined results are reported, never as NaN: estimate_a, estimate_b and difference are
//   std::optional (nullopt when undefined); `defined` says whether the inference (ci_low, ci_high,
//   p_value) exists: the difference is defined and at most half of the resamples are undefined.
//   When not defined, ci_low = ci_high = 0, p_value = 1, and `reason` says why.

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gwsweep {

enum class TrialStatistic { mean, median, mean_resistance };

/// "mean", "median", "mean_resistance".
std::string_view trial_statistic_name(TrialStatistic statistic);

/// One trial's replicate values (at least one). NaN and -inf are errors; +inf means "not
/// resisted" (see the file comment for how each statistic treats it).
struct TrialValues {
  std::vector<double> replicates;
};

struct CompareOptions {
  TrialStatistic statistic = TrialStatistic::mean;
  double level = 0.95;               ///< two-sided confidence level, in (0, 1)
  std::size_t resamples = 10000;     ///< bootstrap resamples, in [1, 2^32 - 1]
  std::size_t permutations = 10000;  ///< Monte Carlo permutations, in [1, 2^32 - 1]; also the
                                     ///< largest number of assignments that is enumerated exactly
  std::uint64_t seed = 0;
  int threads = 0;  ///< OpenMP threads; 0 = OpenMP's default. Does not change any number.
};

struct CompareResult {
  TrialStatistic statistic = TrialStatistic::mean;
  double level = 0.95;
  std::size_t trials_a = 0, trials_b = 0;
  std::size_t replicates_a = 0, replicates_b = 0;  ///< all replicate values of the level
  std::size_t infinite_a = 0, infinite_b = 0;      ///< of which +inf (excluded by `mean`)

  std::optional<double> estimate_a;  ///< level statistic of A; nullopt when undefined
  std::optional<double> estimate_b;
  std::optional<double> difference;  ///< estimate_b - estimate_a; nullopt when undefined

  bool defined = false;  ///< the difference is defined and the bootstrap interval exists
  double ci_low = 0.0;   ///< percentile bootstrap interval of the difference (when defined)
  double ci_high = 0.0;
  double p_value = 1.0;  ///< two-sided permutation p-value (when defined)
  std::string reason;    ///< why the result is not defined; empty when defined

  std::size_t resamples = 0;               ///< bootstrap resamples drawn
  std::size_t resamples_undefined = 0;     ///< of which dropped (undefined difference)
  bool permutation_exact = false;          ///< all assignments enumerated
  std::size_t permutations = 0;            ///< assignments evaluated (all of them when exact)
  std::size_t permutations_undefined = 0;  ///< of which left out (undefined difference)
  std::uint64_t seed = 0;

  /// "holds" if defined and the interval excludes 0, "unclear" otherwise.
  std::string verdict() const;
};

/// The pooled statistic of one level (see the file comment); nullopt when undefined (`mean` with
/// no finite value). Throws std::invalid_argument for an empty level, an empty trial, a NaN or
/// -inf value, or (mean_resistance) a value <= 0.
std::optional<double> level_statistic(std::span<const TrialValues> trials,
                                      TrialStatistic statistic);

/// Compares levels A and B: estimates, difference B - A, cluster-bootstrap percentile interval,
/// permutation p-value. Throws std::invalid_argument for bad data (as level_statistic), a level
/// outside (0, 1), resamples or permutations outside [1, 2^32 - 1], or more than 2^32 - 1 trials.
CompareResult compare_levels(std::span<const TrialValues> a, std::span<const TrialValues> b,
                             const CompareOptions& options);

// Contact spread (the paper's Table 1): contacts[t][f] = contact point of finger f in trial t
// (mm). Every trial has the same number of fingers (>= 1), at least one trial, finite coordinates;
// otherwise std::invalid_argument.
struct SpreadResult {
  /// Per finger the RMS 3-D distance of its contacts to their mean, sqrt(mean_t |p - pbar|^2),
  /// then the mean over fingers.
  double rms_3d = 0.0;
  /// rms_axis[k]: per finger the population standard deviation along axis k, averaged over fingers.
  std::array<double, 3> rms_axis = {0.0, 0.0, 0.0};
  std::vector<double> per_finger_rms_3d;  ///< the per-finger values of rms_3d, finger order
};

using ContactPoint = std::array<double, 3>;

SpreadResult contact_spread(const std::vector<std::vector<ContactPoint>>& contacts);

/// The same for any 3-vector type with p[0..2] (Eigen::Vector3d, i.e. kernels' Vec3): stats does
/// not link Eigen, so the points are copied into ContactPoint. A type with size() must have size 3.
template <typename Point>
requires(!std::same_as<Point, ContactPoint> && requires(const Point& p) {
  { p[0] } -> std::convertible_to<double>;
}) SpreadResult contact_spread(const std::vector<std::vector<Point>>& contacts) {
  std::vector<std::vector<ContactPoint>> copy(contacts.size());
  for (std::size_t t = 0; t < contacts.size(); ++t) {
    copy[t].reserve(contacts[t].size());
    for (const Point& p : contacts[t]) {
      if constexpr (requires { p.size(); }) {
        if (p.size() != 3) throw std::invalid_argument("contact_spread: a point is not 3-D");
      }
      copy[t].push_back({double(p[0]), double(p[1]), double(p[2])});
    }
  }
  return contact_spread(copy);
}

}  // namespace gwsweep
