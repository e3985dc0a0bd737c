// The small samples' tables of the median's resample ranks (stats/median_rank_table.hpp) against
// the bootstrap distribution enumerated over every resample (all n^n index tuples for n <= 7),
// against plain binomial sums for larger n, and the sampler that picks tables or Gamma draws.

#include "stats/median_rank_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "stats/median_resample.hpp"

namespace {

using namespace gwsweep;

// The joint distribution of (low, high) over all n^n resamples of ranks 0..n-1, as counts.
struct Enumerated {
  std::uint64_t total = 0;
  std::vector<std::vector<std::uint64_t>> joint;  // [low][high]
};

Enumerated enumerate_resamples(std::uint64_t n) {
  Enumerated e;
  e.joint.assign(n, std::vector<std::uint64_t>(n, 0));
  std::vector<std::uint64_t> indices(n, 0), sorted(n);
  for (;;) {
    sorted = indices;
    std::sort(sorted.begin(), sorted.end());
    ++e.joint[sorted[(n - 1) / 2]][sorted[n / 2]];
    ++e.total;
    std::size_t digit = 0;  // the next tuple, as a base-n counter
    while (digit < n && ++indices[digit] == n) indices[digit++] = 0;
    if (digit == n) return e;
  }
}

TEST(MedianRankTable, EqualsTheDistributionEnumeratedOverEveryResample) {
  for (std::uint64_t n = 1; n <= 7; ++n) {
    const Enumerated e = enumerate_resamples(n);
    const MedianRankTable table(n);
    std::vector<double> p_low(n, 0.0);
    for (std::uint64_t l = 0; l < n; ++l)
      for (std::uint64_t h = 0; h < n; ++h) p_low[l] += double(e.joint[l][h]) / double(e.total);
    double at_most = 0.0;
    for (std::uint64_t r = 0; r < n; ++r) {
      at_most += p_low[r];
      EXPECT_NEAR(table.low_at_most(r), at_most, 1e-13) << "n " << n << " r " << r;
    }
    for (std::uint64_t l = 0; l < n; ++l) {
      if (p_low[l] == 0.0) continue;
      for (std::uint64_t b = l; b < n; ++b) {
        double above = 0.0;
        for (std::uint64_t h = b + 1; h < n; ++h) above += double(e.joint[l][h]) / double(e.total);
        EXPECT_NEAR(table.high_above(l, b), above / p_low[l], 1e-12)
            << "n " << n << " low " << l << " b " << b;
        if (n % 2 == 1) {
          EXPECT_EQ(above, 0.0);  // odd n: one middle rank
        }
      }
    }
  }
}

// P(Binomial(n, p) >= j), every term from logs (the plain sum, not the table's).
double binomial_at_least(std::uint64_t n, double p, std::uint64_t j) {
  if (p >= 1.0) return 1.0;
  double total = 0.0;
  for (std::uint64_t i = j; i <= n; ++i) {
    total += std::exp(std::lgamma(double(n) + 1) - std::lgamma(double(i) + 1) -
                      std::lgamma(double(n - i) + 1) + double(i) * std::log(p) +
                      double(n - i) * std::log1p(-p));
  }
  return total;
}

TEST(MedianRankTable, LowerRankMatchesBinomialSumsUpToTheLargestTabledSize) {
  for (std::uint64_t n : {8u, 9u, 200u, 201u, 1023u, unsigned(kMedianTableMaxValues)}) {
    const MedianRankTable table(n);
    const std::uint64_t need = (n - 1) / 2 + 1;
    for (std::uint64_t r = 0; r < n; ++r) {
      const double exact = std::min(1.0, binomial_at_least(n, double(r + 1) / double(n), need));
      ASSERT_NEAR(table.low_at_most(r), exact, 1e-12) << "n " << n << " r " << r;
    }
    EXPECT_EQ(table.low_at_most(n - 1), 1.0);
  }
}

TEST(MedianRankTable, DrawsInvertTheTables) {
  const MedianRankTable table(10);
  EXPECT_EQ(table.low(0.0), 0u);
  EXPECT_EQ(table.low(std::nextafter(1.0, 0.0)), 9u);
  for (std::uint64_t r = 0; r + 1 < 10; ++r) {
    // Just below the r-th cumulative probability the draw is r (when r has any mass).
    if (r > 0 && table.low_at_most(r) == table.low_at_most(r - 1)) continue;
    EXPECT_EQ(table.low(std::nextafter(table.low_at_most(r), 0.0)), r);
    EXPECT_EQ(table.low(table.low_at_most(r)), r + 1);
  }
  for (std::uint64_t l = 0; l < 10; ++l) {
    EXPECT_EQ(table.high(l, std::nextafter(1.0, 0.0)), l);  // w >= P(high > l | low = l)
    if (table.high_above(l, l) > 0.0) {
      EXPECT_GT(table.high(l, 0.0), l);
    }
    for (double w : {0.0, 0.1, 0.5, 0.9}) {
      const std::uint64_t h = table.high(l, w);
      EXPECT_GE(h, l);
      EXPECT_LT(h, 10u);
    }
  }
  EXPECT_THROW(MedianRankTable(0), std::invalid_argument);
  EXPECT_THROW(MedianRankTable(kMedianTableMaxValues + 1), std::invalid_argument);
}

// low() starts its search where a guide of n buckets says: it must give the binary search's rank
// for every u, also at the table's entries, just below them and at the buckets' edges i / n
// (where u * n may round up into the next bucket).
TEST(MedianRankTable, GuidedLowRankIsTheBinarySearchsRank) {
  for (const std::uint64_t n : {1u, 2u, 3u, 10u, 199u, 200u, 1024u}) {
    const MedianRankTable table(n);
    std::vector<double> cumulative(n);
    for (std::uint64_t r = 0; r < n; ++r) cumulative[r] = table.low_at_most(r);
    const auto searched = [&](double u) {
      const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), u);
      return std::min<std::uint64_t>(std::uint64_t(it - cumulative.begin()), n - 1);
    };
    std::vector<double> probes = {0.0, std::nextafter(1.0, 0.0), 0.5};
    for (std::uint64_t r = 0; r < n; ++r) {
      if (!(cumulative[r] < 1.0)) continue;
      probes.push_back(cumulative[r]);
      probes.push_back(std::nextafter(cumulative[r], 0.0));
      probes.push_back(std::nextafter(cumulative[r], 1.0));
    }
    for (std::uint64_t i = 1; i < n; ++i) {
      const double edge = double(i) / double(n);
      probes.push_back(edge);
      probes.push_back(std::nextafter(edge, 0.0));
      probes.push_back(std::nextafter(edge, 1.0));
    }
    std::mt19937_64 engine(n);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (int k = 0; k < 2000; ++k) probes.push_back(uniform(engine));
    for (const double u : probes) EXPECT_EQ(table.low(u), searched(u)) << "n " << n << " u " << u;
  }
}

