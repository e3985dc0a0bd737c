#include "bench/bootstrap_baseline.hpp"

#include <Random123/philox.h>

#include <algorithm>
#include <cmath>

#include "stats/index_stream.hpp"

namespace gwsweep::bench {
namespace {

constexpr std::size_t kChunk = 1024;

// Binomial(c, p) by inversion from the mode, one uniform u (the old MedianResampler::binomial).
std::uint64_t binomial(std::uint64_t c, double p, double u) {
  if (c == 0) return 0;
  const double q = 1.0 - p;
  const double cd = double(c);
  const auto mode = static_cast<std::uint64_t>(std::min(cd, std::floor((cd + 1.0) * p)));
  int sign = 0;
  const double md = double(mode);
  const double log_pmf = lgamma_r(cd + 1.0, &sign) - lgamma_r(md + 1.0, &sign) -
                         lgamma_r(cd - md + 1.0, &sign) + md * std::log(p) +
                         (cd - md) * std::log(q);
  const double at_mode = std::exp(log_pmf);
  double total = at_mode;
  if (u < total) return mode;
  const double up_ratio = p / q, down_ratio = q / p;
  double p_up = at_mode, p_down = at_mode;
  std::uint64_t up = mode, down = mode;
  while (up < c || down > 0) {
    if (up < c) {
      p_up *= double(c - up) / double(up + 1) * up_ratio;
      ++up;
      total += p_up;
      if (u < total) return up;
    }
    if (down > 0) {
      p_down *= double(down) / double(c - down + 1) * down_ratio;
      --down;
      total += p_down;
      if (u < total) return down;
    }
  }
  return mode;
}

}  // namespace

double baseline_mean_replicate(std::span<const double> values, std::uint64_t seed,
                               std::uint32_t b) {
  const auto n = static_cast<std::uint32_t>(values.size());
  IndexStream draws(seed, 0, b, 0, 0, n);
  std::uint32_t index[kChunk];
  double sum[4] = {0.0, 0.0, 0.0, 0.0};
  const double* x = values.data();
  for (std::size_t done = 0; done < n; done += kChunk) {
    const std::size_t count = std::min<std::size_t>(kChunk, n - done);
    draws.fill(index, count);
    std::size_t i = 0;
    for (; i + 4 <= count; i += 4) {
      sum[0] += x[index[i]];
      sum[1] += x[index[i + 1]];
      sum[2] += x[index[i + 2]];
      sum[3] += x[index[i + 3]];
    }
    for (; i < count; ++i) sum[i % 4] += x[index[i]];
  }
  return ((sum[0] + sum[1]) + (sum[2] + sum[3])) / n;
}

std::uint64_t baseline_median_rank(std::uint64_t n, std::uint64_t j, std::uint64_t seed,
                                   std::uint32_t b) {
  r123::Philox4x64 generator;
  const r123::Philox4x64::key_type key = {{seed, 1}};
  std::uint64_t node = 1, low = 0, high = n, count = n, before = 0;
  while (high - low > 1) {
    const std::uint64_t middle = low + (high - low) / 2;
    const r123::Philox4x64::ctr_type counter = {{node, b, 0, 0}};
    const double u = double(generator(counter, key)[0] >> 11) * 0x1p-53;
    const std::uint64_t left = binomial(count, double(middle - low) / double(high - low), u);
    if (before + left > j) {
      high = middle;
      count = left;
      node = 2 * node;
    } else {
      before += left;
      low = middle;
      count -= left;
      node = 2 * node + 1;
    }
  }
  return low;
}

}  // namespace gwsweep::bench
