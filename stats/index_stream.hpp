#pragma once
// Counter-based uniform indices for resampling, used by the trial comparisons
// (stats/trial_analysis.cpp) and by the benchmark's pre-issue-19 baseline of the bootstrap
// (bench/bootstrap_baseline.cpp). Philox4x64 key words in use: 2 the trial bootstrap, 3 the
// permutations (trial_analysis.cpp), 4 the median's order statistics and 5 its small-sample tables (median_resample.cpp); 0
// and 1 were the bootstrap's mean and median before issue 19 (now the baseline's). The mean's
// indices are now Philox4x32-10 (resample_sum.hpp), a generator of its own.

#include <Random123/philox.h>

#include <cstddef>
#include <cstdint>
#include <limits>

namespace gwsweep {

/// The indices of one resample, in [0, n): Philox4x64-10 with key (seed, key_word) and counter
/// (block, c1, c2, c3) (the bootstrap: key word 0, counter (block, resample, group, metric); the
/// trial comparisons: key word 2, counter (block, resample, level, 0)); each block gives four 64-bit words, consumed in order. Each word gives
// K indices at once (K = 3 for n <= 2^21, 2 for n <= 2^32): the batched form of Lemire's
// multiply-shift (Brackett-Rozinsky and Lemire, 2024), which is Lemire's method for the range n^K
// with the result read as K base-n digits. A word whose final low part falls below
// 2^64 mod n^K is rejected (all K digits), which makes every index exactly uniform and
// independent; rejections are rare (probability < n^K / 2^64) and take the next word.
class IndexStream {
 public:
  IndexStream(std::uint64_t seed, std::uint64_t key_word, std::uint64_t c1, std::uint64_t c2,
              std::uint64_t c3, std::uint32_t n)
      : n_(n) {
    key_ = {{seed, key_word}};
    counter_ = {{0, c1, c2, c3}};
    std::uint64_t range = n;
    while (per_word_ < 3 && range <= std::numeric_limits<std::uint64_t>::max() / n) {
      range *= n;
      ++per_word_;
    }
    threshold_ = (0 - range) % range;  // 2^64 mod n^K
  }

  /// The next index of the stream (the same sequence as fill's).
  std::uint32_t next() {
    std::uint32_t index = 0;
    fill(&index, 1);
    return index;
  }

  // Writes the next `count` indices of the stream to out; how the stream is cut into calls does
  // not change the sequence.
  void fill(std::uint32_t* out, std::size_t count) {
    std::size_t i = 0;
    while (i < count && pending_position_ < per_word_) out[i++] = pending_[pending_position_++];
    // Finish the current generator block word by word, then take whole blocks (the fast path:
    // the same words in the same order), then the tail word by word.
    while (position_ != 4 && count - i >= std::size_t(per_word_)) {
      draw_group(out + i);
      i += std::size_t(per_word_);
    }
    switch (per_word_) {
      case 3:
        i = fill_blocks<3>(out, i, count);
        break;
      case 2:
        i = fill_blocks<2>(out, i, count);
        break;
      default:
        i = fill_blocks<1>(out, i, count);
        break;
    }
    while (count - i >= std::size_t(per_word_)) {
      draw_group(out + i);
      i += std::size_t(per_word_);
    }
    if (i < count) {
      draw_group(pending_);
      pending_position_ = 0;
      while (i < count) out[i++] = pending_[pending_position_++];
    }
  }

 private:
  // While at a block boundary and room for a whole block's indices: one generator call, then K
  // indices from each of its four words (a rejected word gives none). Returns the new fill level.
  template <int K>
  std::size_t fill_blocks(std::uint32_t* out, std::size_t i, std::size_t count) {
    const std::uint64_t n = n_, threshold = threshold_;
    while (position_ == 4 && count - i >= std::size_t(4 * K)) {
      const r123::Philox4x64::ctr_type words = generator_(counter_, key_);
      ++counter_[0];
      for (int w = 0; w < 4; ++w) {
        std::uint64_t low = words[w];
        std::uint32_t digits[K];
        for (int j = 0; j < K; ++j) {
          const unsigned __int128 product = static_cast<unsigned __int128>(low) * n;
          digits[j] = static_cast<std::uint32_t>(product >> 64);
          low = static_cast<std::uint64_t>(product);
        }
        if (low < threshold) continue;  // rejected
        for (int j = 0; j < K; ++j) out[i + std::size_t(j)] = digits[j];
        i += std::size_t(K);
      }
    }
    return i;
  }

  std::uint64_t next_word() {
    if (position_ == 4) {
      words_ = generator_(counter_, key_);
      ++counter_[0];
      position_ = 0;
    }
    return words_[position_++];
  }

  void draw_group(std::uint32_t* out) {
    const int per_word = per_word_;
    const std::uint64_t n = n_;
    for (;;) {
      std::uint64_t low = next_word();
      for (int j = 0; j < per_word; ++j) {
        const unsigned __int128 product = static_cast<unsigned __int128>(low) * n;
        out[j] = static_cast<std::uint32_t>(product >> 64);
        low = static_cast<std::uint64_t>(product);
      }
      if (low >= threshold_) return;
    }
  }

  std::uint64_t n_;
  int per_word_ = 1;
  std::uint64_t threshold_ = 0;
  r123::Philox4x64 generator_;
  r123::Philox4x64::key_type key_;
  r123::Philox4x64::ctr_type counter_;
  r123::Philox4x64::ctr_type words_{};
  int position_ = 4;
  std::uint32_t pending_[3] = {0, 0, 0};
  int pending_position_ = 3;
};

}  // namespace gwsweep
