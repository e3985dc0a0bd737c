// The mean's resample sums (stats/resample_sum.hpp): every SIMD path gives the reference's bits,
// the reference follows the documented stream (rebuilt here from Random123's Philox4x32 by the
// header's definition), and the rejection path is reached.

#include "stats/resample_sum.hpp"

#include <Random123/philox.h>

#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace {

using namespace gwsweep;

// Sizes around the SIMD widths (32 and 64 words per step) and the tails, and 2^20 + 1, whose
// rejection threshold 2^32 mod n = 1044481 rejects ~2.4e-4 of the words (~250 per resample).
const std::vector<std::size_t> kSizes = {1,  2,  3,  5,   31,   32,     33,
                                         63, 64, 65, 127, 1000, 100000, 1048577};

std::vector<double> values(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> normal(3.0, 2.0);
  std::vector<double> v(n);
  for (double& x : v) x = normal(engine);
  return v;
}

// The header's definition, word by word, straight from Random123.
struct DefinedStream {
  double sum = 0.0;
  std::uint64_t rejected = 0;
};

DefinedStream defined_sum(const std::vector<double>& x, std::uint64_t seed, std::uint64_t id,
                          std::uint32_t resample) {
  const auto n = static_cast<std::uint32_t>(x.size());
  const std::uint32_t threshold = static_cast<std::uint32_t>((std::uint64_t(1) << 32) % n);
  r123::Philox4x32 philox;
  const r123::Philox4x32::key_type key = {
      {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)}};
  double s[16] = {};
  DefinedStream out;
  std::uint64_t accepted = 0, position = 0;
  for (std::uint32_t super_block = 0; accepted < n; ++super_block) {
    r123::Philox4x32::ctr_type blocks[8];
    for (std::uint32_t b = 0; b < 8; ++b) {
      blocks[b] = philox({{8 * super_block + b, resample, static_cast<std::uint32_t>(id),
                           static_cast<std::uint32_t>(id >> 32)}},
                         key);
    }
    for (int word = 0; word < 4 && accepted < n; ++word) {
      for (int b = 0; b < 8 && accepted < n; ++b, ++position) {
        const std::uint64_t product = std::uint64_t(blocks[b][word]) * n;
        if (std::uint32_t(product) < threshold) {
          ++out.rejected;
          continue;
        }
        s[position % 16] += x[product >> 32];
        ++accepted;
      }
    }
  }
  double t[4];
  for (int k = 0; k < 4; ++k) t[k] = (s[k] + s[k + 4]) + (s[k + 8] + s[k + 12]);
  out.sum = (t[0] + t[1]) + (t[2] + t[3]);
  return out;
}

TEST(ResampleSum, ReferenceFollowsTheDocumentedStream) {
  std::uint64_t rejected = 0;
  for (std::size_t n : kSizes) {
    const std::vector<double> x = values(n, n);
    for (std::uint32_t r : {0u, 1u, 977u}) {
      const std::uint64_t seed = 0x1234567890abcdefu, id = 0xfedcba0987654321u;
      const DefinedStream expected = defined_sum(x, seed, id, r);
      rejected += expected.rejected;
      EXPECT_EQ(resample_sum_reference(x, seed, id, r), expected.sum) << "n " << n << " r " << r;
    }
  }
  EXPECT_GT(rejected, 100u) << "the rejection branch was not reached";
}

TEST(ResampleSum, EveryPathGivesTheReferenceBits) {
  int paths_tested = 0;
  for (ResampleSumPath path :
       {ResampleSumPath::reference, ResampleSumPath::avx2, ResampleSumPath::avx512}) {
    if (!resample_sum_path_available(path)) continue;
    ++paths_tested;
    for (std::size_t n : kSizes) {
      const std::vector<double> x = values(n, 100 + n);
      for (std::uint32_t r = 0; r < 6; ++r) {
        for (std::uint64_t seed : {std::uint64_t{0}, std::uint64_t{0xffffffff00000001u}}) {
          EXPECT_EQ(resample_sum_by(path, x, seed, 42 + r, r),
                    resample_sum_reference(x, seed, 42 + r, r))
              << "path " << int(path) << " n " << n << " resample " << r;
        }
      }
    }
    EXPECT_EQ(resample_sum(values(1000, 1), 5, 6, 7),
              resample_sum_reference(values(1000, 1), 5, 6, 7));
  }
  EXPECT_GE(paths_tested, 1);
}