TEST(MiddleRankSampler, TablesUpToTheLimitAndGammaDrawsAbove) {
  const std::uint64_t above = kMedianTableMaxValues + 1;
  const MiddleRankSampler large(above);
  for (std::uint32_t r = 0; r < 200; ++r) {
    const MiddleRanks a = large(3, 4, r), b = resample_middle_ranks(above, 3, 4, r);
    ASSERT_EQ(a.low, b.low);
    ASSERT_EQ(a.high, b.high);
  }
  // At the limit: the tables, whose draws differ from the Gamma draws' (other random numbers).
  const MiddleRankSampler small(kMedianTableMaxValues);
  int differ = 0;
  for (std::uint32_t r = 0; r < 200; ++r) {
    const MiddleRanks a = small(3, 4, r);
    EXPECT_EQ(a.low, small(3, 4, r).low);  // a pure function of (seed, stream, resample)
    EXPECT_EQ(a.high, small(3, 4, r).high);
    differ += a.low != resample_middle_ranks(kMedianTableMaxValues, 3, 4, r).low;
  }
  EXPECT_GT(differ, 150);
  const MiddleRankSampler one(1);
  EXPECT_EQ(one(0, 0, 0).low, 0u);
  EXPECT_EQ(one(0, 0, 0).high, 0u);
}

}  // namespace
