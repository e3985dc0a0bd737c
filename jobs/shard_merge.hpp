#pragma once
// `gwsweep merge`: the file a single `gwsweep run` writes, made from all of its shards
// (jobs/study_shards.hpp, jobs/shard_set.hpp). The shards' row groups are copied as they are
// stored, in shard order (no decoding, no recompression: it runs at the speed of the disk), and
// the single run's footer is written after them: the same schema, the study's metadata without
// the shard entries, row groups at their new offsets and positions, the shards' created_by.

#include <cstdint>
#include <string>
#include <vector>

#include "io/output_target.hpp"

namespace gwsweep {

struct MergeOutcome {
  std::uint64_t shards = 0;
  std::uint64_t rows = 0;
  std::uint64_t row_groups = 0;
  std::uint64_t bytes_copied = 0;  ///< row-group bytes copied from the shards
};

/// Checks `shard_paths` (check_shard_set: every problem is a std::runtime_error naming the
/// file) and writes the merged file to `out` (a regular file appears complete or not at all; a
/// stream is written straight). Throws std::runtime_error on a read or write error.
MergeOutcome merge_shards(const std::vector<std::string>& shard_paths, const OutputTarget& out);

}  // namespace gwsweep
