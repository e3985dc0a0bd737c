// Bootstrap intervals against known answers: the mean of a normal sample (the analytic t-interval),
// the known direction of BCa on skewed data, the coverage of the 95% interval on simulated data,
// the exact bootstrap distribution of the median, degenerate samples, and reproducibility (the
// same seed gives the same bits on 1 and 2 threads).

#include "stats/bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

using namespace gwsweep;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Tolerances, each with its reason.
// Bootstrap endpoints vs the t-interval, as a fraction of the t half-width. Percentile: the
// bootstrap uses the plug-in variance and normal-like quantiles (t_{0.975,199}/z * sqrt(200/199)
// = 1.009, so 0.9% narrower), and 10,000 resamples put a Monte Carlo sd of ~1.4% of the
// half-width on each end. BCa also corrects for the sample's own skewness, which for 200 normal
// values has sd sqrt(6/200) = 0.17 and moves the ends by several percent more.
constexpr double kNormalMeanPercentileTolerance = 0.05;
constexpr double kNormalMeanBcaTolerance = 0.15;
// The median's percentile interval is known in ranks: the resample median's rank is about
// normal around (n + 1)/2 with sd sqrt(n)/2, so the interval's ends are the order statistics at
// ranks (n + 1)/2 +- 1.96 sqrt(n)/2 (the distribution-free interval), up to Monte Carlo noise of
// under half a rank at B = 10,000 and the discreteness of ranks. BCa with the jackknife
// acceleration of the median moves them a little more.
constexpr double kMedianPercentileRankTolerance = 3.0;
constexpr double kMedianBcaRankTolerance = 6.0;
// Coverage of 400 nominal-95% intervals: binomial sd sqrt(0.95 * 0.05 / 400) = 0.011; the band
// [0.92, 0.98] is about 2.7 sd either side (and allows the slight undercoverage of the
// bootstrap at n = 100).
constexpr int kCoverageDatasets = 400;
constexpr double kCoverageLow = 0.92, kCoverageHigh = 0.98;
// Replicate frequencies against exact probabilities: 5 binomial sd at B = 10,000.
constexpr double kFrequencySds = 5.0;
// The inverse normal by bisection is exact to a few ulps.
constexpr double kQuantileTolerance = 1e-12;

std::vector<double> normal_sample(std::size_t n, double mean, double sd, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> normal(mean, sd);
  std::vector<double> v(n);
  for (double& x : v) x = normal(engine);
  return v;
}

BootstrapOptions options(std::size_t resamples, std::uint64_t seed = 1, int threads = 0) {
  BootstrapOptions o;
  o.resamples = resamples;
  o.seed = seed;
  o.threads = threads;
  return o;
}

double sample_sd(const std::vector<double>& v) {
  const double m = sample_mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size() - 1));
}

TEST(NormalQuantile, MatchesKnownValuesAndInvertsTheCdf) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, kQuantileTolerance);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, kQuantileTolerance);
  EXPECT_NEAR(normal_quantile(0.025), -1.959963984540054, kQuantileTolerance);
  for (double p : {1e-10, 0.001, 0.3, 0.9, 0.999999})
    EXPECT_NEAR(normal_cdf(normal_quantile(p)), p, p * 1e-9);
  EXPECT_EQ(normal_quantile(0.0), -kInf);
  EXPECT_EQ(normal_quantile(1.0), kInf);
}

TEST(Bootstrap, MeanOfANormalSampleCoversTheTInterval) {
  const std::vector<double> x = normal_sample(200, 10.0, 2.0, 11);
  // t_{0.975, 199} (tables).
  const double t = 1.971957;
  const double half = t * sample_sd(x) / std::sqrt(200.0);
  const double lo = sample_mean(x) - half, hi = sample_mean(x) + half;
  const BootstrapInterval ci = bootstrap_interval(x, BootstrapStatistic::mean, options(10000), {0});
  EXPECT_EQ(ci.estimate, sample_mean(x));
  EXPECT_NEAR(ci.percentile.lower, lo, kNormalMeanPercentileTolerance * half);
  EXPECT_NEAR(ci.percentile.upper, hi, kNormalMeanPercentileTolerance * half);
  EXPECT_NEAR(ci.bca.lower, lo, kNormalMeanBcaTolerance * half);
  EXPECT_NEAR(ci.bca.upper, hi, kNormalMeanBcaTolerance * half);
  EXPECT_EQ(ci.bca_status, BcaStatus::ok);
}

