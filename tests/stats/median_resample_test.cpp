// The median's resample ranks (stats/median_resample.hpp) against the exact bootstrap
// distribution of the middle order statistics: with n draws from n ranks, the lower middle
// order statistic is <= rank k exactly when at least (n+1)/2 (odd n) or n/2 (even n) draws land
// on ranks 0..k, and the two middle ranks of an even n straddle k exactly when exactly n/2 do.

#include "stats/median_resample.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace {

using namespace gwsweep;

// Observed frequencies against exact probabilities: 5 binomial sd (plus 1e-4 for p near 0 or 1).
constexpr double kFrequencySds = 5.0;
constexpr std::uint32_t kResamples = 40000;

// P(Binomial(n, p) = j), from logs.
double binomial_pmf(std::uint64_t n, double p, std::uint64_t j) {
  if (p >= 1.0) return j == n ? 1.0 : 0.0;
  return std::exp(std::lgamma(double(n) + 1) - std::lgamma(double(j) + 1) -
                  std::lgamma(double(n - j) + 1) + double(j) * std::log(p) +
                  double(n - j) * std::log1p(-p));
}

double binomial_at_least(std::uint64_t n, double p, std::uint64_t j) {
  double total = 0.0;
  for (std::uint64_t i = j; i <= n; ++i) total += binomial_pmf(n, p, i);
  return total;
}

void expect_frequency(double observed, double exact, const std::string& what) {
  exact = std::clamp(exact, 0.0, 1.0);  // the summed pmf can exceed 1 by rounding
  const double sd = std::sqrt(exact * (1.0 - exact) / double(kResamples));
  EXPECT_NEAR(observed, exact, kFrequencySds * sd + 1e-4) << what;
}

// Observed frequencies of resample_middle_ranks-like draws (n, r) -> MiddleRanks against the
// exact distribution.
template <typename Draw>
void expect_exact_distribution(std::uint64_t n, Draw&& draw) {
  {
    std::vector<std::uint64_t> low_at_most(n, 0), high_at_most(n, 0), straddle(n, 0);
    for (std::uint32_t r = 0; r < kResamples; ++r) {
      const MiddleRanks ranks = draw(r);
      ASSERT_LE(ranks.low, ranks.high);
      ASSERT_LT(ranks.high, n);
      if (n % 2 == 1) {
        ASSERT_EQ(ranks.low, ranks.high);
      }
      for (std::uint64_t k = 0; k < n; ++k) {
        low_at_most[k] += ranks.low <= k;
        high_at_most[k] += ranks.high <= k;
        straddle[k] += ranks.low <= k && ranks.high > k;
      }
    }
    const std::uint64_t need_low = n % 2 == 1 ? (n + 1) / 2 : n / 2;
    const std::uint64_t need_high = n % 2 == 1 ? need_low : n / 2 + 1;
    for (std::uint64_t k = 0; k < n; k += std::max<std::uint64_t>(1, n / 25)) {
      const double p = double(k + 1) / double(n);
      const std::string at = "n " + std::to_string(n) + " k " + std::to_string(k);
      expect_frequency(double(low_at_most[k]) / kResamples, binomial_at_least(n, p, need_low),
                       "low " + at);
      expect_frequency(double(high_at_most[k]) / kResamples, binomial_at_least(n, p, need_high),
                       "high " + at);
      if (n % 2 == 0) {
        expect_frequency(double(straddle[k]) / kResamples, binomial_pmf(n, p, n / 2),
                         "straddle " + at);
      }
    }
  }
}

TEST(MedianResample, RanksFollowTheExactBootstrapDistribution) {
  for (std::uint64_t n : {2u, 3u, 4u, 10u, 11u, 100u, 1001u}) {
    expect_exact_distribution(n,
                              [&](std::uint32_t r) { return resample_middle_ranks(n, 21, 77, r); });
  }
}

// The sampler the bootstrap uses: tables up to kMedianTableMaxValues values, Gamma draws above.
TEST(MedianResample, SamplerRanksFollowTheExactBootstrapDistribution) {
  for (std::uint64_t n : {2u, 3u, 4u, 10u, 11u, 100u, 200u, 1001u, 1024u, 1025u}) {
    const MiddleRankSampler sampler(n);
    expect_exact_distribution(n, [&](std::uint32_t r) { return sampler(21, 77, r); });
  }
}

TEST(MedianResample, PureFunctionOfSeedStreamAndResample) {
  for (std::uint32_t r = 0; r < 100; ++r) {
    const MiddleRanks a = resample_middle_ranks(1000, 5, 6, r);
    const MiddleRanks b = resample_middle_ranks(1000, 5, 6, r);
    EXPECT_EQ(a.low, b.low);
    EXPECT_EQ(a.high, b.high);
  }
  int differ_seed = 0, differ_stream = 0;
  for (std::uint32_t r = 0; r < 100; ++r) {
    differ_seed +=
        resample_middle_ranks(1000, 5, 6, r).low != resample_middle_ranks(1000, 4, 6, r).low;
    differ_stream +=
        resample_middle_ranks(1000, 5, 6, r).low != resample_middle_ranks(1000, 5, 7, r).low;
  }
  EXPECT_GT(differ_seed, 80);
  EXPECT_GT(differ_stream, 80);
}

TEST(MedianResample, OneValueHasRankZero) {
  const MiddleRanks ranks = resample_middle_ranks(1, 0, 0, 0);
  EXPECT_EQ(ranks.low, 0u);
  EXPECT_EQ(ranks.high, 0u);
}

}  // namespace
