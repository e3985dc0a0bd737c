#pragma once
// The exact bootstrap distribution of a small sample's middle ranks, as tables built once per
// sample size, so that the median's resamples of small groups cost two uniforms and two binary
// searches each, with no logarithm, cosine or square root per draw (the Gamma draws of
// stats/median_resample.cpp cost ~0.17 us per resample, which for 200 values was more per value
// than the mean's whole resample).
//
// A resample draws n indices uniformly from the n ranks of the sorted sample. Let N(r) be how many
// land on ranks 0..r (Binomial(n, (r + 1) / n)) and k = (n - 1) / 2 + 1 the 1-based order of the
// lower middle rank `low`. Then:
// - P(low <= r) = P(N(r) >= k): the table low_at_most, searched with one uniform.
// - For even n, the upper middle rank `high` is the order statistic k + 1. Given low = l, for
//   b >= l: P(high > b | low = l) = P(N(l) = k, N(l - 1) < k, no index in (l, b]) / P(low = l)
//   = above_l * T[b] / T[l], with T[b] = (1 - (b + 1) / n)^(n - k) and
//   above_l = P(high > l | low = l) = pmf_k(n, p_l) (1 - (l / (l + 1))^k) / P(low = l).
//   One more uniform w gives high = l when w >= above_l, else the first b > l with
//   T[b] <= w T[l] / above_l (T decreases to T[n - 1] = 0).
// Exact up to the rounding of the doubles in the tables (binomial tails summed from the term
// nearest the mode outwards, relative error ~1e-15; tail probabilities below ~1e-300 are 0).

#include <cstdint>
#include <vector>

namespace gwsweep {

/// Largest sample size that gets tables (building one costs ~n sqrt(n) operations).
inline constexpr std::uint64_t kMedianTableMaxValues = 1024;

class MedianRankTable {
 public:
  /// Tables for a sample of n values, 1 <= n <= kMedianTableMaxValues.
  explicit MedianRankTable(std::uint64_t n);

  std::uint64_t size() const { return n_; }

  /// The lower middle rank of the resample whose uniform (in [0, 1)) is u.
  std::uint64_t low(double u) const;
  /// The upper middle rank given low = l and a second uniform w in [0, 1) (l itself for odd n).
  std::uint64_t high(std::uint64_t l, double w) const;

  /// P(low <= r), as tabled.
  double low_at_most(std::uint64_t r) const { return low_at_most_[r]; }
  /// P(high > b | low = l) for b >= l, as tabled (0 for odd n).
  double high_above(std::uint64_t l, std::uint64_t b) const;

 private:
  std::uint64_t n_;
  std::vector<double> low_at_most_;  ///< P(low <= r), non-decreasing, last entry 1
  /// guide_[i]: the first r with low_at_most_[r] > i / n, i = 0..n-1: where low()'s search
  /// starts for a u in bucket i, so that it takes a step or two instead of a binary search.
  std::vector<std::uint32_t> guide_;
  std::vector<double> above_;        ///< even n: P(high > l | low = l)
  std::vector<double> scale_;        ///< even n: T[l] / above_l (0 where above_l is 0)
  std::vector<double> tail_;         ///< even n: T[b], decreasing to 0
};

}  // namespace gwsweep
