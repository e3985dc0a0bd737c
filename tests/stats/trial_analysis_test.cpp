// The trials analysis against known answers: hand-computed estimates and contact spreads; the
// trial as the resampling unit (identical replicates add nothing to the cluster bootstrap, unlike
// a naive replicate bootstrap); the cluster bootstrap against its exact distribution (all n^n x
// n^n resamples enumerated); the permutation p-value against exact answers (complete separation,
// identical levels, brute-force enumeration) and against a brute-force Monte Carlo permutation;
// bit-identical results on 1 and 2 threads; +inf values and undefined cases, never NaN.
//
// The reference computations in this file are written independently of stats/trial_analysis.cpp:
// they flatten the replicates of the chosen trials into one list and apply the statistic to it.

#include "stats/trial_analysis.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace {

using namespace gwsweep;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Tolerances, each with its reason.
// Hand computations: a few roundings of small exact numbers.
constexpr double kHandTolerance = 1e-12;
// Monte Carlo proportions (quantile levels, p-values, undefined fractions): 5 binomial sd.
constexpr double kSds = 5.0;

using Trials = std::vector<TrialValues>;

Trials trials(std::vector<std::vector<double>> values) {
  Trials out;
  for (auto& v : values) out.push_back(TrialValues{std::move(v)});
  return out;
}

CompareOptions options(TrialStatistic statistic, std::size_t resamples = 2000,
                       std::size_t permutations = 2000, std::uint64_t seed = 7, int threads = 0) {
  CompareOptions o;
  o.statistic = statistic;
  o.resamples = resamples;
  o.permutations = permutations;
  o.seed = seed;
  o.threads = threads;
  return o;
}

// --- Independent references -------------------------------------------------------------------

// The statistic of the flat list of all replicates of `chosen` (nullopt: undefined).
std::optional<double> reference_statistic(const std::vector<const TrialValues*>& chosen,
                                          TrialStatistic statistic) {
  std::vector<double> all;
  for (const TrialValues* t : chosen)
    all.insert(all.end(), t->replicates.begin(), t->replicates.end());
  if (statistic == TrialStatistic::median) {
    std::sort(all.begin(), all.end());
    const std::size_t n = all.size();
    const double low = all[(n - 1) / 2], high = all[n / 2];
    if (std::isinf(low) || std::isinf(high)) return std::max(low, high);
    return (low + high) / 2;
  }
  double sum = 0.0;
  std::size_t count = 0;
  for (double v : all) {
    if (statistic == TrialStatistic::mean) {
      if (std::isfinite(v)) {
        sum += v;
        ++count;
      }
    } else {
      sum += std::isinf(v) ? 0.0 : 1.0 / v;
      ++count;
    }
  }
  if (count == 0) return std::nullopt;
  return sum / double(count);
}

std::optional<double> reference_difference(const std::vector<const TrialValues*>& a,
                                           const std::vector<const TrialValues*>& b,
                                           TrialStatistic statistic) {
  const auto sa = reference_statistic(a, statistic), sb = reference_statistic(b, statistic);
  if (!sa || !sb) return std::nullopt;
  if (std::isinf(*sa) && *sa == *sb) return std::nullopt;
  return *sb - *sa;
}

double threshold_of(double d_obs) {
  const double m = std::fabs(d_obs);
  return std::isinf(m) ? kInf : m - 1e-12 * std::max(1.0, m);
}

// Exact permutation p-value by enumerating every subset of the pooled trials of size |a| (bit
// masks): #{defined, |d| >= threshold} / #{defined}; also the number of undefined assignments.
struct BruteForcePermutation {
  double p = 0.0;
  std::size_t total = 0;
  std::size_t undefined = 0;
};

BruteForcePermutation brute_force_exact(const Trials& a, const Trials& b,
                                        TrialStatistic statistic) {
  std::vector<const TrialValues*> pooled;
  for (const auto& t : a) pooled.push_back(&t);
  for (const auto& t : b) pooled.push_back(&t);
  std::vector<const TrialValues*> obs_a(pooled.begin(), pooled.begin() + std::ptrdiff_t(a.size()));
  std::vector<const TrialValues*> obs_b(pooled.begin() + std::ptrdiff_t(a.size()), pooled.end());
  const double threshold = threshold_of(*reference_difference(obs_a, obs_b, statistic));
  const std::size_t n = pooled.size();
  BruteForcePermutation out;
  std::size_t defined = 0, extreme = 0;
  for (std::uint32_t mask = 0; mask < (1u << n); ++mask) {
    if (std::size_t(std::popcount(mask)) != a.size()) continue;
    std::vector<const TrialValues*> sa, sb;
    for (std::size_t t = 0; t < n; ++t) ((mask >> t) & 1u ? sa : sb).push_back(pooled[t]);
    ++out.total;
    const auto d = reference_difference(sa, sb, statistic);
    if (!d) {
      ++out.undefined;
      continue;
    }
    ++defined;
    if (std::fabs(*d) >= threshold) ++extreme;
  }
  out.p = double(extreme) / double(defined);
  return out;
}

