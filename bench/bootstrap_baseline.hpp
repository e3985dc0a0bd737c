#pragma once
// The bootstrap's resampling as it was before issue 19 (git history of stats/bootstrap.cpp), kept
// as the benchmark's baseline beside the fast path: the mean's indices from Philox4x64-10 (three
// per 64-bit word, stats/index_stream.hpp) summed into four partial sums, and the median's rank
// by a conditional binomial per level of a binary split of the ranks (lgamma, log and exp per
// binomial). Not used by the program.

#include <cstdint>
#include <span>

namespace gwsweep::bench {

/// Mean of resample b of `values` by the old index stream.
double baseline_mean_replicate(std::span<const double> values, std::uint64_t seed, std::uint32_t b);

/// 0-based rank of order statistic j of resample b of n sorted values, by the old binomial walk.
std::uint64_t baseline_median_rank(std::uint64_t n, std::uint64_t j, std::uint64_t seed,
                                   std::uint32_t b);

}  // namespace gwsweep::bench