TEST(Bootstrap, MedianIntervalLandsOnTheDistributionFreeRanks) {
  const std::size_t n = 1001;
  std::vector<double> x = normal_sample(n, 0.0, 1.0, 12);
  const BootstrapInterval ci =
      bootstrap_interval(x, BootstrapStatistic::median, options(10000), {1});
  std::sort(x.begin(), x.end());
  EXPECT_EQ(ci.estimate, x[n / 2]);
  // 0-based rank of a value of the sample (interpolated ends lie between two ranks).
  auto rank = [&](double v) {
    const auto it = std::lower_bound(x.begin(), x.end(), v);
    if (it == x.begin()) return 0.0;
    const double above = double(it - x.begin());
    return (*it == v) ? above : above - 1 + (v - *(it - 1)) / (*it - *(it - 1));
  };
  const double half = 1.959964 * std::sqrt(double(n)) / 2.0;
  const double middle = double(n / 2);
  EXPECT_NEAR(rank(ci.percentile.lower), middle - half, kMedianPercentileRankTolerance);
  EXPECT_NEAR(rank(ci.percentile.upper), middle + half, kMedianPercentileRankTolerance);
  EXPECT_NEAR(rank(ci.bca.lower), middle - half, kMedianBcaRankTolerance);
  EXPECT_NEAR(rank(ci.bca.upper), middle + half, kMedianBcaRankTolerance);
}

TEST(Bootstrap, BcaShiftsRightOfThePercentileIntervalOnRightSkewedData) {
  // The mean of exponential (and lognormal) data has a right-skewed sampling distribution: the
  // acceleration is positive and BCa moves both ends right of the percentile interval.
  std::mt19937_64 engine(13);
  std::exponential_distribution<double> exponential(1.0);
  std::lognormal_distribution<double> lognormal(0.0, 1.0);
  std::vector<double> e(40), l(60);
  for (double& v : e) v = exponential(engine);
  for (double& v : l) v = lognormal(engine);
  for (const std::vector<double>* x : {&e, &l}) {
    const BootstrapInterval ci =
        bootstrap_interval(*x, BootstrapStatistic::mean, options(10000), {0});
    EXPECT_EQ(ci.bca_status, BcaStatus::ok);
    EXPECT_GT(ci.acceleration, 0.0);
    EXPECT_GT(ci.bca.lower, ci.percentile.lower);
    EXPECT_GT(ci.bca.upper, ci.percentile.upper);
  }
  // Mirrored data: BCa moves left.
  std::vector<double> mirrored(e.size());
  std::transform(e.begin(), e.end(), mirrored.begin(), [](double v) { return -v; });
  const BootstrapInterval ci =
      bootstrap_interval(mirrored, BootstrapStatistic::mean, options(10000), {0});
  EXPECT_LT(ci.acceleration, 0.0);
  EXPECT_LT(ci.bca.lower, ci.percentile.lower);
  EXPECT_LT(ci.bca.upper, ci.percentile.upper);
}