// Monte Carlo permutation p-value with std::mt19937_64 shuffles of whole trials.
double brute_force_monte_carlo(const Trials& a, const Trials& b, TrialStatistic statistic,
                               std::size_t permutations, std::uint64_t seed) {
  std::vector<const TrialValues*> pooled;
  for (const auto& t : a) pooled.push_back(&t);
  for (const auto& t : b) pooled.push_back(&t);
  auto split = [&](const std::vector<const TrialValues*>& order) {
    std::vector<const TrialValues*> sa(order.begin(), order.begin() + std::ptrdiff_t(a.size()));
    std::vector<const TrialValues*> sb(order.begin() + std::ptrdiff_t(a.size()), order.end());
    return reference_difference(sa, sb, statistic);
  };
  const double threshold = threshold_of(*split(pooled));
  std::mt19937_64 engine(seed);
  std::size_t extreme = 0, defined = 0;
  std::vector<const TrialValues*> order = pooled;
  for (std::size_t p = 0; p < permutations; ++p) {
    std::shuffle(order.begin(), order.end(), engine);
    const auto d = split(order);
    if (!d) continue;
    ++defined;
    if (std::fabs(*d) >= threshold) ++extreme;
  }
  return double(1 + extreme) / double(1 + defined);
}

// Type-7 percentile of a sorted vector (the test's own).
double type7(const std::vector<double>& sorted, double p) {
  const double h = double(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - double(lo)) * (sorted[lo + 1] - sorted[lo]);
}

// The exact quantile function of an equally weighted discrete distribution (sorted atoms): the
// smallest x with F(x) >= u.
double exact_quantile(const std::vector<double>& sorted, double u) {
  u = std::clamp(u, 0.0, 1.0);
  const double position = std::ceil(u * double(sorted.size()));
  const auto index = static_cast<std::size_t>(std::max(1.0, position)) - 1;
  return sorted[std::min(index, sorted.size() - 1)];
}

// The Monte Carlo percentile interval of `r` against the exact bootstrap distribution (sorted,
// equally weighted atoms): the alpha/2 quantile of `kept` Monte Carlo values lies between the exact
// quantiles at alpha/2 -+ delta, delta being 5 binomial sd of an empirical distribution function
// at `kept` values plus two order statistics (the interpolation's reach).
void expect_within_exact_quantiles(const std::vector<double>& exact, const CompareResult& r,
                                   std::size_t kept) {
  const double alpha = 1.0 - r.level;
  for (double p : {alpha / 2, 1 - alpha / 2}) {
    const double delta = kSds * std::sqrt(p * (1 - p) / double(kept)) + 2.0 / double(kept);
    const double mc = p < 0.5 ? r.ci_low : r.ci_high;
    EXPECT_GE(mc, exact_quantile(exact, p - delta) - kHandTolerance) << "p " << p;
    EXPECT_LE(mc, exact_quantile(exact, p + delta) + kHandTolerance) << "p " << p;
  }
}

// The exact bootstrap distribution of the difference for 3 trials per level: all 27 x 27
// equally likely resamples, the undefined ones left out; sorted.
std::vector<double> exact_bootstrap_3x3(const Trials& a, const Trials& b,
                                        TrialStatistic statistic) {
  std::vector<double> exact;
  for (int ia = 0; ia < 27; ++ia) {
    const std::vector<const TrialValues*> ra = {&a[ia % 3], &a[ia / 3 % 3], &a[ia / 9]};
    for (int ib = 0; ib < 27; ++ib) {
      const std::vector<const TrialValues*> rb = {&b[ib % 3], &b[ib / 3 % 3], &b[ib / 9]};
      if (const auto d = reference_difference(ra, rb, statistic)) exact.push_back(*d);
    }
  }
  std::sort(exact.begin(), exact.end());
  return exact;
}

void expect_no_nan(const CompareResult& r) {
  EXPECT_FALSE(std::isnan(r.ci_low));
  EXPECT_FALSE(std::isnan(r.ci_high));
  EXPECT_FALSE(std::isnan(r.p_value));
  for (const std::optional<double>& x : {r.estimate_a, r.estimate_b, r.difference}) {
    if (x) {
      EXPECT_FALSE(std::isnan(*x));
    }
  }
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }
std::uint64_t bits(std::optional<double> x) { return x ? bits(*x) : 0x7ff8dead00000000ull; }

// Normal trials with 1 to 5 replicates each (replicates scattered around the trial's value).
Trials normal_trials(std::size_t count, double shift, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_int_distribution<int> replicates(1, 5);
  Trials out;
  for (std::size_t t = 0; t < count; ++t) {
    const double centre = shift + normal(engine);
    TrialValues trial;
    const int r = replicates(engine);
    for (int i = 0; i < r; ++i) trial.replicates.push_back(centre + 0.3 * normal(engine));
    out.push_back(trial);
  }
  return out;
}

// --- Hand computations ------------------------------------------------------------------------

