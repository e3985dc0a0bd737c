#include "stats/resample_sum.hpp"

// GCC 12 warns that its own AVX-512 intrinsics read an uninitialised variable (their
// `__Y = __Y` placeholders, GCC bug 105593); the code here initialises every vector it uses.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <Random123/philox.h>

#include <algorithm>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace gwsweep {
namespace {

constexpr int kPartialSums = 16;
constexpr std::uint32_t kBlocksPerSuperBlock = 8;

// 2^32 mod n: a word whose low product half falls below it is rejected (Lemire).
std::uint32_t rejection_threshold(std::uint32_t n) { return (0u - n) % n; }

// The fixed tree that adds the 16 partial sums (the header's definition).
double combine(const double* s) {
  double t[4];
  for (int k = 0; k < 4; ++k) t[k] = (s[k] + s[k + 4]) + (s[k + 8] + s[k + 12]);
  return (t[0] + t[1]) + (t[2] + t[3]);
}

// Consumes stream words one at a time from super-block `super_block` on, each accepted index
// adding its value to partial sum (position mod 16), until n indices are taken. `accepted` is
// how many the caller took before (always at a super-block boundary).
template <typename SuperBlock>
double finish_by_words(std::span<const double> values, std::uint32_t super_block,
                       std::uint64_t accepted, double* s, SuperBlock&& make_super_block) {
  const auto n = static_cast<std::uint32_t>(values.size());
  const std::uint32_t threshold = rejection_threshold(n);
  std::uint32_t words[kResampleSuperBlockWords];
  for (; accepted < n; ++super_block) {
    make_super_block(super_block, words);
    for (std::size_t k = 0; k < kResampleSuperBlockWords && accepted < n; ++k) {
      const std::uint64_t product = std::uint64_t(words[k]) * n;
      if (static_cast<std::uint32_t>(product) < threshold) continue;
      s[k % kPartialSums] += values[product >> 32];
      ++accepted;
    }
  }
  return combine(s);
}

#if defined(__AVX2__)

// mulhilo on 8 lanes: the high and low 32-bit halves of a * m per lane.
inline void mulhilo8(__m256i a, __m256i m, __m256i& hi, __m256i& lo) {
  const __m256i even = _mm256_mul_epu32(a, m);                        // lanes 0, 2, 4, 6
  const __m256i odd = _mm256_mul_epu32(_mm256_srli_epi64(a, 32), m);  // lanes 1, 3, 5, 7
  lo = _mm256_blend_epi32(even, _mm256_slli_epi64(odd, 32), 0xAA);
  hi = _mm256_blend_epi32(_mm256_srli_epi64(even, 32), odd, 0xAA);
}

// Philox4x32-10 on the 8 blocks of a super-block at once: w[j] holds word j of blocks 0..7.
inline void philox_super_block_avx2(std::uint64_t seed, std::uint64_t stream_id,
                                    std::uint32_t resample, std::uint32_t super_block,
                                    __m256i w[4]) {
  const __m256i m0 = _mm256_set1_epi32(static_cast<int>(PHILOX_M4x32_0));
  const __m256i m1 = _mm256_set1_epi32(static_cast<int>(PHILOX_M4x32_1));
  __m256i c0 = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(super_block * 8)),
                                _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  __m256i c1 = _mm256_set1_epi32(static_cast<int>(resample));
  __m256i c2 = _mm256_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(stream_id)));
  __m256i c3 = _mm256_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(stream_id >> 32)));
  std::uint32_t k0 = static_cast<std::uint32_t>(seed), k1 = static_cast<std::uint32_t>(seed >> 32);
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      k0 += PHILOX_W32_0;
      k1 += PHILOX_W32_1;
    }
    __m256i hi0, lo0, hi1, lo1;
    mulhilo8(c0, m0, hi0, lo0);
    mulhilo8(c2, m1, hi1, lo1);
    const __m256i n0 =
        _mm256_xor_si256(_mm256_xor_si256(hi1, c1), _mm256_set1_epi32(static_cast<int>(k0)));
    const __m256i n2 =
        _mm256_xor_si256(_mm256_xor_si256(hi0, c3), _mm256_set1_epi32(static_cast<int>(k1)));
    c0 = n0;
    c1 = lo1;
    c2 = n2;
    c3 = lo0;
  }
  w[0] = c0;
  w[1] = c1;
  w[2] = c2;
  w[3] = c3;
}

void super_block_avx2(std::uint64_t seed, std::uint64_t stream_id, std::uint32_t resample,
                      std::uint32_t super_block, std::uint32_t* words) {
  __m256i w[4];
  philox_super_block_avx2(seed, stream_id, resample, super_block, w);
  for (int j = 0; j < 4; ++j) _mm256_storeu_si256(reinterpret_cast<__m256i*>(words + 8 * j), w[j]);
}

