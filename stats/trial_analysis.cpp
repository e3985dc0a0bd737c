#include "stats/trial_analysis.hpp"

#include <Random123/philox.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "parallel/first_error.hpp"
#include "stats/index_stream.hpp"
#include "stats/quantile.hpp"

namespace gwsweep {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxCount = std::numeric_limits<std::uint32_t>::max();
// Philox key words (the second key word): stats/bootstrap.cpp uses 0 (mean indices) and 1
// (median binomials).
constexpr std::uint64_t kBootstrapKey = 2;
constexpr std::uint64_t kPermutationKey = 3;

// Bounded draws for the Monte Carlo permutations: one index in [0, range) per 64-bit word
// (Lemire's multiply-shift with rejection, exactly uniform), words from Philox4x64-10 with key
// (seed, kPermutationKey) and counter (block, permutation, 0, 0).
class BoundedDraws {
 public:
  BoundedDraws(std::uint64_t seed, std::uint64_t permutation) {
    key_ = {{seed, kPermutationKey}};
    counter_ = {{0, permutation, 0, 0}};
  }

  std::uint64_t next(std::uint64_t range) {
    unsigned __int128 product = static_cast<unsigned __int128>(next_word()) * range;
    auto low = static_cast<std::uint64_t>(product);
    if (low < range) {
      const std::uint64_t threshold = (0 - range) % range;
      while (low < threshold) {
        product = static_cast<unsigned __int128>(next_word()) * range;
        low = static_cast<std::uint64_t>(product);
      }
    }
    return static_cast<std::uint64_t>(product >> 64);
  }

 private:
  std::uint64_t next_word() {
    if (position_ == 4) {
      words_ = generator_(counter_, key_);
      ++counter_[0];
      position_ = 0;
    }
    return words_[position_++];
  }

  r123::Philox4x64 generator_;
  r123::Philox4x64::key_type key_;
  r123::Philox4x64::ctr_type counter_;
  r123::Philox4x64::ctr_type words_{};
  int position_ = 4;
};

// A set of trials reduced to what a statistic needs, for any weighting of its trials (a
// multiplicity per trial: bootstrap counts, or 0/1 for a permutation's level).
// mean / mean_resistance: per trial the sum (of finite values / of 1/value) and the count (of
// finite values / of all values); the statistic is sum_t w_t sum_t / sum_t w_t count_t. The sums
// are of deviations from the set's first term (origin_), added back at the end, as summarize's
// means are (stats/bootstrap.cpp): a level whose values are all equal has exactly that value as
// its mean and interval, instead of one that differs in the last digits.
// median: all values sorted, each with its trial, and per trial its number of values; the
// statistic is the weighted median, found by one scan of the sorted values.
class TrialSet {
 public:
  TrialSet(std::vector<std::span<const TrialValues>> parts, TrialStatistic statistic)
      : statistic_(statistic) {
    for (std::span<const TrialValues> part : parts) {
      for (const TrialValues& trial : part) add(trial);
    }
    if (statistic_ == TrialStatistic::median) {
      std::vector<std::size_t> order(sorted_.size());
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t i, std::size_t j) { return sorted_[i] < sorted_[j]; });
      std::vector<double> values(order.size());
      std::vector<std::uint32_t> owners(order.size());
      for (std::size_t i = 0; i < order.size(); ++i) {
        values[i] = sorted_[order[i]];
        owners[i] = owner_[order[i]];
      }
      sorted_ = std::move(values);
      owner_ = std::move(owners);
    }
  }

  std::size_t trials() const { return count_.size(); }
  std::size_t replicates() const { return replicates_; }
  std::size_t infinite() const { return infinite_; }

  /// The statistic with multiplicity weight[t] for trial t; nullopt when undefined.
  std::optional<double> operator()(const std::uint32_t* weight) const {
    if (statistic_ == TrialStatistic::median) return weighted_median(weight);
    double sum = 0.0;
    std::uint64_t count = 0;
    for (std::size_t t = 0; t < count_.size(); ++t) {
      if (weight[t] == 0) continue;
      sum += double(weight[t]) * sum_[t];
      count += std::uint64_t(weight[t]) * count_[t];
    }
    if (count == 0) return std::nullopt;
    return origin_ + sum / double(count);
  }

 private:
  void add(const TrialValues& trial) {
    if (trial.replicates.empty())
      throw std::invalid_argument("trial analysis: a trial has no replicates");
    if (count_.size() >= kMaxCount)
      throw std::invalid_argument("trial analysis: more than 2^32 - 1 trials");
    const auto index = static_cast<std::uint32_t>(count_.size());
    double sum = 0.0;
    std::uint64_t count = 0;
    for (double v : trial.replicates) {
      if (std::isnan(v)) throw std::invalid_argument("trial analysis: NaN replicate value");
      if (v == -kInf) throw std::invalid_argument("trial analysis: -inf replicate value");
      const bool infinite = v == kInf;
      infinite_ += infinite ? 1 : 0;
      switch (statistic_) {
        case TrialStatistic::mean:
          if (!infinite) {
            sum += deviation(v);
            ++count;
          }
          break;
        case TrialStatistic::mean_resistance:
          if (!(v > 0.0)) {
            throw std::invalid_argument(
                "trial analysis: mean_resistance needs values > 0 (r = 1/value), got " +
                std::to_string(v));
          }
          sum += deviation(infinite ? 0.0 : 1.0 / v);
          ++count;
          break;
        case TrialStatistic::median:
          sorted_.push_back(v);
          owner_.push_back(index);
          ++count;
          break;
      }
    }
    replicates_ += trial.replicates.size();
    sum_.push_back(sum);
    count_.push_back(count);
  }

  // term - origin_, where origin_ is the first term the set sees.
  double deviation(double term) {
    if (!have_origin_) {
      origin_ = term;
      have_origin_ = true;
    }
    return term - origin_;
  }

  double weighted_median(const std::uint32_t* weight) const {
    std::uint64_t total = 0;
    for (std::size_t t = 0; t < count_.size(); ++t) total += std::uint64_t(weight[t]) * count_[t];
    // Every level holds at least one trial with at least one value, so total >= 1.
    const std::uint64_t rank_low = (total - 1) / 2, rank_high = total / 2;
    std::uint64_t seen = 0;
    double low = 0.0;
    bool have_low = false;
    for (std::size_t i = 0; i < sorted_.size(); ++i) {
      seen += weight[owner_[i]];
      if (!have_low && seen > rank_low) {
        low = sorted_[i];
        have_low = true;
      }
      if (seen > rank_high) return midpoint(low, sorted_[i]);
    }
    return sorted_.back();  // not reached
  }

  TrialStatistic statistic_;
  std::vector<double> sum_;
  std::vector<std::uint64_t> count_;
  std::vector<double> sorted_;
  std::vector<std::uint32_t> owner_;
  std::size_t replicates_ = 0;
  std::size_t infinite_ = 0;
  double origin_ = 0.0;  // see deviation()
  bool have_origin_ = false;
};