// The intervals select only the order statistics they read; they must be the quantiles of the
// sorted replicates, with BCa's levels recomputed here from z0 and the acceleration (Efron).
TEST(Bootstrap, IntervalsAreQuantilesOfTheSortedReplicates) {
  std::mt19937_64 engine(17);
  std::lognormal_distribution<double> lognormal(0.0, 1.0);
  std::vector<double> x(150);
  for (double& v : x) v = std::round(lognormal(engine) * 100) / 100;  // ties for the median
  for (BootstrapStatistic s : {BootstrapStatistic::mean, BootstrapStatistic::median}) {
    const BootstrapOptions o = options(3001, 9);
    const BootstrapInterval ci = bootstrap_interval(x, s, o, {5});
    std::vector<double> reps = bootstrap_replicates(x, s, o, {5});
    std::sort(reps.begin(), reps.end());
    // Type-7 quantile of the sorted replicates, written out here.
    const auto q = [&](double p) {
      const double h = double(reps.size() - 1) * p;
      const auto lo = static_cast<std::size_t>(std::floor(h));
      if (lo + 1 >= reps.size() || h == double(lo) || reps[lo] == reps[lo + 1]) return reps[lo];
      return reps[lo] + (h - double(lo)) * (reps[lo + 1] - reps[lo]);
    };
    const double alpha = 1.0 - o.level;  // not exactly 0.05, as in the library
    EXPECT_EQ(ci.percentile.lower, q(alpha / 2));
    EXPECT_EQ(ci.percentile.upper, q(1 - alpha / 2));
    ASSERT_EQ(ci.bca_status, BcaStatus::ok);
    const double below =
        double(std::lower_bound(reps.begin(), reps.end(), ci.estimate) - reps.begin());
    const double ties = double(std::upper_bound(reps.begin(), reps.end(), ci.estimate) -
                               std::lower_bound(reps.begin(), reps.end(), ci.estimate));
    EXPECT_EQ(ci.z0, normal_quantile((below + 0.5 * ties) / double(reps.size())));
    for (int k = 0; k < 2; ++k) {
      const double w = ci.z0 + normal_quantile(k == 0 ? alpha / 2 : 1 - alpha / 2);
      const double level = normal_cdf(ci.z0 + w / (1.0 - ci.acceleration * w));
      EXPECT_EQ(k == 0 ? ci.bca.lower : ci.bca.upper, q(level)) << int(s) << " " << k;
    }
  }
}

TEST(Bootstrap, NinetyFivePercentIntervalsCoverTheTrueMean) {
  // 400 datasets of 100 values: normal (mean 5) and exponential (mean 1), 1000 resamples each.
  std::mt19937_64 engine(14);
  std::normal_distribution<double> normal(5.0, 2.0);
  std::exponential_distribution<double> exponential(1.0);
  int covered[2][2] = {{0, 0}, {0, 0}};  // [distribution][percentile, bca]
  for (int d = 0; d < kCoverageDatasets; ++d) {
    std::vector<double> x(100), y(100);
    for (double& v : x) v = normal(engine);
    for (double& v : y) v = exponential(engine);
    const double truth[2] = {5.0, 1.0};
    const std::vector<double>* data[2] = {&x, &y};
    for (int k = 0; k < 2; ++k) {
      const BootstrapInterval ci = bootstrap_interval(*data[k], BootstrapStatistic::mean,
                                                      options(1000, 100 + std::uint64_t(d)), {0});
      covered[k][0] += ci.percentile.lower <= truth[k] && truth[k] <= ci.percentile.upper;
      covered[k][1] += ci.bca.lower <= truth[k] && truth[k] <= ci.bca.upper;
    }
  }
  for (int k = 0; k < 2; ++k) {
    for (int m = 0; m < 2; ++m) {
      const double coverage = double(covered[k][m]) / kCoverageDatasets;
      EXPECT_GE(coverage, kCoverageLow) << "distribution " << k << " method " << m;
      EXPECT_LE(coverage, kCoverageHigh) << "distribution " << k << " method " << m;
    }
  }
}

TEST(Bootstrap, MedianReplicatesFollowTheExactBootstrapDistribution) {
  // For n odd and distinct values x_(1) < ... < x_(n), the resample median is <= x_(k) exactly
  // when at least (n + 1) / 2 of the n draws land on the k smallest values:
  // P = P(Binomial(n, k / n) >= (n + 1) / 2).
  const std::size_t n = 101, resamples = 10000;
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = double((i * 37) % n);  // 0..100, shuffled
  const std::vector<double> reps =
      bootstrap_replicates(x, BootstrapStatistic::median, options(resamples), {34});
  ASSERT_EQ(reps.size(), resamples);
  for (double r : reps)
    EXPECT_EQ(r, std::floor(r)) << "a resample median of odd n is a sample value";
  for (std::size_t k : {40u, 45u, 50u, 51u, 55u, 60u}) {
    const double p = double(k) / double(n);
    double exact = 0.0;  // P(Binomial(n, p) >= 51)
    for (std::size_t j = (n + 1) / 2; j <= n; ++j) {
      exact += std::exp(std::lgamma(double(n) + 1) - std::lgamma(double(j) + 1) -
                        std::lgamma(double(n - j) + 1) + double(j) * std::log(p) +
                        double(n - j) * std::log1p(-p));
    }
    const double observed = double(std::count_if(reps.begin(), reps.end(),
                                                 [&](double r) { return r <= double(k - 1); })) /
                            double(resamples);
    const double sd = std::sqrt(exact * (1 - exact) / double(resamples));
    EXPECT_NEAR(observed, exact, kFrequencySds * sd + 1e-4) << "k = " << k;
  }
}