// Whole super-blocks while at least 32 indices are still wanted: per 8 words one multiply for
// the indices, a rejection mask (rarely non-zero), and two masked gathers into the accumulators.
// A rejected lane gathers +0.0, which leaves its sum unchanged (a sum that starts at +0.0 is
// never -0.0, so adding +0.0 is exact), as if the word had been skipped.
double resample_sum_avx2(std::span<const double> values, std::uint64_t seed,
                         std::uint64_t stream_id, std::uint32_t resample) {
  const auto n = static_cast<std::uint32_t>(values.size());
  const __m256i nv = _mm256_set1_epi32(static_cast<int>(n));
  const __m256i sign = _mm256_set1_epi32(static_cast<int>(0x80000000u));
  // Unsigned low < threshold as a signed compare of both sides with the sign bit flipped.
  const __m256i threshold =
      _mm256_xor_si256(_mm256_set1_epi32(static_cast<int>(rejection_threshold(n))), sign);
  __m256d acc[4] = {_mm256_setzero_pd(), _mm256_setzero_pd(), _mm256_setzero_pd(),
                    _mm256_setzero_pd()};
  const __m256d zero = _mm256_setzero_pd();
  std::uint64_t accepted = 0;
  std::uint32_t super_block = 0;
  for (; accepted + kResampleSuperBlockWords <= n; ++super_block) {
    __m256i w[4];
    philox_super_block_avx2(seed, stream_id, resample, super_block, w);
    std::uint32_t rejected_lanes = 0;
    for (int j = 0; j < 4; ++j) {
      __m256i index, low;
      mulhilo8(w[j], nv, index, low);
      const __m256i rejected = _mm256_cmpgt_epi32(threshold, _mm256_xor_si256(low, sign));
      rejected_lanes += static_cast<std::uint32_t>(__builtin_popcount(
          static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(rejected)))));
      const __m256i keep = _mm256_xor_si256(rejected, _mm256_set1_epi32(-1));
      const __m128i index_lo = _mm256_castsi256_si128(index);
      const __m128i index_hi = _mm256_extracti128_si256(index, 1);
      const __m256d keep_lo =
          _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm256_castsi256_si128(keep)));
      const __m256d keep_hi =
          _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm256_extracti128_si256(keep, 1)));
      // Gathers 2j and 2j + 1 of the super-block: positions 8j .. 8j + 7.
      acc[(2 * j) % 4] = _mm256_add_pd(
          acc[(2 * j) % 4], _mm256_mask_i32gather_pd(zero, values.data(), index_lo, keep_lo, 8));
      acc[(2 * j + 1) % 4] =
          _mm256_add_pd(acc[(2 * j + 1) % 4],
                        _mm256_mask_i32gather_pd(zero, values.data(), index_hi, keep_hi, 8));
    }
    accepted += kResampleSuperBlockWords - rejected_lanes;
  }
  double s[kPartialSums];
  for (int a = 0; a < 4; ++a) _mm256_storeu_pd(s + 4 * a, acc[a]);
  return finish_by_words(values, super_block, accepted, s,
                         [&](std::uint32_t block, std::uint32_t* words) {
                           super_block_avx2(seed, stream_id, resample, block, words);
                         });
}

#endif

#if defined(__x86_64__) && defined(__GNUC__)
#define GWSWEEP_HAS_AVX512_PATH 1
// AVX-512F, compiled for this function only and picked at run time: 16 Philox lanes, i.e. two
// super-blocks at once (lanes 0-7 super-block k, lanes 8-15 super-block k + 1). Word j of
// super-block k holds stream positions 32k + 8j + lane, i.e. partial sums 8 (j mod 2) + lane, so
// accumulator j mod 2 takes it; the low halves (super-block k) are added before the high ones
// (k + 1), so that every partial sum still takes its values in stream order.
#define GWSWEEP_AVX512 __attribute__((target("avx512f")))

GWSWEEP_AVX512 inline void mulhilo16(__m512i a, __m512i m, __m512i& hi, __m512i& lo) {
  const __m512i even = _mm512_mul_epu32(a, m);
  const __m512i odd = _mm512_mul_epu32(_mm512_srli_epi64(a, 32), m);
  lo = _mm512_mask_blend_epi32(0xAAAA, even, _mm512_slli_epi64(odd, 32));
  hi = _mm512_mask_blend_epi32(0xAAAA, _mm512_srli_epi64(even, 32), odd);
}

