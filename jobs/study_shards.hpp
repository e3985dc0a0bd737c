#pragma once
// Shards of a study: `gwsweep run --shard K/N` computes only shard K of N, and `gwsweep merge`
// puts the shards back together into the file one `gwsweep run` writes, byte for byte.
//
// Why this works: every sample is a pure function of (seed, sample index), and a result file's
// row groups hold exactly row_group_rows rows (the last one fewer). A shard is a contiguous range
// of whole row groups, so its row groups are, byte for byte, the single run's row groups with
// the same rows; the merge copies them in order (no decoding, no recompression) and writes the
// single run's footer. Shard K of N (1-based) takes row groups [floor((K-1) G / N), floor(K G / N))
// of the G = ceil(total / row_group_rows) groups: sizes differ by at most one row group, and a
// shard is empty when N > G.
//
// A shard file is a complete result file of its rows (summarize and analyze read it, or a list
// of them) whose metadata holds, after the study's own entries:
//   gwsweep.shard             "K/N"
//   gwsweep.shard_samples     "FIRST-END" (samples FIRST <= s < END)
//   gwsweep.row_group_rows    the row-group size (a shard set must share it)

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "table/table_schema.hpp"

namespace gwsweep {

/// Shard K of N, 1 <= K <= N.
struct ShardId {
  std::uint64_t k = 1;
  std::uint64_t n = 1;
  friend bool operator==(const ShardId&, const ShardId&) = default;
};

/// The most shards of one study (far above any cluster's array size; keeps K/N text small).
inline constexpr std::uint64_t kMaxShards = 1'000'000;

/// Parses "K/N" (decimal, 1 <= K <= N <= kMaxShards). Throws std::invalid_argument saying what is
/// wrong, e.g. "shard '8/7': K must be in [1, N]".
ShardId parse_shard_id(std::string_view text);

/// "K/N".
std::string shard_id_text(const ShardId& id);

/// Samples FIRST <= s < END.
struct SampleRange {
  std::uint64_t first = 0;
  std::uint64_t end = 0;
  std::uint64_t size() const { return end - first; }
  friend bool operator==(const SampleRange&, const SampleRange&) = default;
};

/// The samples of shard `id` of a study of `total` samples written in row groups of
/// `row_group_rows` (> 0) rows: whole row groups, see the header comment.
SampleRange shard_sample_range(std::uint64_t total, std::uint64_t row_group_rows, ShardId id);

/// Metadata keys of a shard file.
inline constexpr std::string_view kShardKey = "gwsweep.shard";
inline constexpr std::string_view kShardSamplesKey = "gwsweep.shard_samples";
inline constexpr std::string_view kShardRowGroupRowsKey = "gwsweep.row_group_rows";

/// The entries a shard file adds to its study's metadata, in this order.
std::vector<KeyValue> shard_key_value_metadata(ShardId id, SampleRange range,
                                               std::uint64_t row_group_rows);

/// True for the keys shard_key_value_metadata() writes.
bool is_shard_key(std::string_view key);

/// What a shard file's metadata says about it.
struct ShardInfo {
  ShardId id;
  SampleRange range;
  std::uint64_t row_group_rows = 0;
  std::uint64_t total_samples = 0;  ///< gwsweep.total_samples: the whole study's
};

/// The shard entries of `metadata` (a file's key-value metadata), or nullopt when it has none
/// (not a shard). Throws std::runtime_error `PATH: ...` when they are present but malformed or
/// inconsistent (a range that is not shard K of N of the study's total).
std::optional<ShardInfo> read_shard_info(const std::vector<KeyValue>& metadata,
                                         const std::string& path);

}  // namespace gwsweep