TEST(Bootstrap, ResampledIndicesAreUniform) {
  // One-hot samples: the mean of a resample of {1, 0, ..., 0} is (draws of index 0) / n, which
  // is Binomial(n, 1/n) / n when the indices are uniform and independent. Small n exercise the
  // batched multiply-shift (3 indices per 64-bit word) and its rejection threshold.
  const std::size_t resamples = 20000;
  for (std::size_t n : {2u, 3u, 5u, 7u}) {
    std::vector<double> x(n, 0.0);
    x[0] = 1.0;
    const std::vector<double> reps =
        bootstrap_replicates(x, BootstrapStatistic::mean, options(resamples), {89});
    for (std::size_t k = 0; k <= 2; ++k) {
      const double p = 1.0 / double(n);
      const double exact = std::exp(std::lgamma(double(n) + 1) - std::lgamma(double(k) + 1) -
                                    std::lgamma(double(n - k) + 1)) *
                           std::pow(p, double(k)) * std::pow(1 - p, double(n - k));
      const double observed =
          double(std::count_if(reps.begin(), reps.end(),
                               [&](double r) { return std::round(r * double(n)) == double(k); })) /
          double(resamples);
      const double sd = std::sqrt(exact * (1 - exact) / double(resamples));
      EXPECT_NEAR(observed, exact, kFrequencySds * sd + 1e-4) << "n = " << n << ", k = " << k;
    }
  }
}

TEST(Bootstrap, MeanReplicatesHaveThePlugInVariance) {
  const std::vector<double> x = normal_sample(1000, 3.0, 1.5, 15);
  const std::vector<double> reps =
      bootstrap_replicates(x, BootstrapStatistic::mean, options(10000), {0});
  double plug_in = 0.0;
  for (double v : x) plug_in += (v - sample_mean(x)) * (v - sample_mean(x));
  plug_in /= double(x.size()) * double(x.size());
  // The replicates' mean is the sample mean up to 5 Monte Carlo sd; their variance within 5%.
  EXPECT_NEAR(sample_mean(reps), sample_mean(x), 5.0 * std::sqrt(plug_in / 10000.0));
  EXPECT_NEAR(std::pow(sample_sd(reps), 2), plug_in, 0.05 * plug_in);
}

TEST(Bootstrap, SameSeedSameIntervalOnOneAndTwoThreads) {
  const std::vector<double> x = normal_sample(5000, 1.0, 1.0, 16);
  const std::vector<double> y = normal_sample(3000, 1.2, 1.0, 17);
  for (BootstrapStatistic s : {BootstrapStatistic::mean, BootstrapStatistic::median}) {
    const auto one = bootstrap_replicates(x, s, options(2000, 99, 1), {56});
    const auto two = bootstrap_replicates(x, s, options(2000, 99, 2), {56});
    EXPECT_EQ(one, two);
    const BootstrapInterval a = bootstrap_interval(x, s, options(2000, 99, 1), {56});
    const BootstrapInterval b = bootstrap_interval(x, s, options(2000, 99, 2), {56});
    EXPECT_EQ(a.percentile, b.percentile);
    EXPECT_EQ(a.bca, b.bca);
  }
  const BootstrapInterval d1 = bootstrap_mean_difference(x, y, options(2000, 99, 1), {2}, {3});
  const BootstrapInterval d2 = bootstrap_mean_difference(x, y, options(2000, 99, 2), {2}, {3});
  EXPECT_EQ(d1.percentile, d2.percentile);
  EXPECT_EQ(d1.bca, d2.bca);
  // Another seed or another stream gives other resamples.
  EXPECT_NE(bootstrap_replicates(x, BootstrapStatistic::mean, options(100, 98), {56}),
            bootstrap_replicates(x, BootstrapStatistic::mean, options(100, 99), {56}));
  EXPECT_NE(bootstrap_replicates(x, BootstrapStatistic::mean, options(100, 99), {57}),
            bootstrap_replicates(x, BootstrapStatistic::mean, options(100, 99), {56}));
}