TEST(TrialAnalysis, EstimatesPoolReplicatesByHand) {
  // A: replicates {1, 3} and {5}; B: {2, +inf} and {8, 10}.
  const Trials a = trials({{1.0, 3.0}, {5.0}});
  const Trials b = trials({{2.0, kInf}, {8.0, 10.0}});

  // mean: A pools 1, 3, 5 -> 3 (the mean of the trial means would be 3.5); B pools the finite
  // 2, 8, 10 -> 20/3 and counts one +inf.
  const CompareResult mean = compare_levels(a, b, options(TrialStatistic::mean));
  ASSERT_TRUE(mean.estimate_a && mean.estimate_b && mean.difference);
  EXPECT_NEAR(*mean.estimate_a, 3.0, kHandTolerance);
  EXPECT_NEAR(*mean.estimate_b, 20.0 / 3.0, kHandTolerance);
  EXPECT_NEAR(*mean.difference, 20.0 / 3.0 - 3.0, kHandTolerance);
  EXPECT_EQ(mean.trials_a, 2u);
  EXPECT_EQ(mean.trials_b, 2u);
  EXPECT_EQ(mean.replicates_a, 3u);
  EXPECT_EQ(mean.replicates_b, 4u);
  EXPECT_EQ(mean.infinite_a, 0u);
  EXPECT_EQ(mean.infinite_b, 1u);
  EXPECT_TRUE(mean.defined);

  // median: A {1, 3, 5} -> 3; B {2, 8, 10, +inf} -> (8 + 10) / 2 = 9.
  const CompareResult median = compare_levels(a, b, options(TrialStatistic::median));
  ASSERT_TRUE(median.difference);
  EXPECT_EQ(*median.estimate_a, 3.0);
  EXPECT_EQ(*median.estimate_b, 9.0);
  EXPECT_EQ(*median.difference, 6.0);

  // mean_resistance: A r = {1, 1/3, 1/5} -> 23/45; B r = {1/2, 0, 1/8, 1/10} -> 0.725/4.
  const CompareResult resistance = compare_levels(a, b, options(TrialStatistic::mean_resistance));
  ASSERT_TRUE(resistance.difference);
  EXPECT_NEAR(*resistance.estimate_a, 23.0 / 45.0, kHandTolerance);
  EXPECT_NEAR(*resistance.estimate_b, 0.725 / 4.0, kHandTolerance);
  EXPECT_NEAR(*resistance.difference, 0.725 / 4.0 - 23.0 / 45.0, kHandTolerance);

  // level_statistic agrees.
  EXPECT_NEAR(*level_statistic(b, TrialStatistic::mean), 20.0 / 3.0, kHandTolerance);
  EXPECT_EQ(*level_statistic(b, TrialStatistic::median), 9.0);
}

TEST(TrialAnalysis, OneReplicatePerTrialIsThePlainStatistic) {
  const Trials a = trials({{4.0}, {1.0}, {7.0}, {2.0}});
  EXPECT_NEAR(*level_statistic(a, TrialStatistic::mean), 3.5, kHandTolerance);
  EXPECT_EQ(*level_statistic(a, TrialStatistic::median), 3.0);  // (2 + 4) / 2
  EXPECT_NEAR(*level_statistic(a, TrialStatistic::mean_resistance),
              (0.25 + 1.0 + 1.0 / 7.0 + 0.5) / 4.0, kHandTolerance);
}

TEST(TrialAnalysis, MedianTreatsInfinityAsLargest) {
  EXPECT_EQ(*level_statistic(trials({{kInf, kInf}, {1.0}}), TrialStatistic::median), kInf);
  EXPECT_EQ(*level_statistic(trials({{kInf}, {1.0}}), TrialStatistic::median),
            kInf);  // (1 + inf)/2
  EXPECT_EQ(*level_statistic(trials({{kInf}, {1.0, 2.0}}), TrialStatistic::median), 2.0);
}

TEST(TrialAnalysis, MeanResistanceWithInfiniteValues) {
  // A: r = {0, 1/2} and {1/4} -> 0.25; B: all +inf -> 0. The mean of Q itself would exclude the
  // +inf values; the resistance counts them as r = 0.
  const Trials a = trials({{kInf, 2.0}, {4.0}});
  const Trials b = trials({{kInf}, {kInf, kInf}});
  const CompareResult r = compare_levels(a, b, options(TrialStatistic::mean_resistance));
  ASSERT_TRUE(r.defined);
  EXPECT_NEAR(*r.estimate_a, 0.25, kHandTolerance);
  EXPECT_EQ(*r.estimate_b, 0.0);
  EXPECT_NEAR(*r.difference, -0.25, kHandTolerance);
  EXPECT_EQ(r.infinite_a, 1u);
  EXPECT_EQ(r.infinite_b, 3u);
  // Both A trials have mean resistance 1/4 ((0 + 1/2)/2 and 1/4), so every resample of A pools
  // to 1/4 whatever its trial counts ((k/2 + (3 - k)/4) / (2k + 3 - k) = 1/4), and every
  // resample of B to 0: the interval is the point -1/4.
  EXPECT_NEAR(r.ci_low, -0.25, kHandTolerance);
  EXPECT_NEAR(r.ci_high, -0.25, kHandTolerance);
  EXPECT_EQ(r.verdict(), "holds");
  expect_no_nan(r);
  // Under `mean` the same B has no finite value.
  const CompareResult mean = compare_levels(a, b, options(TrialStatistic::mean));
  EXPECT_FALSE(mean.defined);
  EXPECT_FALSE(mean.estimate_b.has_value());
  expect_no_nan(mean);
}

