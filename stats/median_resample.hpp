#pragma once
// The ranks of the middle order statistics of one bootstrap resample, drawn without drawing the
// resample: the median's bootstrap costs the same few random numbers per resample for any n.
//
// Why it is exact: a resample's indices are floor(n U_i) for n independent uniforms U_i, and
// floor(n u) is non-decreasing in u, so the resample's (j+1)-th smallest index is floor(n U_(j+1)),
// with U_(j+1) the (j+1)-th smallest of the uniforms. That order statistic is Beta(j + 1, n - j)
// distributed, drawn as X / (X + Y) from X ~ Gamma(j + 1), Y ~ Gamma(n - j) (Marsaglia and
// Tsang's method: one normal by Box-Muller and one uniform per attempt, accepted with
// probability > 0.95 for shape 1 and -> 1 as the shape grows). Given U_(j+1) = u, the other
// n - j - 1 uniforms above it are uniform on (u, 1), so the next order statistic is
// u + (1 - u) (1 - V^(1 / (n - j - 1))) with V uniform: the second middle rank of an even n comes
// from one more uniform, consistent with the first. Exact up to the rounding of the doubles
// (a rank moves only when n u lies within ~1e-16 n of an integer), with glibc's log, cos,
// sqrt and expm1.
//
// Random numbers: Philox4x64-10 (Random123), key (seed, 4), counter (attempt, resample, stream
// id, part) with part 0 for X, 1 for Y and 2 for V; an attempt uses three of the four words.
//
// Small samples (n <= kMedianTableMaxValues) take the ranks from tables of their exact
// distribution instead (MiddleRankSampler, stats/median_rank_table.hpp): one Philox4x64-10 block
// per resample, key (seed, 5), counter (resample, stream id, 0, 0), word 0 for the lower rank and
// word 1 for the upper one, each as a uniform of 53 bits.

#include <cstdint>
#include <optional>

#include "stats/median_rank_table.hpp"

namespace gwsweep {

/// 0-based ranks, in the sorted sample, of the resample's order statistics (n - 1) / 2 and
/// n / 2 (equal for odd n): its median is the midpoint of the sorted values at the two ranks.
struct MiddleRanks {
  std::uint64_t low = 0;
  std::uint64_t high = 0;
};

/// The middle ranks of resample `resample` of a sample of n >= 1 values, by the Gamma draws
/// (any n; the sampler below uses it above kMedianTableMaxValues).
MiddleRanks resample_middle_ranks(std::uint64_t n, std::uint64_t seed, std::uint64_t stream_id,
                                  std::uint32_t resample);

/// The middle ranks of many resamples of one sample size: from MedianRankTable for
/// n <= kMedianTableMaxValues (built once here), else resample_middle_ranks. Immutable after
/// construction, so one sampler serves every thread.
class MiddleRankSampler {
 public:
  explicit MiddleRankSampler(std::uint64_t n);
  MiddleRanks operator()(std::uint64_t seed, std::uint64_t stream_id, std::uint32_t resample) const;

 private:
  std::uint64_t n_;
  std::optional<MedianRankTable> table_;
};

}  // namespace gwsweep
