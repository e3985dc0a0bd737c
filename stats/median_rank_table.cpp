#include "stats/median_rank_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gwsweep {
namespace {

// log P(Binomial(n, p) = i), 0 < p < 1.
double log_binomial_pmf(double n, double p, double i) {
  return std::lgamma(n + 1) - std::lgamma(i + 1) - std::lgamma(n - i + 1) + i * std::log(p) +
         (n - i) * std::log1p(-p);
}

// P(Binomial(n, p) >= k) for 1 <= k <= n. The smaller tail is summed, from its term nearest the
// mode outwards (the terms then only decrease, so the first term cannot underflow unless the
// whole tail is negligible, and the sum stops once a term no longer changes it).
double binomial_at_least(std::uint64_t n, double p, std::uint64_t k) {
  if (p >= 1.0) return 1.0;
  const double odds = p / (1.0 - p);
  const auto nd = double(n);
  if (double(k) - 1.0 < nd * p) {
    // The mode is at or above k: 1 - P(X <= k - 1), summed downwards from k - 1.
    double term = std::exp(log_binomial_pmf(nd, p, double(k - 1)));
    double sum = 0.0;
    for (std::uint64_t i = k - 1;; --i) {
      const double before = sum;
      sum += term;
      if (i == 0 || term == 0.0 || (sum == before && term < sum)) break;
      term *= double(i) / (nd - double(i) + 1.0) / odds;  // pmf(i - 1) from pmf(i)
    }
    return std::max(0.0, 1.0 - sum);
  }
  double term = std::exp(log_binomial_pmf(nd, p, double(k)));
  double sum = 0.0;
  for (std::uint64_t i = k;; ++i) {
    const double before = sum;
    sum += term;
    if (i == n || (sum == before && term < sum) || term == 0.0) break;
    term *= (nd - double(i)) / (double(i) + 1.0) * odds;  // pmf(i + 1) from pmf(i)
  }
  return std::min(1.0, sum);
}

}  // namespace

MedianRankTable::MedianRankTable(std::uint64_t n) : n_(n) {
  if (n < 1 || n > kMedianTableMaxValues) {
    throw std::invalid_argument("MedianRankTable: n must be in [1, " +
                                std::to_string(kMedianTableMaxValues) + "], not " +
                                std::to_string(n));
  }
  const std::uint64_t k = (n - 1) / 2 + 1;  // 1-based order of the lower middle rank
  const auto nd = double(n);
  low_at_most_.resize(n);
  double previous = 0.0;
  for (std::uint64_t r = 0; r < n; ++r) {
    // Kept non-decreasing against rounding; the last entry is exactly 1 (every index <= n - 1).
    const double p = r + 1 == n ? 1.0 : binomial_at_least(n, double(r + 1) / nd, k);
    previous = std::max(previous, p);
    low_at_most_[r] = previous;
  }
  guide_.resize(n);
  for (std::uint64_t i = 0, r = 0; i < n; ++i) {
    const double bucket_start = double(i) / nd;
    while (r + 1 < n && !(low_at_most_[r] > bucket_start)) ++r;
    guide_[i] = static_cast<std::uint32_t>(r);
  }
  if (n % 2 == 1) return;
  const std::uint64_t above_count = n - k;  // indices above the lower middle one
  tail_.resize(n);
  above_.resize(n);
  scale_.resize(n);
  for (std::uint64_t b = 0; b < n; ++b) {
    tail_[b] = std::pow(double(n - b - 1) / nd, double(above_count));
  }
  for (std::uint64_t l = 0; l < n; ++l) {
    const double p_low = low_at_most_[l] - (l == 0 ? 0.0 : low_at_most_[l - 1]);
    double above = 0.0;
    if (l + 1 < n && p_low > 0.0) {
      // P(N(l) = k and at least one of those k indices is l) / P(low = l).
      const double p = double(l + 1) / nd;
      const double some_at_l = -std::expm1(double(k) * std::log1p(-1.0 / double(l + 1)));
      above =
          std::clamp(std::exp(log_binomial_pmf(nd, p, double(k))) * some_at_l / p_low, 0.0, 1.0);
    }
    above_[l] = above;
    scale_[l] = above > 0.0 ? tail_[l] / above : 0.0;
  }
}

std::uint64_t MedianRankTable::low(double u) const {
  // The first r with P(low <= r) > u (the last entry is 1 > u), which is what a binary search
  // over the whole table gives. The guide only says where to start: the walk below moves until
  // r is that first index whatever the start (the table is non-decreasing), so the rounding of
  // u * n cannot change the result.
  const auto bucket = std::min<std::uint64_t>(static_cast<std::uint64_t>(u * double(n_)), n_ - 1);
  std::uint64_t r = guide_[bucket];
  while (r > 0 && low_at_most_[r - 1] > u) --r;
  while (r + 1 < n_ && !(low_at_most_[r] > u)) ++r;
  return r;
}

std::uint64_t MedianRankTable::high(std::uint64_t l, double w) const {
  if (n_ % 2 == 1 || !(w < above_[l])) return l;
  const double threshold = w * scale_[l];
  // The first b > l with T[b] <= threshold (T is non-increasing and ends at 0), found by walking
  // up from l + 1: the upper middle rank is nearly always within a few ranks of the lower one.
  std::uint64_t b = l + 1;
  while (b + 1 < n_ && tail_[b] > threshold) ++b;
  return b;
}

double MedianRankTable::high_above(std::uint64_t l, std::uint64_t b) const {
  if (n_ % 2 == 1 || above_[l] == 0.0) return 0.0;
  if (b == l) return above_[l];
  return tail_[l] > 0.0 ? above_[l] * tail_[b] / tail_[l] : 0.0;
}

}  // namespace gwsweep