// Hardening item 8 for analyze: a level whose values are all equal (here a value whose sums
// round: 16.385265994571636 summed 21 times is not 21 times it) has exactly that value as its
// mean, and an interval of its own value; the mean resistance likewise.
TEST(TrialAnalysis, AllEqualValuesGiveExactlyThatValue) {
  const double v = 16.385265994571636;
  const Trials a(7, TrialValues{std::vector<double>(3, v)});
  const Trials b(5, TrialValues{std::vector<double>(4, v)});
  double naive = 0.0;
  for (int i = 0; i < 21; ++i) naive += v;
  ASSERT_NE(naive / 21.0, v) << "the value no longer shows the rounding this test is about";
  for (TrialStatistic statistic : {TrialStatistic::mean, TrialStatistic::mean_resistance}) {
    const double expected = statistic == TrialStatistic::mean ? v : 1.0 / v;
    EXPECT_EQ(bits(*level_statistic(a, statistic)), bits(expected));
    const CompareResult r = compare_levels(a, b, options(statistic, 500, 200));
    ASSERT_TRUE(r.defined && r.estimate_a && r.estimate_b && r.difference);
    EXPECT_EQ(bits(*r.estimate_a), bits(expected));
    EXPECT_EQ(bits(*r.estimate_b), bits(expected));
    EXPECT_EQ(*r.difference, 0.0);
    EXPECT_EQ(r.ci_low, 0.0);
    EXPECT_EQ(r.ci_high, 0.0);
  }
}

TEST(TrialAnalysis, RejectsBadInput) {
  const Trials good = trials({{1.0}, {2.0}});
  const CompareOptions o = options(TrialStatistic::mean);
  EXPECT_THROW(compare_levels(Trials{}, good, o), std::invalid_argument);
  EXPECT_THROW(compare_levels(good, trials({{1.0}, {}}), o), std::invalid_argument);
  EXPECT_THROW(compare_levels(good, trials({{std::nan("")}}), o), std::invalid_argument);
  EXPECT_THROW(compare_levels(good, trials({{-kInf}}), o), std::invalid_argument);
  // mean_resistance: value 0 would be r = +inf; negative values have no resistance.
  const CompareOptions res = options(TrialStatistic::mean_resistance);
  EXPECT_THROW(compare_levels(good, trials({{1.0, 0.0}}), res), std::invalid_argument);
  EXPECT_THROW(compare_levels(good, trials({{-2.0}}), res), std::invalid_argument);
  EXPECT_THROW(level_statistic(trials({{0.0}}), TrialStatistic::mean_resistance),
               std::invalid_argument);
  EXPECT_NO_THROW(compare_levels(good, trials({{1.0, 0.0}}), o));  // 0 is fine for the mean
  CompareOptions bad = o;
  bad.level = 1.0;
  EXPECT_THROW(compare_levels(good, good, bad), std::invalid_argument);
  bad = o;
  bad.resamples = 0;
  EXPECT_THROW(compare_levels(good, good, bad), std::invalid_argument);
  bad = o;
  bad.permutations = 0;
  EXPECT_THROW(compare_levels(good, good, bad), std::invalid_argument);
}

TEST(ContactSpread, HandComputedRmsAndAxes) {
  // Finger 0: (0,0,0), (2,0,0): mean (1,0,0), RMS distance 1, sd (1, 0, 0).
  // Finger 1: (1,1,1), (1,5,4): mean (1,3,2.5), deviations (0, +-2, +-1.5), RMS distance 2.5,
  // sd (0, 2, 1.5).
  const std::vector<std::vector<Eigen::Vector3d>> contacts = {
      {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)},
      {Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(1, 5, 4)}};
  const SpreadResult s = contact_spread(contacts);
  ASSERT_EQ(s.per_finger_rms_3d.size(), 2u);
  EXPECT_NEAR(s.per_finger_rms_3d[0], 1.0, kHandTolerance);
  EXPECT_NEAR(s.per_finger_rms_3d[1], 2.5, kHandTolerance);
  // The mean of the per-finger values (not sqrt of the mean square, 1.904...).
  EXPECT_NEAR(s.rms_3d, 1.75, kHandTolerance);
  // Population sd (the sample sd would be sqrt(2) larger).
  EXPECT_NEAR(s.rms_axis[0], 0.5, kHandTolerance);
  EXPECT_NEAR(s.rms_axis[1], 1.0, kHandTolerance);
  EXPECT_NEAR(s.rms_axis[2], 0.75, kHandTolerance);
}

