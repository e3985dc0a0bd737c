#include "cli/results_file.hpp"

#include <filesystem>
#include <stdexcept>

#include <iostream>

#include "io/durable_file.hpp"
#include "jobs/shard_set.hpp"
#include "jobs/study_shards.hpp"
#include "parquet/parquet_reader.hpp"

namespace gwsweep::cli {

void require_finished_results(const std::string& path) {
  const std::string suffix = PartialFile::partial_path_for("");
  const bool named_partial = path.size() > suffix.size() &&
                             path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  if (named_partial) {
    const std::string final_path = path.substr(0, path.size() - suffix.size());
    throw std::runtime_error(path +
                             ": an unfinished run (no footer yet); finish it with: gwsweep run "
                             "STUDY.toml --out " +
                             final_path + " --resume, then read " + final_path);
  }
  // The error_code forms: a name too long or a permission problem is left to the reader's own
  // message instead of escaping as a filesystem_error here.
  std::error_code absent, partial;
  if (!std::filesystem::exists(path, absent) &&
      std::filesystem::exists(PartialFile::partial_path_for(path), partial)) {
    throw std::runtime_error(
        path + ": not there yet: its run is unfinished (" + PartialFile::partial_path_for(path) +
        " exists); finish it with: gwsweep run STUDY.toml --out " + path + " --resume");
  }
}

LoadedResults load_results(const std::vector<std::string>& paths) {
  if (paths.empty()) throw std::invalid_argument("no result files");
  for (const std::string& path : paths) require_finished_results(path);
  LoadedResults loaded;
  if (paths.size() == 1) {
    ParquetReader reader(paths.front());  // a foreign file fails here, with the reader's message
    loaded.label = paths.front();
    loaded.schema = reader.schema();
    loaded.metadata = reader.key_value_metadata();
    if (const auto shard = read_shard_info(loaded.metadata, paths.front());
        shard && shard->id.n > 1) {
      std::cerr << "gwsweep: note: " << paths.front() << " is shard " << shard_id_text(shard->id)
                << " only (samples " << shard->range.first << "-" << shard->range.end << " of "
                << shard->total_samples << "); give all its shards for the whole study\n";
    }
    loaded.rows = reader.read_all();
    return loaded;
  }
  const ShardSet set = check_shard_set(paths);
  loaded.schema = set.schema;
  loaded.metadata = set.key_value_metadata;
  loaded.rows = RowBatch::for_schema(set.schema);
  for (const std::string& path : set.paths) {
    ParquetReader reader(path);
    append_rows(loaded.rows, reader.read_all());
    loaded.label += (loaded.label.empty() ? "" : " + ") + path;
  }
  return loaded;
}

std::string metadata_value(const std::vector<KeyValue>& metadata, const std::string& key) {
  for (const KeyValue& kv : metadata)
    if (kv.key == key) return kv.value;
  return "";
}

}  // namespace gwsweep::cli