std::optional<double> difference_of(std::optional<double> a, std::optional<double> b) {
  if (!a || !b) return std::nullopt;
  if (std::isinf(*a) && *a == *b) return std::nullopt;  // inf - inf
  return *b - *a;
}

int team_size(int threads) { return threads > 0 ? threads : omp_get_max_threads(); }

void check_options(const CompareOptions& options) {
  if (!(options.level > 0.0 && options.level < 1.0)) {
    throw std::invalid_argument("trial analysis: the confidence level must be in (0, 1), not " +
                                std::to_string(options.level));
  }
  if (options.resamples == 0 || options.resamples > kMaxCount) {
    throw std::invalid_argument("trial analysis: resamples must be in [1, 2^32 - 1], not " +
                                std::to_string(options.resamples));
  }
  if (options.permutations == 0 || options.permutations > kMaxCount) {
    throw std::invalid_argument("trial analysis: permutations must be in [1, 2^32 - 1], not " +
                                std::to_string(options.permutations));
  }
}

// C(n, k), or cap + 1 when it exceeds cap (cap < 2^63). The running value C(n - k + j, j) grows
// with j, so it can stop as soon as it passes the cap.
std::uint64_t binomial_capped(std::uint64_t n, std::uint64_t k, std::uint64_t cap) {
  if (k > n) return 0;
  k = std::min(k, n - k);
  unsigned __int128 c = 1;
  for (std::uint64_t j = 1; j <= k; ++j) {
    c = c * (n - k + j) / j;
    if (c > cap) return cap + 1;
  }
  return static_cast<std::uint64_t>(c);
}