TEST(ContactSpread, ThreeTrialsAndErrors) {
  // One finger at (0,0,0), (3,0,0), (0,3,0): mean (1,1,0); squared distances 2, 5, 5 -> RMS
  // sqrt(4) = 2; sd x = sd y = sqrt((1 + 4 + 1)/3) = sqrt(2), sd z = 0.
  const std::vector<std::vector<ContactPoint>> contacts = {{{0, 0, 0}}, {{3, 0, 0}}, {{0, 3, 0}}};
  const SpreadResult s = contact_spread(contacts);
  EXPECT_NEAR(s.rms_3d, 2.0, kHandTolerance);
  EXPECT_NEAR(s.rms_axis[0], std::sqrt(2.0), kHandTolerance);
  EXPECT_NEAR(s.rms_axis[1], std::sqrt(2.0), kHandTolerance);
  EXPECT_EQ(s.rms_axis[2], 0.0);
  EXPECT_THROW(contact_spread(std::vector<std::vector<ContactPoint>>{}), std::invalid_argument);
  EXPECT_THROW(contact_spread(std::vector<std::vector<ContactPoint>>{{{0, 0, 0}}, {}}),
               std::invalid_argument);
  EXPECT_THROW(contact_spread(std::vector<std::vector<ContactPoint>>{{{0, kInf, 0}}}),
               std::invalid_argument);
  const std::vector<std::vector<Eigen::VectorXd>> two_d = {{Eigen::VectorXd::Zero(2)}};
  EXPECT_THROW(contact_spread(two_d), std::invalid_argument);
}

// --- The trial is the resampling unit ---------------------------------------------------------

TEST(TrialAnalysis, IdenticalReplicatesAddNothingToTheClusterBootstrap) {
  // 3 trials per level; every replicate of a trial equals the trial's value. Integer values keep
  // the pooled sums exact, so the pooled means equal the trial means to the bit.
  const std::vector<double> values_a = {1.0, 2.0, 6.0}, values_b = {4.0, 7.0, 9.0};
  Trials a1, b1, a50, b50;
  for (double v : values_a) {
    a1.push_back({{v}});
    a50.push_back({std::vector<double>(50, v)});
  }
  for (double v : values_b) {
    b1.push_back({{v}});
    b50.push_back({std::vector<double>(50, v)});
  }
  const CompareOptions o = options(TrialStatistic::mean, 10000, 1000, 11);
  const CompareResult single = compare_levels(a1, b1, o);
  const CompareResult cluster = compare_levels(a50, b50, o);
  ASSERT_TRUE(single.defined && cluster.defined);
  EXPECT_EQ(bits(cluster.ci_low), bits(single.ci_low));
  EXPECT_EQ(bits(cluster.ci_high), bits(single.ci_high));
  EXPECT_EQ(cluster.p_value, single.p_value);  // exact: C(6, 3) = 20 assignments either way
  EXPECT_TRUE(cluster.permutation_exact);
  EXPECT_EQ(cluster.permutations, 20u);

  // A naive bootstrap of the 150 replicates of each level as if independent.
  std::vector<double> pool_a, pool_b;
  for (const auto& t : a50) pool_a.insert(pool_a.end(), t.replicates.begin(), t.replicates.end());
  for (const auto& t : b50) pool_b.insert(pool_b.end(), t.replicates.begin(), t.replicates.end());
  std::mt19937_64 engine(5);
  std::uniform_int_distribution<std::size_t> pick_a(0, pool_a.size() - 1),
      pick_b(0, pool_b.size() - 1);
  std::vector<double> naive(10000);
  for (double& d : naive) {
    double sa = 0.0, sb = 0.0;
    for (std::size_t i = 0; i < pool_a.size(); ++i) sa += pool_a[pick_a(engine)];
    for (std::size_t i = 0; i < pool_b.size(); ++i) sb += pool_b[pick_b(engine)];
    d = sb / double(pool_b.size()) - sa / double(pool_a.size());
  }
  std::sort(naive.begin(), naive.end());
  const double naive_width = type7(naive, 0.975) - type7(naive, 0.025);
  const double cluster_width = cluster.ci_high - cluster.ci_low;
  // The naive interval is about sqrt(50) ~ 7 times narrower; require a factor 3.
  EXPECT_GT(cluster_width, 3.0 * naive_width)
      << "cluster " << cluster_width << ", naive " << naive_width;
}

// --- The bootstrap against its exact distribution ---------------------------------------------

