#pragma once
// The sum of one bootstrap resample of n values, the inner loop of the mean's bootstrap: n
// indices drawn uniformly from [0, n) and the values at them added up. It is the one place where
// summarize spends time per value, so it is written for speed, with a plain reference beside it
// that defines the result bit for bit.
//
// The index stream (one per (seed, stream id, resample)):
// - Philox4x32-10 (Random123) with key (seed low 32 bits, seed high 32 bits) and counter
//   (block, resample, stream id low 32 bits, stream id high 32 bits). Blocks come in groups of 8
//   ("super-blocks": blocks 8k .. 8k + 7); a super-block's 32 words are read word 0 of its 8
//   blocks, then word 1 of the 8, then words 2 and 3. That is the order in which 8 SIMD lanes
//   produce them, so the fast path needs no transpose.
// - Each 32-bit word w gives one index floor(w * n / 2^32) (Lemire's multiply-shift), or none
//   when the low half of w * n is below 2^32 mod n: the rejection makes every index exactly
//   uniform (probability of a rejection < n / 2^32; 2.3e-5 for n = 10^5).
// - The word at stream position p, if accepted, is added to partial sum p mod 16; the stream
//   ends at the word that gives the n-th index. The 16 partial sums are then added in a fixed
//   tree: t_k = (s_k + s_{k+4}) + (s_{k+8} + s_{k+12}) for k = 0..3, then (t_0 + t_1) + (t_2 + t_3).
// So the result depends only on (values, seed, stream, resample), never on the instruction set
// or on how the work is split; the AVX2 path (8 Philox lanes, masked gathers, 4 vector
// accumulators) and the reference give the same bits, which tests/stats checks.

#include <cstddef>
#include <cstdint>
#include <span>

namespace gwsweep {

/// Words of one Philox super-block (8 blocks of 4).
inline constexpr std::size_t kResampleSuperBlockWords = 32;

/// The 32 words of super-block `super_block` of the stream, in stream order (see above).
/// Reference implementation: eight calls of Random123's Philox4x32-10.
void resample_super_block_reference(std::uint64_t seed, std::uint64_t stream_id,
                                    std::uint32_t resample, std::uint32_t super_block,
                                    std::uint32_t* words);

/// The same words, from the fastest implementation this build has (AVX2 when compiled in).
void resample_super_block(std::uint64_t seed, std::uint64_t stream_id, std::uint32_t resample,
                          std::uint32_t super_block, std::uint32_t* words);

/// Sum of resample `resample` of `values` (n = values.size(), 1 <= n <= 2^32 - 1), by the plain
/// definition above, one word at a time.
double resample_sum_reference(std::span<const double> values, std::uint64_t seed,
                              std::uint64_t stream_id, std::uint32_t resample);

/// The implementations of resample_sum; each gives the same bits.
enum class ResampleSumPath { reference, avx2, avx512 };

/// Whether `path` is compiled in and this CPU runs it (reference: always).
bool resample_sum_path_available(ResampleSumPath path);

/// resample_sum by the given path. Precondition: resample_sum_path_available(path).
double resample_sum_by(ResampleSumPath path, std::span<const double> values, std::uint64_t seed,
                       std::uint64_t stream_id, std::uint32_t resample);

/// The same sum, bit for bit, by the fastest path of this build and CPU (AVX-512F when the CPU
/// has it, else AVX2 when compiled in; n <= 2^31 - 1 for either).
double resample_sum(std::span<const double> values, std::uint64_t seed, std::uint64_t stream_id,
                    std::uint32_t resample);

}  // namespace gwsweep