// The bootstrap differences: out[b] for resample b, defined[b] = 0 where undefined.
void bootstrap_differences(const TrialSet& a, const TrialSet& b, const CompareOptions& options,
                           std::vector<double>& out, std::vector<unsigned char>& defined) {
  const std::size_t resamples = options.resamples;
  out.assign(resamples, 0.0);
  defined.assign(resamples, 0);
  const auto na = static_cast<std::uint32_t>(a.trials());
  const auto nb = static_cast<std::uint32_t>(b.trials());
  const auto count = static_cast<std::int64_t>(resamples);
  FirstError error;  // exceptions never leave the parallel region
#pragma omp parallel num_threads(team_size(options.threads))
  {
    std::vector<std::uint32_t> weight_a, weight_b;
    run_keeping_errors(error, 0, [&] {
      weight_a.resize(na);
      weight_b.resize(nb);
    });
#pragma omp for schedule(static)
    for (std::int64_t r = 0; r < count; ++r) {
      if (error.any()) continue;
      run_keeping_errors(error, static_cast<std::size_t>(r), [&] {
        const auto resample = static_cast<std::uint64_t>(r);
        std::fill(weight_a.begin(), weight_a.end(), 0u);
        std::fill(weight_b.begin(), weight_b.end(), 0u);
        IndexStream draws_a(options.seed, kBootstrapKey, resample, 0, 0, na);
        for (std::uint32_t i = 0; i < na; ++i) ++weight_a[draws_a.next()];
        IndexStream draws_b(options.seed, kBootstrapKey, resample, 1, 0, nb);
        for (std::uint32_t i = 0; i < nb; ++i) ++weight_b[draws_b.next()];
        const std::optional<double> d = difference_of(a(weight_a.data()), b(weight_b.data()));
        if (d) {
          out[std::size_t(r)] = *d;
          defined[std::size_t(r)] = 1;
        }
      });
    }
  }
  error.rethrow_if_any();
}

struct PermutationCounts {
  std::uint64_t evaluated = 0;
  std::uint64_t defined = 0;
  std::uint64_t extreme = 0;
};

// One assignment: in_a[t] = 1 for the pooled trials labelled A. Adds it to the counts.
void count_assignment(const TrialSet& pooled, const std::vector<std::uint32_t>& in_a,
                      std::vector<std::uint32_t>& in_b, double threshold,
                      PermutationCounts& counts) {
  for (std::size_t t = 0; t < in_a.size(); ++t) in_b[t] = 1 - in_a[t];
  const std::optional<double> d = difference_of(pooled(in_a.data()), pooled(in_b.data()));
  ++counts.evaluated;
  if (!d) return;
  ++counts.defined;
  if (std::fabs(*d) >= threshold) ++counts.extreme;
}

// All C(n, k) assignments of k = trials_a pooled trials to A, in lexicographic order of the
// chosen indices, split into one contiguous range of ranks per chunk; each chunk unranks its
// first combination (combinatorial number system). The counts are integers, so the split does not
// change them.
PermutationCounts exact_permutations(const TrialSet& pooled, std::size_t k, std::uint64_t total,
                                     double threshold, int threads) {
  const std::size_t n = pooled.trials();
  const int team = team_size(threads);
  const std::uint64_t chunks = std::min<std::uint64_t>(total, std::uint64_t(team) * 4);
  PermutationCounts counts;
  std::uint64_t evaluated = 0, defined = 0, extreme = 0;
  const auto chunk_count = static_cast<std::int64_t>(chunks);
  FirstError error;  // exceptions never leave the parallel region
#pragma omp parallel num_threads(team) reduction(+ : evaluated, defined, extreme)
  {
    std::vector<std::uint32_t> in_a, in_b;
    std::vector<std::size_t> chosen;
    run_keeping_errors(error, 0, [&] {
      in_a.resize(n);
      in_b.resize(n);
      chosen.resize(k);
    });
    PermutationCounts local;
#pragma omp for schedule(static)
    for (std::int64_t c = 0; c < chunk_count; ++c) {
      if (error.any()) continue;
      run_keeping_errors(error, static_cast<std::size_t>(c), [&] {
        const std::uint64_t begin = total * std::uint64_t(c) / chunks;
        const std::uint64_t end = total * std::uint64_t(c + 1) / chunks;
        if (begin == end) return;
        // Unrank `begin`: position i takes the smallest v whose block of C(n - 1 - v, k - 1 - i)
        // combinations holds the remaining rank.
        std::uint64_t rank = begin;
        std::size_t v = 0;
        for (std::size_t i = 0; i < k; ++i) {
          const std::uint64_t r = k - 1 - i;
          std::uint64_t m = n - 1 - v;
          unsigned __int128 block = binomial_capped(m, r, total);
          while (rank >= block) {
            rank -= static_cast<std::uint64_t>(block);
            // C(m - 1, r) = C(m, r) (m - r) / m
            block = block * (m - r) / m;
            --m;
            ++v;
          }
          chosen[i] = v++;
        }
        for (std::uint64_t assignment = begin; assignment < end; ++assignment) {
          std::fill(in_a.begin(), in_a.end(), 0u);
          for (std::size_t t : chosen) in_a[t] = 1;
          count_assignment(pooled, in_a, in_b, threshold, local);
          // Next combination in lexicographic order.
          std::size_t i = k;
          while (i > 0 && chosen[i - 1] == n - k + (i - 1)) --i;
          if (i == 0) break;
          ++chosen[i - 1];
          for (std::size_t j = i; j < k; ++j) chosen[j] = chosen[j - 1] + 1;
        }
      });
    }
    evaluated += local.evaluated;
    defined += local.defined;
    extreme += local.extreme;
  }
  error.rethrow_if_any();
  counts.evaluated = evaluated;
  counts.defined = defined;
  counts.extreme = extreme;
  return counts;
}