TEST(TrialAnalysis, ClusterBootstrapMatchesTheExactBootstrapDistribution) {
  // 3 trials per level with unequal replicate counts (so the pooled mean weighs trials by their
  // counts, unlike the mean of trial means) and a +inf (excluded by the mean, largest for the
  // median, r = 0 for the mean resistance).
  const Trials a = trials({{1.0, 2.0}, {4.0}, {3.0, 7.5, 8.0}});
  const Trials b = trials({{2.5}, {6.0, 9.0}, {10.0, 11.0, 0.5, kInf}});
  const std::size_t resamples = 200000;
  for (TrialStatistic statistic :
       {TrialStatistic::mean, TrialStatistic::median, TrialStatistic::mean_resistance}) {
    SCOPED_TRACE(std::string(trial_statistic_name(statistic)));
    const std::vector<double> exact = exact_bootstrap_3x3(a, b, statistic);
    ASSERT_EQ(exact.size(), 729u);
    const CompareResult r = compare_levels(a, b, options(statistic, resamples, 100, 3));
    ASSERT_TRUE(r.defined);
    EXPECT_EQ(r.resamples_undefined, 0u);
    expect_within_exact_quantiles(exact, r, resamples);
    // The check is sharp: the band between the bounds (a few atoms) is much narrower than the
    // interval.
    EXPECT_LT(exact_quantile(exact, 0.04) - exact_quantile(exact, 0.01),
              0.5 * (r.ci_high - r.ci_low));
    // The estimate agrees with the reference.
    std::vector<const TrialValues*> all_a = {&a[0], &a[1], &a[2]}, all_b = {&b[0], &b[1], &b[2]};
    EXPECT_NEAR(*r.difference, *reference_difference(all_a, all_b, statistic), kHandTolerance);
  }
}

// --- Permutation p-values ---------------------------------------------------------------------

TEST(TrialAnalysis, CompleteSeparationGivesTheExactMinimum) {
  // 4 vs 4 trials, every A replicate below every B replicate: only the observed labelling and its
  // mirror reach |d_obs|, so p = 2 / C(8, 4) = 2/70.
  const Trials a = trials({{1.0, 1.5}, {2.0}, {3.0, 2.5, 3.5}, {4.0}});
  const Trials b = trials({{5.0}, {6.0, 6.5}, {7.0}, {8.0, 8.5, 7.5}});
  for (TrialStatistic statistic :
       {TrialStatistic::mean, TrialStatistic::median, TrialStatistic::mean_resistance}) {
    SCOPED_TRACE(std::string(trial_statistic_name(statistic)));
    const CompareResult r = compare_levels(a, b, options(statistic));
    ASSERT_TRUE(r.defined);
    EXPECT_TRUE(r.permutation_exact);
    EXPECT_EQ(r.permutations, 70u);
    EXPECT_EQ(r.permutations_undefined, 0u);
    EXPECT_EQ(r.p_value, brute_force_exact(a, b, statistic).p);
    if (statistic == TrialStatistic::median) {
      // The median is coarse: three other labellings (and their mirrors) reach |d_obs| = 4.5 too,
      // e.g. swapping A's {4} with B's {5} leaves the pooled medians 2.5 and 7: p = 8/70.
      EXPECT_DOUBLE_EQ(r.p_value, 8.0 / 70.0);
    } else {
      EXPECT_DOUBLE_EQ(r.p_value, 2.0 / 70.0);
    }
    EXPECT_EQ(r.verdict(), "holds");
  }
}

TEST(TrialAnalysis, IdenticalLevelsGivePOne) {
  const Trials a = trials({{1.0, 2.0}, {3.0}, {5.0, 5.0}});
  const CompareResult exact = compare_levels(a, a, options(TrialStatistic::mean));
  EXPECT_TRUE(exact.permutation_exact);
  EXPECT_EQ(exact.p_value, 1.0);
  EXPECT_EQ(exact.verdict(), "unclear");
  // Too many trials to enumerate (C(40, 20) > 2000): Monte Carlo, still exactly 1.
  const Trials many = normal_trials(20, 0.0, 3);
  const CompareResult mc = compare_levels(many, many, options(TrialStatistic::median));
  EXPECT_FALSE(mc.permutation_exact);
  EXPECT_EQ(mc.permutations, 2000u);
  EXPECT_EQ(mc.p_value, 1.0);
}

TEST(TrialAnalysis, ExactPermutationMatchesBruteForceEnumeration) {
  const Trials a = normal_trials(5, 0.0, 21);
  const Trials b = normal_trials(6, 0.8, 22);
  for (TrialStatistic statistic : {TrialStatistic::mean, TrialStatistic::median}) {
    SCOPED_TRACE(std::string(trial_statistic_name(statistic)));
    const CompareResult r = compare_levels(a, b, options(statistic, 100, 1000));
    const BruteForcePermutation reference = brute_force_exact(a, b, statistic);
    ASSERT_TRUE(r.permutation_exact);
    EXPECT_EQ(r.permutations, reference.total);  // C(11, 5) = 462
    EXPECT_EQ(r.permutations, 462u);
    EXPECT_DOUBLE_EQ(r.p_value, reference.p);
    EXPECT_GT(reference.p, 2.0 / 462.0);  // not the trivial extreme
  }
}