TEST(Bootstrap, DifferenceOfMeansIsBMinusA) {
  const std::vector<double> a = normal_sample(400, 2.0, 1.0, 18);
  std::vector<double> b = normal_sample(300, 2.0, 1.0, 19);
  for (double& v : b) v += 1.0;
  const BootstrapInterval d = bootstrap_mean_difference(a, b, options(5000), {2}, {3});
  EXPECT_DOUBLE_EQ(d.estimate, sample_mean(b) - sample_mean(a));
  // Analytic: sqrt(s_a^2 / n_a + s_b^2 / n_b) * 1.96; bootstrap within 10% of the half-width.
  const double half =
      1.959964 * std::sqrt(std::pow(sample_sd(a), 2) / 400 + std::pow(sample_sd(b), 2) / 300);
  EXPECT_NEAR(d.percentile.lower, d.estimate - half, 0.1 * half);
  EXPECT_NEAR(d.percentile.upper, d.estimate + half, 0.1 * half);
  EXPECT_NEAR(d.bca.lower, d.estimate - half, 0.1 * half);
  EXPECT_NEAR(d.bca.upper, d.estimate + half, 0.1 * half);
}

TEST(Bootstrap, ConstantAndSingleValueSamplesAreDegenerate) {
  for (const std::vector<double>& x : {std::vector<double>{0.25}, std::vector<double>(50, 0.25)}) {
    for (BootstrapStatistic s : {BootstrapStatistic::mean, BootstrapStatistic::median}) {
      const BootstrapInterval ci = bootstrap_interval(x, s, options(200), {0});
      EXPECT_EQ(ci.estimate, 0.25);
      EXPECT_EQ(ci.percentile, (ConfidenceInterval{0.25, 0.25}));
      EXPECT_EQ(ci.bca, (ConfidenceInterval{0.25, 0.25}));
      EXPECT_EQ(ci.bca_status, BcaStatus::degenerate);
    }
  }
}

TEST(Bootstrap, MedianWithInfiniteValues) {
  // 30 of 50 values +inf (not resisted): the median is +inf and so are the intervals' ends.
  std::vector<double> x(50, kInf);
  for (int i = 0; i < 20; ++i) x[std::size_t(i)] = 1.0 + i;
  const BootstrapInterval ci =
      bootstrap_interval(x, BootstrapStatistic::median, options(2000), {1});
  EXPECT_EQ(ci.estimate, kInf);
  EXPECT_EQ(ci.percentile.upper, kInf);
  EXPECT_EQ(ci.bca.upper, kInf);
  EXPECT_FALSE(std::isnan(ci.percentile.lower));
  EXPECT_FALSE(std::isnan(ci.bca.lower));
  EXPECT_EQ(ci.bca_status, BcaStatus::percentile_fallback);
  // 20 of 50 infinite: a finite median whose upper end may be +inf; no NaN anywhere.
  std::vector<double> y(50, kInf);
  for (int i = 0; i < 30; ++i) y[std::size_t(i)] = 1.0 + i;
  const BootstrapInterval cy =
      bootstrap_interval(y, BootstrapStatistic::median, options(2000), {1});
  EXPECT_EQ(cy.estimate, 25.5);
  for (double v : {cy.percentile.lower, cy.percentile.upper, cy.bca.lower, cy.bca.upper})
    EXPECT_FALSE(std::isnan(v));
  EXPECT_EQ(sample_median(y), 25.5);
}

TEST(Bootstrap, BadInputIsRejected) {
  const std::vector<double> empty, nan = {1.0, std::nan("")}, inf = {1.0, kInf},
                                   both = {-kInf, kInf};
  EXPECT_THROW(bootstrap_interval(empty, BootstrapStatistic::mean, options(100), {}),
               std::invalid_argument);
  EXPECT_THROW(bootstrap_interval(nan, BootstrapStatistic::median, options(100), {}),
               std::invalid_argument);
  EXPECT_THROW(bootstrap_interval(inf, BootstrapStatistic::mean, options(100), {}),
               std::invalid_argument);
  EXPECT_THROW(bootstrap_interval(both, BootstrapStatistic::median, options(100), {}),
               std::invalid_argument);
  EXPECT_THROW(bootstrap_interval(inf, BootstrapStatistic::median, options(0), {}),
               std::invalid_argument);
  BootstrapOptions bad = options(100);
  bad.level = 1.0;
  EXPECT_THROW(bootstrap_interval(inf, BootstrapStatistic::median, bad, {}), std::invalid_argument);
  EXPECT_THROW(bootstrap_mean_difference(empty, inf, options(100), {}, {}), std::invalid_argument);
}