// Monte Carlo: permutation p picks the smaller level's trials (A's on a tie) by a partial
// Fisher-Yates shuffle of the pooled indices, with BoundedDraws(seed, p).
PermutationCounts random_permutations(const TrialSet& pooled, std::size_t trials_a,
                                      const CompareOptions& options, double threshold) {
  const std::size_t n = pooled.trials();
  const bool draw_a = trials_a <= n - trials_a;
  const std::size_t k = draw_a ? trials_a : n - trials_a;
  std::uint64_t evaluated = 0, defined = 0, extreme = 0;
  const auto count = static_cast<std::int64_t>(options.permutations);
  FirstError error;  // exceptions never leave the parallel region
#pragma omp parallel num_threads(team_size(options.threads)) reduction(+ : evaluated, defined, extreme)
  {
    std::vector<std::uint32_t> in_a, in_b, order;
    run_keeping_errors(error, 0, [&] {
      in_a.resize(n);
      in_b.resize(n);
      order.resize(n);
    });
    PermutationCounts local;
#pragma omp for schedule(static)
    for (std::int64_t p = 0; p < count; ++p) {
      if (error.any()) continue;
      run_keeping_errors(error, static_cast<std::size_t>(p), [&] {
        std::iota(order.begin(), order.end(), 0u);
        BoundedDraws draws(options.seed, static_cast<std::uint64_t>(p));
        for (std::size_t i = 0; i < k; ++i) {
          const std::size_t j = i + std::size_t(draws.next(n - i));
          std::swap(order[i], order[j]);
        }
        std::fill(in_a.begin(), in_a.end(), draw_a ? 0u : 1u);
        for (std::size_t i = 0; i < k; ++i) in_a[order[i]] = draw_a ? 1u : 0u;
        count_assignment(pooled, in_a, in_b, threshold, local);
      });
    }
    evaluated += local.evaluated;
    defined += local.defined;
    extreme += local.extreme;
  }
  error.rethrow_if_any();
  return {evaluated, defined, extreme};
}

}  // namespace

std::string_view trial_statistic_name(TrialStatistic statistic) {
  switch (statistic) {
    case TrialStatistic::mean:
      return "mean";
    case TrialStatistic::median:
      return "median";
    case TrialStatistic::mean_resistance:
      return "mean_resistance";
  }
  return "unknown";
}

std::string CompareResult::verdict() const {
  return defined && (ci_low > 0.0 || ci_high < 0.0) ? "holds" : "unclear";
}

std::optional<double> level_statistic(std::span<const TrialValues> trials,
                                      TrialStatistic statistic) {
  if (trials.empty()) throw std::invalid_argument("trial analysis: a level has no trials");
  const TrialSet set({trials}, statistic);
  const std::vector<std::uint32_t> ones(set.trials(), 1u);
  return set(ones.data());
}