TEST(TrialAnalysis, MonteCarloPermutationMatchesBruteForce) {
  // 15 vs 15 trials: C(30, 15) = 1.6e8 assignments, far more than the 20,000 permutations.
  const Trials a = normal_trials(15, 0.0, 31);
  const Trials b = normal_trials(15, 0.6, 32);
  const std::size_t permutations = 20000, reference_permutations = 200000;
  for (TrialStatistic statistic : {TrialStatistic::mean, TrialStatistic::median}) {
    SCOPED_TRACE(std::string(trial_statistic_name(statistic)));
    const CompareResult r = compare_levels(a, b, options(statistic, 100, permutations, 9));
    ASSERT_TRUE(r.defined);
    EXPECT_FALSE(r.permutation_exact);
    EXPECT_EQ(r.permutations, permutations);
    const double reference = brute_force_monte_carlo(a, b, statistic, reference_permutations, 1234);
    // Both are binomial proportions around the same p.
    const double sd =
        std::sqrt(reference * (1 - reference) *
                  (1.0 / double(permutations) + 1.0 / double(reference_permutations)));
    EXPECT_NEAR(r.p_value, reference, kSds * sd + 1.0 / double(permutations));
    // The case is informative: p is neither trivially small nor near 1.
    EXPECT_GT(reference, 0.005);
    EXPECT_LT(reference, 0.5);
  }
}

TEST(TrialAnalysis, MonteCarloPermutationMatchesTheExactP) {
  // 10 vs 10 trials: C(20, 10) = 184,756 assignments, enumerated (brute force in the test and
  // the exact path) and sampled (150,000 Monte Carlo permutations, fewer than the assignments).
  // The sampling must be uniform over the labellings: 5 binomial sd at 150,000 is about 0.005.
  const Trials a = normal_trials(10, 0.0, 51);
  const Trials b = normal_trials(10, 0.5, 52);
  const BruteForcePermutation reference = brute_force_exact(a, b, TrialStatistic::mean);
  ASSERT_EQ(reference.total, 184756u);
  const CompareResult exact = compare_levels(a, b, options(TrialStatistic::mean, 100, 200000));
  ASSERT_TRUE(exact.permutation_exact);
  EXPECT_EQ(exact.permutations, 184756u);
  EXPECT_DOUBLE_EQ(exact.p_value, reference.p);
  const std::size_t permutations = 150000;
  const CompareResult mc =
      compare_levels(a, b, options(TrialStatistic::mean, 100, permutations, 8));
  ASSERT_FALSE(mc.permutation_exact);
  const double sd = std::sqrt(reference.p * (1 - reference.p) / double(permutations));
  EXPECT_NEAR(mc.p_value, reference.p, kSds * sd + 1.0 / double(permutations));
  EXPECT_GT(reference.p, 0.01);
  EXPECT_LT(reference.p, 0.5);
}

// --- Reproducibility --------------------------------------------------------------------------

TEST(TrialAnalysis, OneAndTwoThreadsGiveTheSameBits) {
  const Trials a = normal_trials(15, 0.0, 41);
  Trials b = normal_trials(14, 0.4, 42);
  b[3].replicates.push_back(kInf);  // exercised by every statistic
  for (TrialStatistic statistic :
       {TrialStatistic::mean, TrialStatistic::median, TrialStatistic::mean_resistance}) {
    SCOPED_TRACE(std::string(trial_statistic_name(statistic)));
    // mean_resistance needs positive values.
    Trials pa = a, pb = b;
    if (statistic == TrialStatistic::mean_resistance) {
      for (Trials* level : {&pa, &pb}) {
        for (auto& t : *level) {
          for (double& v : t.replicates) v = std::isinf(v) ? v : std::exp(v);
        }
      }
    }
    const CompareResult one = compare_levels(pa, pb, options(statistic, 3001, 2999, 5, 1));
    const CompareResult two = compare_levels(pa, pb, options(statistic, 3001, 2999, 5, 2));
    ASSERT_TRUE(one.defined);
    EXPECT_FALSE(one.permutation_exact);
    EXPECT_EQ(bits(one.estimate_a), bits(two.estimate_a));
    EXPECT_EQ(bits(one.estimate_b), bits(two.estimate_b));
    EXPECT_EQ(bits(one.difference), bits(two.difference));
    EXPECT_EQ(bits(one.ci_low), bits(two.ci_low));
    EXPECT_EQ(bits(one.ci_high), bits(two.ci_high));
    EXPECT_EQ(bits(one.p_value), bits(two.p_value));
    EXPECT_EQ(one.resamples_undefined, two.resamples_undefined);
    EXPECT_EQ(one.permutations_undefined, two.permutations_undefined);
    // And the seed matters (the comparison above is not vacuous).
    const CompareResult other = compare_levels(pa, pb, options(statistic, 3001, 2999, 6, 2));
    EXPECT_TRUE(other.ci_low != one.ci_low || other.ci_high != one.ci_high);
  }
  // Exact enumeration split over threads gives the same counts.
  const Trials small_a = normal_trials(6, 0.0, 43), small_b = normal_trials(7, 0.5, 44);
  const CompareResult e1 =
      compare_levels(small_a, small_b, options(TrialStatistic::median, 500, 5000, 1, 1));
  const CompareResult e2 =
      compare_levels(small_a, small_b, options(TrialStatistic::median, 500, 5000, 1, 2));
  ASSERT_TRUE(e1.permutation_exact);
  EXPECT_EQ(e1.permutations, 1716u);  // C(13, 6)
  EXPECT_EQ(bits(e1.p_value), bits(e2.p_value));
  EXPECT_EQ(bits(e1.ci_low), bits(e2.ci_low));
  EXPECT_EQ(bits(e1.ci_high), bits(e2.ci_high));
}

