#pragma once
// Order statistics shared by the bootstrap (stats/bootstrap.cpp) and the trial comparisons
// (stats/trial_analysis.cpp).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace gwsweep {

namespace detail {
// Ranks [first, last) (sorted) within values[from, to): the middle rank selected first, then
// each side within its own part, so the work shrinks with every level (O(size log ranks)).
inline void select_ranks_in(std::vector<double>& values, const std::size_t* first,
                            const std::size_t* last, std::size_t from, std::size_t to) {
  while (first != last && from < to) {
    // A rank at either end of the part is its minimum or maximum: one pass instead of a
    // selection (the intervals read ranks in adjacent pairs, lo and lo + 1, so after one of a
    // pair is selected the other is always at an end of its part).
    if (*first == from) {
      std::iter_swap(values.begin() + std::ptrdiff_t(from),
                     std::min_element(values.begin() + std::ptrdiff_t(from),
                                      values.begin() + std::ptrdiff_t(to)));
      ++first;
      ++from;
      continue;
    }
    if (*(last - 1) == to - 1) {
      std::iter_swap(values.begin() + std::ptrdiff_t(to - 1),
                     std::max_element(values.begin() + std::ptrdiff_t(from),
                                      values.begin() + std::ptrdiff_t(to)));
      --last;
      --to;
      continue;
    }
    const std::size_t* middle = first + (last - first) / 2;
    const std::size_t r = *middle;
    std::nth_element(values.begin() + std::ptrdiff_t(from), values.begin() + std::ptrdiff_t(r),
                     values.begin() + std::ptrdiff_t(to));
    select_ranks_in(values, first, middle, from, r);
    first = middle + 1;
    from = r + 1;
  }
}
}  // namespace detail

/// Puts the entries at the given ranks (0-based, each < values.size()) of `values` where a sort
/// would put them, without sorting the rest (the bootstrap needs 4 to 8 of 10^4 replicates).
inline void select_ranks(std::vector<double>& values, std::vector<std::size_t> ranks) {
  std::sort(ranks.begin(), ranks.end());
  ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
  while (!ranks.empty() && ranks.back() >= values.size()) ranks.pop_back();
  detail::select_ranks_in(values, ranks.data(), ranks.data() + ranks.size(), 0, values.size());
}

/// The midpoint of two ordered values, without overflow; +inf if either is +inf.
inline double midpoint(double a, double b) { return a == b ? a : a / 2 + b / 2; }

/// The lower of the two order statistics (0-based) that quantile(sorted, p) reads: it reads this
/// one and the next, or only the last value when this is the last.
inline std::size_t quantile_low_rank(std::size_t size, double p) {
  return static_cast<std::size_t>(std::floor(double(size - 1) * std::clamp(p, 0.0, 1.0)));
}

/// Type-7 quantile (linear between order statistics) of sorted values, p clamped to [0, 1];
/// an infinite neighbour gives the infinity. Precondition: `sorted` is not empty. Only the
/// entries at quantile_low_rank and the one after it need to be in sorted position.
inline double quantile(const std::vector<double>& sorted, double p) {
  const double h = double(sorted.size() - 1) * std::clamp(p, 0.0, 1.0);
  const std::size_t lo = quantile_low_rank(sorted.size(), p);
  if (lo + 1 >= sorted.size()) return sorted.back();
  const double frac = h - double(lo);
  const double x = sorted[lo], y = sorted[lo + 1];
  if (frac == 0.0 || x == y) return x;
  if (std::isinf(x)) return x;
  if (std::isinf(y)) return y;
  return x + frac * (y - x);
}

}  // namespace gwsweep