CompareResult compare_levels(std::span<const TrialValues> a, std::span<const TrialValues> b,
                             const CompareOptions& options) {
  check_options(options);
  if (a.empty() || b.empty()) throw std::invalid_argument("trial analysis: a level has no trials");
  if (a.size() + b.size() > kMaxCount) {
    throw std::invalid_argument("trial analysis: more than 2^32 - 1 trials in all");
  }
  const TrialSet set_a({a}, options.statistic);
  const TrialSet set_b({b}, options.statistic);

  CompareResult result;
  result.statistic = options.statistic;
  result.level = options.level;
  result.seed = options.seed;
  result.trials_a = set_a.trials();
  result.trials_b = set_b.trials();
  result.replicates_a = set_a.replicates();
  result.replicates_b = set_b.replicates();
  result.infinite_a = set_a.infinite();
  result.infinite_b = set_b.infinite();
  {
    const std::vector<std::uint32_t> ones(std::max(a.size(), b.size()), 1u);
    result.estimate_a = set_a(ones.data());
    result.estimate_b = set_b(ones.data());
  }
  result.difference = difference_of(result.estimate_a, result.estimate_b);
  if (!result.difference) {
    result.reason = !result.estimate_a   ? "level A has no defined statistic (no finite value)"
                    : !result.estimate_b ? "level B has no defined statistic (no finite value)"
                                         : "both levels' statistics are +inf";
    return result;
  }
  const double d_obs = *result.difference;

  // Cluster bootstrap.
  std::vector<double> replicates;
  std::vector<unsigned char> replicate_defined;
  bootstrap_differences(set_a, set_b, options, replicates, replicate_defined);
  std::vector<double> kept;
  kept.reserve(replicates.size());
  for (std::size_t r = 0; r < replicates.size(); ++r) {
    if (replicate_defined[r]) kept.push_back(replicates[r]);
  }
  result.resamples = options.resamples;
  result.resamples_undefined = options.resamples - kept.size();
  if (kept.empty() || 2 * result.resamples_undefined > options.resamples) {
    result.reason = "more than half of the bootstrap resamples have an undefined difference (" +
                    std::to_string(result.resamples_undefined) + " of " +
                    std::to_string(options.resamples) + ")";
    return result;
  }
  std::sort(kept.begin(), kept.end());
  const double alpha = 1.0 - options.level;
  result.ci_low = quantile(kept, alpha / 2);
  result.ci_high = quantile(kept, 1 - alpha / 2);

  // Permutation test over the pooled trials (A's first, so the observed assignment is rank 0).
  const TrialSet pooled({a, b}, options.statistic);
  const double magnitude = std::fabs(d_obs);
  const double threshold =
      std::isinf(magnitude) ? kInf : magnitude - 1e-12 * std::max(1.0, magnitude);
  const std::uint64_t total =
      binomial_capped(pooled.trials(), a.size(), std::uint64_t(options.permutations));
  PermutationCounts counts;
  if (total <= options.permutations) {
    counts = exact_permutations(pooled, a.size(), total, threshold, options.threads);
    result.permutation_exact = true;
    // The observed assignment is one of them and is defined, so defined >= 1.
    result.p_value = double(counts.extreme) / double(counts.defined);
  } else {
    counts = random_permutations(pooled, a.size(), options, threshold);
    result.p_value = double(1 + counts.extreme) / double(1 + counts.defined);
  }
  result.permutations = counts.evaluated;
  result.permutations_undefined = counts.evaluated - counts.defined;
  result.defined = true;
  return result;
}

SpreadResult contact_spread(const std::vector<std::vector<ContactPoint>>& contacts) {
  if (contacts.empty()) throw std::invalid_argument("contact_spread: no trials");
  const std::size_t fingers = contacts.front().size();
  if (fingers == 0) throw std::invalid_argument("contact_spread: no fingers");
  for (const auto& trial : contacts) {
    if (trial.size() != fingers) {
      throw std::invalid_argument("contact_spread: trials with different numbers of fingers");
    }
    for (const ContactPoint& p : trial) {
      for (double x : p) {
        if (!std::isfinite(x)) throw std::invalid_argument("contact_spread: non-finite coordinate");
      }
    }
  }
  const double trials = double(contacts.size());
  SpreadResult result;
  result.per_finger_rms_3d.resize(fingers);
  double rms_sum = 0.0;
  std::array<double, 3> sd_sum = {0.0, 0.0, 0.0};
  for (std::size_t f = 0; f < fingers; ++f) {
    std::array<double, 3> mean = {0.0, 0.0, 0.0};
    for (const auto& trial : contacts) {
      for (int k = 0; k < 3; ++k) mean[k] += trial[f][k];
    }
    for (int k = 0; k < 3; ++k) mean[k] /= trials;
    std::array<double, 3> square = {0.0, 0.0, 0.0};  // sum of squared deviations per axis
    for (const auto& trial : contacts) {
      for (int k = 0; k < 3; ++k) {
        const double d = trial[f][k] - mean[k];
        square[k] += d * d;
      }
    }
    const double rms = std::sqrt((square[0] + square[1] + square[2]) / trials);
    result.per_finger_rms_3d[f] = rms;
    rms_sum += rms;
    for (int k = 0; k < 3; ++k) sd_sum[k] += std::sqrt(square[k] / trials);
  }
  result.rms_3d = rms_sum / double(fingers);
  for (int k = 0; k < 3; ++k) result.rms_axis[k] = sd_sum[k] / double(fingers);
  return result;
}

}  // namespace gwsweep