// --- Undefined cases --------------------------------------------------------------------------

TEST(TrialAnalysis, LevelWithoutFiniteValuesIsNotDefined) {
  const Trials a = trials({{kInf, kInf}, {kInf}});
  const Trials b = trials({{1.0}, {2.0}});
  const CompareResult r = compare_levels(a, b, options(TrialStatistic::mean));
  EXPECT_FALSE(r.defined);
  EXPECT_FALSE(r.estimate_a.has_value());
  ASSERT_TRUE(r.estimate_b.has_value());
  EXPECT_NEAR(*r.estimate_b, 1.5, kHandTolerance);
  EXPECT_FALSE(r.difference.has_value());
  EXPECT_FALSE(r.reason.empty());
  EXPECT_EQ(r.verdict(), "unclear");
  EXPECT_EQ(r.infinite_a, 3u);
  expect_no_nan(r);
  EXPECT_FALSE(level_statistic(a, TrialStatistic::mean).has_value());
  // The median of the same data is defined (+inf for A) and the difference is -inf.
  const CompareResult median = compare_levels(a, b, options(TrialStatistic::median));
  ASSERT_TRUE(median.difference.has_value());
  EXPECT_EQ(*median.difference, -kInf);
  expect_no_nan(median);
  // Two +inf medians: inf - inf is undefined.
  const CompareResult both = compare_levels(a, a, options(TrialStatistic::median));
  EXPECT_FALSE(both.difference.has_value());
  EXPECT_FALSE(both.defined);
  expect_no_nan(both);
}

TEST(TrialAnalysis, UndefinedResamplesAreDroppedAndCounted) {
  // A: 1 finite trial of 3; B: 2 of 3. A resample is undefined when A draws no finite trial
  // ((2/3)^3) or B draws none ((1/3)^3): 1 - (19/27)(26/27) = 235/729 of them.
  const Trials a = trials({{kInf}, {kInf, kInf}, {2.0, 3.0}});
  const Trials b = trials({{5.0}, {kInf}, {6.0, kInf}});
  const std::size_t resamples = 20000;
  const CompareResult r = compare_levels(a, b, options(TrialStatistic::mean, resamples, 1000));
  ASSERT_TRUE(r.defined);
  const double expected = 235.0 / 729.0;
  const double sd = std::sqrt(expected * (1 - expected) / double(resamples));
  EXPECT_NEAR(double(r.resamples_undefined) / double(resamples), expected, kSds * sd);
  // Permutations: of the C(6, 3) = 20 labellings, the one giving A the three all-inf trials and
  // its mirror are undefined; p over the 18 others, as brute force says.
  EXPECT_TRUE(r.permutation_exact);
  EXPECT_EQ(r.permutations, 20u);
  EXPECT_EQ(r.permutations_undefined, 2u);
  const BruteForcePermutation reference = brute_force_exact(a, b, TrialStatistic::mean);
  EXPECT_EQ(reference.undefined, 2u);
  // The interval is that of the bootstrap distribution conditional on a defined difference.
  const std::vector<double> exact = exact_bootstrap_3x3(a, b, TrialStatistic::mean);
  ASSERT_EQ(exact.size(), 729u - 235u);
  expect_within_exact_quantiles(exact, r, resamples - r.resamples_undefined);
  EXPECT_DOUBLE_EQ(r.p_value, reference.p);
  expect_no_nan(r);
}

TEST(TrialAnalysis, MoreThanHalfUndefinedResamplesIsNotDefined) {
  // Each level: 1 finite trial of 10. P(a level draws no finite trial) = 0.9^10 = 0.349, so
  // 1 - (1 - 0.349)^2 = 0.576 of the resamples are undefined: more than half.
  Trials a, b;
  for (int t = 0; t < 10; ++t) {
    a.push_back({{t == 0 ? 1.0 : kInf}});
    b.push_back({{t == 4 ? 3.0 : kInf, kInf}});
  }
  const std::size_t resamples = 20000;
  const CompareResult r = compare_levels(a, b, options(TrialStatistic::mean, resamples, 1000));
  ASSERT_TRUE(r.estimate_a && r.estimate_b && r.difference);
  EXPECT_EQ(*r.difference, 2.0);
  EXPECT_FALSE(r.defined);
  EXPECT_EQ(r.verdict(), "unclear");
  EXPECT_FALSE(r.reason.empty());
  const double q = std::pow(0.9, 10), expected = 1 - (1 - q) * (1 - q);
  const double sd = std::sqrt(expected * (1 - expected) / double(resamples));
  EXPECT_NEAR(double(r.resamples_undefined) / double(resamples), expected, kSds * sd);
  expect_no_nan(r);
}

}  // namespace
