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

// Four pairs of adjacent ranks, as the percentile and BCa intervals read them (the pairs are
// taken by minimum and maximum passes once their neighbour is selected), on data with ties.
TEST(SelectRanks, AdjacentPairsOfRanksEqualTheSortedVector) {
  std::mt19937_64 engine(11);
  std::uniform_int_distribution<int> level(0, 500);
  for (std::size_t size : {2u, 5u, 9u, 10000u}) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> values(size);
      for (double& v : values) v = double(level(engine));
      std::vector<double> sorted = values;
      std::sort(sorted.begin(), sorted.end());
      std::uniform_int_distribution<std::size_t> rank(0, size - 1);
      std::vector<std::size_t> ranks;
      for (int k = 0; k < 4; ++k) {
        const std::size_t lo = rank(engine);
        ranks.push_back(lo);
        ranks.push_back(std::min(lo + 1, size - 1));
      }
      std::vector<double> selected = values;
      select_ranks(selected, ranks);
      for (std::size_t r : ranks) EXPECT_EQ(selected[r], sorted[r]) << size << " rank " << r;
      std::sort(selected.begin(), selected.end());
      EXPECT_EQ(selected, sorted) << "not a permutation";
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