// The AVX-512 path draws the last < 64 indices with the unwanted lanes masked off, and hands them
// to the word-by-word finish when one of the wanted words is rejected. Resamples of 2^20 + 1
// values whose tail holds a rejected word (found by replaying the stream's words here, about 1
// in 130 resamples) must give the reference bits too.
TEST(ResampleSum, Avx512TailWithARejectedWordGivesTheReferenceBits) {
  if (!resample_sum_path_available(ResampleSumPath::avx512)) {
    GTEST_SKIP() << "no AVX-512F on this CPU";
  }
  const std::uint32_t n = 1048577;
  const std::uint32_t threshold = (0u - n) % n;
  const std::vector<double> x = values(n, 8);
  const auto rejected = [&](std::uint32_t word) {
    return static_cast<std::uint32_t>(std::uint64_t(word) * n) < threshold;
  };
  int found = 0, checked = 0;
  for (std::uint32_t r = 0; r < 4000 && found < 3; ++r) {
    std::uint32_t words[2 * kResampleSuperBlockWords];
    std::uint64_t accepted = 0;
    std::uint32_t super_block = 0;
    // The 64-word steps, as the path takes them.
    for (; accepted + 64 <= n; super_block += 2) {
      resample_super_block(3, 9, r, super_block, words);
      resample_super_block(3, 9, r, super_block + 1, words + kResampleSuperBlockWords);
      for (std::uint32_t w : words) accepted += rejected(w) ? 0 : 1;
    }
    const std::uint64_t remaining = n - accepted;
    resample_super_block(3, 9, r, super_block, words);
    resample_super_block(3, 9, r, super_block + 1, words + kResampleSuperBlockWords);
    bool tail_rejects = false;
    for (std::uint64_t p = 0; p < remaining; ++p) tail_rejects |= rejected(words[p]);
    if (r < 4) {  // a few ordinary tails as well
      ++checked;
      EXPECT_EQ(resample_sum_by(ResampleSumPath::avx512, x, 3, 9, r),
                resample_sum_reference(x, 3, 9, r));
    }
    if (!tail_rejects) continue;
    ++found;
    EXPECT_EQ(resample_sum_by(ResampleSumPath::avx512, x, 3, 9, r),
              resample_sum_reference(x, 3, 9, r))
        << "resample " << r;
  }
  EXPECT_EQ(found, 3) << "no tail with a rejected word in 4000 resamples";
  EXPECT_EQ(checked, 4);
}

TEST(ResampleSum, SuperBlockWordsMatchTheReference) {
  std::uint32_t fast[kResampleSuperBlockWords], reference[kResampleSuperBlockWords];
  for (std::uint32_t block : {0u, 1u, 12345u, 0x1fffffffu}) {
    resample_super_block(99, 0x0123456789abcdefu, 17, block, fast);
    resample_super_block_reference(99, 0x0123456789abcdefu, 17, block, reference);
    for (std::size_t k = 0; k < kResampleSuperBlockWords; ++k)
      EXPECT_EQ(fast[k], reference[k]) << "block " << block << " word " << k;
  }
}

// A sample of equal values: every path returns n times the value exactly when it is
// representable (here 0.5 * n), with no stray rejected lane adding anything.
TEST(ResampleSum, ConstantSampleSumsExactly) {
  for (std::size_t n : kSizes) {
    const std::vector<double> x(n, 0.5);
    EXPECT_EQ(resample_sum(x, 3, 4, 5), 0.5 * double(n)) << n;
  }
}

}  // namespace
