#include "stats/median_resample.hpp"

#include <Random123/philox.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gwsweep {
namespace {

// Philox key words of the median's draws (stats/index_stream.hpp lists them all): the Gamma
// draws, and the uniforms searched in the small samples' tables.
constexpr std::uint64_t kMedianKey = 4;
constexpr std::uint64_t kMedianTableKey = 5;

// A uniform in [0, 1) from the top 53 bits of a word.
double unit(std::uint64_t word) { return double(word >> 11) * 0x1p-53; }

// A uniform in (0, 1] from the top 53 bits of a word (never 0, so its log is finite).
double open_unit(std::uint64_t word) { return double((word >> 11) + 1) * 0x1p-53; }

class MedianDraws {
 public:
  MedianDraws(std::uint64_t seed, std::uint64_t stream_id, std::uint32_t resample)
      : key_{{seed, kMedianKey}}, resample_(resample), stream_id_(stream_id) {}

  r123::Philox4x64::ctr_type words(std::uint64_t attempt, std::uint64_t part) const {
    const r123::Philox4x64::ctr_type counter = {{attempt, resample_, stream_id_, part}};
    return generator_(counter, key_);
  }

  // Gamma(shape, 1) for shape >= 1 (Marsaglia and Tsang 2000), attempts 0, 1, ... of `part`.
  double gamma(double shape, std::uint64_t part) const {
    const double d = shape - 1.0 / 3.0;
    const double c = 1.0 / std::sqrt(9.0 * d);
    for (std::uint64_t attempt = 0;; ++attempt) {
      const r123::Philox4x64::ctr_type w = words(attempt, part);
      const double z = std::sqrt(-2.0 * std::log(open_unit(w[0]))) *
                       std::cos(2.0 * std::numbers::pi * open_unit(w[1]));
      double v = 1.0 + c * z;
      if (v <= 0.0) continue;
      v = v * v * v;
      const double u = open_unit(w[2]);
      // The squeeze accepts most attempts without a logarithm.
      if (u < 1.0 - 0.0331 * (z * z) * (z * z)) return d * v;
      if (std::log(u) < 0.5 * z * z + d * (1.0 - v + std::log(v))) return d * v;
    }
  }

 private:
  r123::Philox4x64 generator_;
  r123::Philox4x64::key_type key_;
  std::uint64_t resample_;
  std::uint64_t stream_id_;
};

// floor(n u) for u in [0, 1], kept below n (u may round to 1).
std::uint64_t rank_of(double u, std::uint64_t n) {
  return std::min<std::uint64_t>(static_cast<std::uint64_t>(double(n) * u), n - 1);
}

}  // namespace

MiddleRanks resample_middle_ranks(std::uint64_t n, std::uint64_t seed, std::uint64_t stream_id,
                                  std::uint32_t resample) {
  if (n <= 1) return {0, 0};
  const MedianDraws draws(seed, stream_id, resample);
  const std::uint64_t j = (n - 1) / 2;  // the lower middle order statistic, 0-based
  const double x = draws.gamma(double(j + 1), 0);
  const double y = draws.gamma(double(n - j), 1);
  const double u = x / (x + y);
  MiddleRanks ranks;
  ranks.low = rank_of(u, n);
  ranks.high = ranks.low;
  if (n % 2 == 0) {
    // The smallest of the n - j - 1 uniforms above u: u + (1 - u) * (1 - V^(1 / above)).
    const double above = double(n - j - 1);
    const double v = open_unit(draws.words(0, 2)[0]);
    const double next = u + (1.0 - u) * -std::expm1(std::log(v) / above);
    ranks.high = std::max(ranks.low, rank_of(next, n));
  }
  return ranks;
}

MiddleRankSampler::MiddleRankSampler(std::uint64_t n) : n_(n) {
  if (n >= 1 && n <= kMedianTableMaxValues) table_.emplace(n);
}

MiddleRanks MiddleRankSampler::operator()(std::uint64_t seed, std::uint64_t stream_id,
                                          std::uint32_t resample) const {
  if (!table_) return resample_middle_ranks(n_, seed, stream_id, resample);
  const r123::Philox4x64 generator;
  const r123::Philox4x64::key_type key = {{seed, kMedianTableKey}};
  const r123::Philox4x64::ctr_type counter = {{resample, stream_id, 0, 0}};
  const r123::Philox4x64::ctr_type words = generator(counter, key);
  MiddleRanks ranks;
  ranks.low = table_->low(unit(words[0]));
  ranks.high = table_->high(ranks.low, unit(words[1]));
  return ranks;
}

}  // namespace gwsweep
