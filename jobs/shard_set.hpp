#pragma once
// A list of shard files checked to be all the shards of one study run, each exactly once: what
// `gwsweep merge` merges and what `summarize` / `analyze` read as one file (jobs/study_shards.hpp
// says what a shard is).
//
// The checks, each a std::runtime_error naming the file(s):
//   - every file is a complete Parquet result file whose metadata says it is a shard;
//   - all were split the same way (the same N and row-group size) by the same gwsweep build;
//   - all have the same schema and the same study metadata (study text and hash, seed, object,
//     ...: the first key that differs is named);
//   - no shard is given twice, and none is missing (all missing ones are listed);
//   - each has the rows of its range, in full row groups (only the study's last may be short).

#include <cstdint>
#include <string>
#include <vector>

#include "jobs/study_shards.hpp"
#include "table/table_schema.hpp"

namespace gwsweep {

struct ShardSet {
  std::vector<std::string> paths;  ///< in shard order: paths[K-1] is shard K/N
  std::vector<ShardInfo> shards;   ///< the same order
  TableSchema schema;
  /// The metadata of the file a single run writes: the shards' own, without the shard entries
  /// (schema entries included, as ParquetReader::key_value_metadata gives them).
  std::vector<KeyValue> key_value_metadata;
  /// The same without the schema's entries: what ParquetWriter::open takes to write that file.
  std::vector<KeyValue> study_key_value_metadata;
  std::string created_by;
  std::uint64_t row_group_rows = 0;
  std::uint64_t total_samples = 0;
};

/// Checks `paths` (any order, at least one) as described above.
ShardSet check_shard_set(const std::vector<std::string>& paths);

}  // namespace gwsweep
