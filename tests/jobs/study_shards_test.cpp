// Shard ranges and ids: every split of every study size tiles the samples exactly once, in whole
// row groups, with sizes within one row group of each other; bad K/N texts are refused clearly.
#include "jobs/study_shards.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace gwsweep {
namespace {

std::string error_of_id(const std::string& text) {
  try {
    parse_shard_id(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(StudyShards, EverySplitTilesTheSamplesInWholeRowGroups) {
  for (const std::uint64_t total : {0ull, 1ull, 15ull, 16ull, 17ull, 100ull, 1000ull, 8000ull}) {
    for (const std::uint64_t rows : {1ull, 7ull, 16ull, 100ull, 16384ull}) {
      const std::uint64_t groups = (total + rows - 1) / rows;
      for (std::uint64_t n = 1; n <= 13; ++n) {
        SCOPED_TRACE("total " + std::to_string(total) + ", rows " + std::to_string(rows) + ", n " +
                     std::to_string(n));
        std::uint64_t expected_first = 0, smallest = total, largest = 0;
        for (std::uint64_t k = 1; k <= n; ++k) {
          const SampleRange r = shard_sample_range(total, rows, {k, n});
          EXPECT_EQ(r.first, expected_first);  // contiguous, in order, no overlap
          EXPECT_LE(r.first, r.end);
          EXPECT_TRUE(r.first % rows == 0 || r.first == total);  // starts at a row group
          EXPECT_TRUE(r.end % rows == 0 || r.end == total);
          expected_first = r.end;
          smallest = std::min(smallest, r.size());
          largest = std::max(largest, r.size());
        }
        EXPECT_EQ(expected_first, total);                      // covers everything
        if (groups >= n) {
          EXPECT_LE(largest - smallest, rows);  // within one row group
        }
      }
    }
  }
}

TEST(StudyShards, KnownRanges) {
  // 9 row groups of 16 (140 samples, the last group 12) in 7 shards: 1,1,1,2,1,1,2 groups.
  const std::uint64_t total = 140, rows = 16;
  EXPECT_EQ(shard_sample_range(total, rows, {1, 7}), (SampleRange{0, 16}));
  EXPECT_EQ(shard_sample_range(total, rows, {3, 7}), (SampleRange{32, 48}));
  EXPECT_EQ(shard_sample_range(total, rows, {4, 7}), (SampleRange{48, 80}));
  EXPECT_EQ(shard_sample_range(total, rows, {7, 7}), (SampleRange{112, 140}));
  // More shards than row groups: some are empty.
  EXPECT_EQ(shard_sample_range(20, 16, {1, 3}), (SampleRange{0, 0}));
  EXPECT_EQ(shard_sample_range(20, 16, {2, 3}), (SampleRange{0, 16}));
  EXPECT_EQ(shard_sample_range(20, 16, {3, 3}), (SampleRange{16, 20}));
  // Near the 64-bit limit the arithmetic does not overflow.
  const std::uint64_t huge = std::uint64_t{1} << 62;
  EXPECT_EQ(shard_sample_range(huge, 1, {kMaxShards, kMaxShards}).end, huge);
}

TEST(StudyShards, ShardIdsParseAndBadOnesAreNamed) {
  EXPECT_EQ(parse_shard_id("3/7"), (ShardId{3, 7}));
  EXPECT_EQ(parse_shard_id("1/1"), (ShardId{1, 1}));
  EXPECT_EQ(shard_id_text({3, 7}), "3/7");
  EXPECT_EQ(error_of_id("0/3"), "shard '0/3': K must be in [1, N] (shards are numbered from 1)");
  EXPECT_EQ(error_of_id("4/3"), "shard '4/3': K must be in [1, N] (shards are numbered from 1)");
  EXPECT_EQ(error_of_id("3"), "shard '3': must be K/N, e.g. 3/8 (the third of eight shards)");
  EXPECT_EQ(error_of_id("a/b"), "shard 'a/b': K and N must be whole numbers, as in 3/8");
  EXPECT_EQ(error_of_id("-1/3"), "shard '-1/3': K and N must be whole numbers, as in 3/8");
  EXPECT_EQ(error_of_id("1/ 3"), "shard '1/ 3': K and N must be whole numbers, as in 3/8");
  EXPECT_EQ(error_of_id("1/0"), "shard '1/0': N must be in [1, 1000000]");
  EXPECT_EQ(error_of_id("1/1000001"), "shard '1/1000001': N must be in [1, 1000000]");
  EXPECT_EQ(error_of_id("1/99999999999999999999"),
            "shard '1/99999999999999999999': K and N must be whole numbers, as in 3/8");
}

TEST(StudyShards, ShardMetadataReadsBackAndIsChecked) {
  std::vector<KeyValue> metadata = {{"gwsweep.total_samples", "140"}};
  EXPECT_FALSE(read_shard_info(metadata, "f.parquet"));  // not a shard
  for (KeyValue& kv : shard_key_value_metadata({4, 7}, {48, 80}, 16)) {
    EXPECT_TRUE(is_shard_key(kv.key));
    metadata.push_back(kv);
  }
  const auto info = read_shard_info(metadata, "f.parquet");
  ASSERT_TRUE(info);
  EXPECT_EQ(info->id, (ShardId{4, 7}));
  EXPECT_EQ(info->range, (SampleRange{48, 80}));
  EXPECT_EQ(info->row_group_rows, 16u);
  EXPECT_EQ(info->total_samples, 140u);
  // A range that is not shard 4/7 of 140 samples in groups of 16.
  metadata[2].value = "48-96";
  try {
    read_shard_info(metadata, "f.parquet");
    ADD_FAILURE() << "accepted a wrong range";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "f.parquet: damaged shard metadata: samples 48-96 are not shard 4/7 of 140 samples");
  }
  EXPECT_FALSE(is_shard_key("gwsweep.seed"));
}

}  // namespace
}  // namespace gwsweep