GWSWEEP_AVX512 inline void philox_two_super_blocks_avx512(std::uint64_t seed,
                                                          std::uint64_t stream_id,
                                                          std::uint32_t resample,
                                                          std::uint32_t super_block, __m512i w[4]) {
  const __m512i m0 = _mm512_set1_epi32(static_cast<int>(PHILOX_M4x32_0));
  const __m512i m1 = _mm512_set1_epi32(static_cast<int>(PHILOX_M4x32_1));
  __m512i c0 =
      _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(super_block * kBlocksPerSuperBlock)),
                       _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15));
  __m512i c1 = _mm512_set1_epi32(static_cast<int>(resample));
  __m512i c2 = _mm512_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(stream_id)));
  __m512i c3 = _mm512_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(stream_id >> 32)));
  std::uint32_t k0 = static_cast<std::uint32_t>(seed), k1 = static_cast<std::uint32_t>(seed >> 32);
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      k0 += PHILOX_W32_0;
      k1 += PHILOX_W32_1;
    }
    __m512i hi0, lo0, hi1, lo1;
    mulhilo16(c0, m0, hi0, lo0);
    mulhilo16(c2, m1, hi1, lo1);
    // 0x96: the three-way exclusive or.
    c0 = _mm512_ternarylogic_epi32(hi1, c1, _mm512_set1_epi32(static_cast<int>(k0)), 0x96);
    c2 = _mm512_ternarylogic_epi32(hi0, c3, _mm512_set1_epi32(static_cast<int>(k1)), 0x96);
    c1 = lo1;
    c3 = lo0;
  }
  w[0] = c0;
  w[1] = c1;
  w[2] = c2;
  w[3] = c3;
}

GWSWEEP_AVX512 double resample_sum_avx512(std::span<const double> values, std::uint64_t seed,
                                          std::uint64_t stream_id, std::uint32_t resample) {
  const auto n = static_cast<std::uint32_t>(values.size());
  const __m512i nv = _mm512_set1_epi32(static_cast<int>(n));
  const __m512i threshold = _mm512_set1_epi32(static_cast<int>(rejection_threshold(n)));
  __m512d acc[2] = {_mm512_setzero_pd(), _mm512_setzero_pd()};
  const __m512d zero = _mm512_setzero_pd();
  std::uint64_t accepted = 0;
  std::uint32_t super_block = 0;
  for (; accepted + 2 * kResampleSuperBlockWords <= n; super_block += 2) {
    __m512i w[4], index[4];
    __mmask16 keep[4];
    std::uint32_t rejected_lanes = 0;
    philox_two_super_blocks_avx512(seed, stream_id, resample, super_block, w);
    for (int j = 0; j < 4; ++j) {
      __m512i low;
      mulhilo16(w[j], nv, index[j], low);
      const __mmask16 rejected = _mm512_cmplt_epu32_mask(low, threshold);
      rejected_lanes += static_cast<std::uint32_t>(__builtin_popcount(rejected));
      keep[j] = static_cast<__mmask16>(~rejected);
    }
    // A rejected lane gathers +0.0 (see resample_sum_avx2).
    for (int j = 0; j < 4; ++j) {
      acc[j % 2] = _mm512_add_pd(
          acc[j % 2], _mm512_mask_i32gather_pd(zero, static_cast<__mmask8>(keep[j] & 0xFF),
                                               _mm512_castsi512_si256(index[j]), values.data(), 8));
    }
    for (int j = 0; j < 4; ++j) {
      acc[j % 2] = _mm512_add_pd(
          acc[j % 2],
          _mm512_mask_i32gather_pd(zero, static_cast<__mmask8>(keep[j] >> 8),
                                   _mm512_extracti64x4_epi64(index[j], 1), values.data(), 8));
    }
    accepted += 2 * kResampleSuperBlockWords - rejected_lanes;
  }
  // The last fewer than 64 indices: one more pair of super-blocks with the lanes beyond the
  // wanted stream positions masked off, unless one of the wanted words is rejected (then the
  // word-by-word finish below takes over, nothing added yet). For 200 values the word-by-word
  // finish of the last 8 was a fifth of the mean's time.
  if (const auto remaining = static_cast<std::uint32_t>(n - accepted); remaining > 0) {
    __m512i w[4], index[4];
    __mmask16 wanted[4];
    __mmask16 rejected_wanted = 0;
    philox_two_super_blocks_avx512(seed, stream_id, resample, super_block, w);
    for (int j = 0; j < 4; ++j) {
      // Lane L < 8 holds stream position 8j + L of the pair, lane L >= 8 position 32 + 8j + L - 8.
      const auto first = static_cast<int>(remaining) - 8 * j;
      const int low_lanes = std::clamp(first, 0, 8), high_lanes = std::clamp(first - 32, 0, 8);
      wanted[j] = static_cast<__mmask16>(((1u << low_lanes) - 1) | (((1u << high_lanes) - 1) << 8));
      __m512i low;
      mulhilo16(w[j], nv, index[j], low);
      rejected_wanted |= _mm512_mask_cmplt_epu32_mask(wanted[j], low, threshold);
    }
    if (rejected_wanted == 0) {
      for (int j = 0; j < 4; ++j) {
        acc[j % 2] = _mm512_add_pd(
            acc[j % 2],
            _mm512_mask_i32gather_pd(zero, static_cast<__mmask8>(wanted[j] & 0xFF),
                                     _mm512_castsi512_si256(index[j]), values.data(), 8));
      }
      for (int j = 0; j < 4; ++j) {
        acc[j % 2] = _mm512_add_pd(
            acc[j % 2],
            _mm512_mask_i32gather_pd(zero, static_cast<__mmask8>(wanted[j] >> 8),
                                     _mm512_extracti64x4_epi64(index[j], 1), values.data(), 8));
      }
      accepted = n;
    }
  }
  double s[kPartialSums];
  _mm512_storeu_pd(s, acc[0]);
  _mm512_storeu_pd(s + 8, acc[1]);
  return finish_by_words(values, super_block, accepted, s,
                         [&](std::uint32_t block, std::uint32_t* words) {
                           resample_super_block(seed, stream_id, resample, block, words);
                         });
}

