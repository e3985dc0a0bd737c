// select_ranks (stats/quantile.hpp) against a full sort: the selected entries, and the quantiles
// read from them, equal the sorted vector's, bit for bit (the bootstrap's intervals rely on it).

#include "stats/quantile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <vector>

namespace {

using namespace gwsweep;

TEST(SelectRanks, SelectedEntriesAndQuantilesEqualTheSortedVectors) {
  std::mt19937_64 engine(5);
  for (std::size_t size : {1u, 2u, 3u, 10u, 101u, 10000u}) {
    std::vector<double> values(size);
    // Few distinct values (ties), an infinity, and a wide spread.
    std::uniform_int_distribution<int> level(0, 20);
    for (double& v : values) v = double(level(engine)) * 0.37;
    values[size / 2] = std::numeric_limits<double>::infinity();
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    for (double p : {0.0, 0.025, 0.5, 0.7312, 0.975, 1.0}) {
      std::vector<double> selected = values;
      const std::size_t lo = quantile_low_rank(size, p);
      select_ranks(selected, {lo, std::min(lo + 1, size - 1), 0});
      EXPECT_EQ(selected[lo], sorted[lo]) << size << " " << p;
      EXPECT_EQ(selected[std::min(lo + 1, size - 1)], sorted[std::min(lo + 1, size - 1)]);
      const double a = quantile(selected, p), b = quantile(sorted, p);
      EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << size << " " << p;
    }
  }
}

TEST(SelectRanks, RanksInAnyOrderAndRepeated) {
  std::vector<double> values = {5, 3, 9, 1, 7, 3, 8};
  select_ranks(values, {6, 0, 3, 3, 2});
  EXPECT_EQ(values[0], 1);
  EXPECT_EQ(values[2], 3);
  EXPECT_EQ(values[3], 5);
  EXPECT_EQ(values[6], 9);
}

}  // namespace