TEST(SampleMedian, EvenAndOddCounts) {
  EXPECT_EQ(sample_median(std::vector<double>{3, 1, 2}), 2.0);
  EXPECT_EQ(sample_median(std::vector<double>{4, 1, 3, 2}), 2.5);
  EXPECT_EQ(sample_median(std::vector<double>{1, kInf}), kInf);
  EXPECT_EQ(sample_median(std::vector<double>{kInf, kInf, 1}), kInf);
}

}  // namespace

namespace gwsweep {
namespace {

// Hardening item 8: a sample whose values are all equal has exactly that mean, and its
// intervals are [value, value] (the raw sum left the mean off in its last digits, and the
// interval excluded its own estimate).
TEST(BootstrapConstantSample, MeanAndIntervalsAreTheValueExactly) {
  for (const double value : {16.385265994571636, 0.1, -3.0e-7, 12345.678901234567}) {
    const std::vector<double> values(137, value);
    EXPECT_EQ(sample_mean(values), value);
    BootstrapOptions options;
    options.resamples = 500;
    const BootstrapInterval mean =
        bootstrap_interval(values, BootstrapStatistic::mean, options, {});
    EXPECT_EQ(mean.percentile.lower, value);
    EXPECT_EQ(mean.percentile.upper, value);
    EXPECT_EQ(mean.estimate, value);
    EXPECT_EQ(mean.bca.lower, value);
    EXPECT_EQ(mean.bca.upper, value);
    const BootstrapInterval diff = bootstrap_mean_difference(values, values, options, {0}, {10});
    EXPECT_EQ(diff.percentile.lower, 0.0);
    EXPECT_EQ(diff.percentile.upper, 0.0);
  }
}

}  // namespace
}  // namespace gwsweep

namespace gwsweep {
namespace {

// A batch gives each job what a call of its own gives, bit for bit, for small jobs (one thread
// per job) and a large one (parallel resamples), on 1 and 2 threads; an error names its job.
TEST(BootstrapIntervals, BatchEqualsOneCallPerJob) {
  std::mt19937_64 engine(31);
  std::lognormal_distribution<double> lognormal(0.0, 1.0);
  std::vector<std::vector<double>> samples;
  for (std::size_t n : {1u, 2u, 7u, 200u, 70000u}) {
    samples.emplace_back(n);
    for (double& v : samples.back()) v = lognormal(engine);
  }
  std::vector<BootstrapJob> jobs;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    jobs.push_back({samples[k], BootstrapStatistic::mean, {k}, "mean"});
    jobs.push_back({samples[k], BootstrapStatistic::median, {100 + k}, "median"});
  }
  for (int threads : {1, 2}) {
    BootstrapOptions o;
    o.resamples = 500;
    o.threads = threads;
    const std::vector<BootstrapInterval> batch = bootstrap_intervals(jobs, o);
    ASSERT_EQ(batch.size(), jobs.size());
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      const BootstrapInterval one =
          bootstrap_interval(jobs[k].values, jobs[k].statistic, o, jobs[k].stream);
      EXPECT_EQ(batch[k].percentile, one.percentile) << k;
      EXPECT_EQ(batch[k].bca, one.bca) << k;
    }
  }
  const std::vector<double> bad = {1.0, std::nan("")};
  jobs.push_back({bad, BootstrapStatistic::mean, {9}, "metric 'q_x'"});
  jobs.push_back({{}, BootstrapStatistic::mean, {9}, "metric 'q_y'"});
  BootstrapOptions o;
  o.resamples = 100;
  try {
    bootstrap_intervals(jobs, o);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "metric 'q_x': bootstrap: NaN in the sample");
  }
}

}  // namespace
}  // namespace gwsweep
