#pragma once
// Reading the result files named on the command line (summarize, analyze): one file, or all the
// shards of one run (jobs/shard_set.hpp) read as the file their merge would be. The checks the
// Parquet reader cannot make come first: an unfinished run's partial file is named as such, with
// how to finish it.

#include <string>
#include <vector>

#include "table/row_batch.hpp"
#include "table/table_schema.hpp"

namespace gwsweep::cli {

/// Throws std::runtime_error when `path` is a run's partial file ("X.partial"), or does not exist
/// while "X.partial" does: the message says the run is unfinished and how to resume it.
void require_finished_results(const std::string& path);

/// The rows of the result file(s) named on the command line.
struct LoadedResults {
  /// How the outputs name the source: the path, or the shards' paths in shard order joined by
  /// " + ".
  std::string label;
  TableSchema schema;
  RowBatch rows;
  /// The file's key-value metadata; for shards, their merge's (without the shard entries).
  std::vector<KeyValue> metadata;
};

/// Reads one result file, or several that must be all the shards of one run, each once (in any
/// order; read in shard order). A single shard file is read as it is, with a note on stderr that
/// it holds one shard's samples only. Throws std::runtime_error naming the file.
LoadedResults load_results(const std::vector<std::string>& paths);

/// The value of `key` in `metadata`, or "".
std::string metadata_value(const std::vector<KeyValue>& metadata, const std::string& key);

}  // namespace gwsweep::cli