bool cpu_has_avx512() {
  static const bool has = __builtin_cpu_supports("avx512f");
  return has;
}
#endif

}  // namespace

void resample_super_block_reference(std::uint64_t seed, std::uint64_t stream_id,
                                    std::uint32_t resample, std::uint32_t super_block,
                                    std::uint32_t* words) {
  r123::Philox4x32 generator;
  const r123::Philox4x32::key_type key = {
      {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)}};
  for (std::uint32_t lane = 0; lane < kBlocksPerSuperBlock; ++lane) {
    const r123::Philox4x32::ctr_type counter = {{super_block * kBlocksPerSuperBlock + lane,
                                                 resample, static_cast<std::uint32_t>(stream_id),
                                                 static_cast<std::uint32_t>(stream_id >> 32)}};
    const r123::Philox4x32::ctr_type block = generator(counter, key);
    for (std::uint32_t j = 0; j < 4; ++j) words[j * kBlocksPerSuperBlock + lane] = block[j];
  }
}

void resample_super_block(std::uint64_t seed, std::uint64_t stream_id, std::uint32_t resample,
                          std::uint32_t super_block, std::uint32_t* words) {
#if defined(__AVX2__)
  super_block_avx2(seed, stream_id, resample, super_block, words);
#else
  resample_super_block_reference(seed, stream_id, resample, super_block, words);
#endif
}

double resample_sum_reference(std::span<const double> values, std::uint64_t seed,
                              std::uint64_t stream_id, std::uint32_t resample) {
  double s[kPartialSums] = {};
  return finish_by_words(values, 0, 0, s, [&](std::uint32_t block, std::uint32_t* words) {
    resample_super_block_reference(seed, stream_id, resample, block, words);
  });
}

bool resample_sum_path_available(ResampleSumPath path) {
  switch (path) {
    case ResampleSumPath::reference:
      return true;
    case ResampleSumPath::avx2:
#if defined(__AVX2__)
      return true;
#else
      return false;
#endif
    case ResampleSumPath::avx512:
#if defined(GWSWEEP_HAS_AVX512_PATH)
      return cpu_has_avx512();
#else
      return false;
#endif
  }
  return false;
}

double resample_sum_by(ResampleSumPath path, std::span<const double> values, std::uint64_t seed,
                       std::uint64_t stream_id, std::uint32_t resample) {
#if defined(GWSWEEP_HAS_AVX512_PATH)
  if (path == ResampleSumPath::avx512)
    return resample_sum_avx512(values, seed, stream_id, resample);
#endif
#if defined(__AVX2__)
  if (path == ResampleSumPath::avx2) return resample_sum_avx2(values, seed, stream_id, resample);
#endif
  return resample_sum_reference(values, seed, stream_id, resample);
}

double resample_sum(std::span<const double> values, std::uint64_t seed, std::uint64_t stream_id,
                    std::uint32_t resample) {
  // The gathers take signed 32-bit indices.
  if (values.size() > 0x7fffffffu) return resample_sum_reference(values, seed, stream_id, resample);
  static const ResampleSumPath fastest =
      resample_sum_path_available(ResampleSumPath::avx512) ? ResampleSumPath::avx512
      : resample_sum_path_available(ResampleSumPath::avx2) ? ResampleSumPath::avx2
                                                           : ResampleSumPath::reference;
  return resample_sum_by(fastest, values, seed, stream_id, resample);
}

}  // namespace gwsweep
