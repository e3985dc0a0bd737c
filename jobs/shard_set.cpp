#include "jobs/shard_set.hpp"

#include <algorithm>
#include <stdexcept>

#include "parquet/parquet_reader.hpp"

namespace gwsweep {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what); }

// What one file says about itself.
struct ShardFile {
  std::string path;
  ShardInfo info;
  TableSchema schema;
  std::vector<KeyValue> without_shard_keys;
  std::string created_by;
  std::vector<std::int64_t> group_rows;
};

ShardFile read_shard_file(const std::string& path) {
  ParquetReader reader(path);  // a missing, foreign or damaged file fails here, named
  ShardFile file;
  file.path = path;
  const std::optional<ShardInfo> info = read_shard_info(reader.key_value_metadata(), path);
  if (!info) {
    fail(path +
         ": not a shard (its metadata has no gwsweep.shard): shards are written by gwsweep "
         "run --shard K/N");
  }
  file.info = *info;
  file.schema = reader.schema();
  for (const KeyValue& kv : reader.key_value_metadata())
    if (!is_shard_key(kv.key)) file.without_shard_keys.push_back(kv);
  file.created_by = reader.created_by();
  for (std::size_t g = 0; g < reader.num_row_groups(); ++g)
    file.group_rows.push_back(reader.row_group(g).num_rows);
  if (reader.num_rows() != file.info.range.size()) {
    fail(path + ": has " + std::to_string(reader.num_rows()) + " rows, shard " +
         shard_id_text(file.info.id) + " has " + std::to_string(file.info.range.size()));
  }
  return file;
}

// The first key whose entry differs between the two metadata lists, or "" when they are equal.
std::string first_difference(const std::vector<KeyValue>& a, const std::vector<KeyValue>& b) {
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i].key != b[i].key) return a[i].key;
    if (a[i].value != b[i].value) return a[i].key;
  }
  if (a.size() != b.size()) return a.size() > b.size() ? a[b.size()].key : b[a.size()].key;
  return "";
}

bool same_columns(const TableSchema& a, const TableSchema& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].name != b[i].name || a[i].type != b[i].type || a[i].logical != b[i].logical)
      return false;
  }
  return true;
}

}  // namespace

ShardSet check_shard_set(const std::vector<std::string>& paths) {
  if (paths.empty()) throw std::invalid_argument("no shard files");
  std::vector<ShardFile> files;
  files.reserve(paths.size());
  for (const std::string& path : paths) files.push_back(read_shard_file(path));

  const ShardFile& first = files.front();
  for (const ShardFile& f : files) {
    if (f.info.id.n != first.info.id.n) {
      fail(f.path + " is shard " + shard_id_text(f.info.id) + " but " + first.path + " is shard " +
           shard_id_text(first.info.id) + ": shards of different splits");
    }
    if (f.info.row_group_rows != first.info.row_group_rows) {
      fail(f.path + " was written with --row-group-rows " + std::to_string(f.info.row_group_rows) +
           ", " + first.path + " with " + std::to_string(first.info.row_group_rows));
    }
    if (!same_columns(f.schema, first.schema)) {
      fail(f.path + ": its columns differ from those of " + first.path +
           " (a shard of another study)");
    }
    if (const std::string key = first_difference(f.without_shard_keys, first.without_shard_keys);
        !key.empty()) {
      fail(f.path + ": from another study than " + first.path + " (they differ in " + key + ")");
    }
    if (f.created_by != first.created_by) {
      fail(f.path + ": written by '" + f.created_by + "', " + first.path + " by '" +
           first.created_by + "' (shards must come from one gwsweep build)");
    }
  }

  // Each shard once, none missing.
  const std::uint64_t n = first.info.id.n;
  std::vector<const ShardFile*> by_k(n, nullptr);
  for (const ShardFile& f : files) {
    const ShardFile*& slot = by_k[f.info.id.k - 1];
    if (slot != nullptr) {
      fail(slot->path + " and " + f.path + " are both shard " + shard_id_text(f.info.id));
    }
    slot = &f;
  }
  std::string missing;
  std::uint64_t missing_count = 0;
  for (std::uint64_t k = 1; k <= n; ++k) {
    if (by_k[k - 1] != nullptr) continue;
    ++missing_count;
    if (missing_count <= 10) {
      const SampleRange r =
          shard_sample_range(first.info.total_samples, first.info.row_group_rows, {k, n});
      missing += (missing.empty() ? "" : ", ") + shard_id_text({k, n}) + " (samples " +
                 std::to_string(r.first) + "-" + std::to_string(r.end) + ")";
    }
  }
  if (missing_count > 0) {
    fail(std::to_string(missing_count) + " of " + std::to_string(n) +
         " shards missing: " + missing + (missing_count > 10 ? ", ..." : "") +
         " (the shards given start with " + first.path + ")");
  }

  // Full row groups: only the study's last may be short, or the merged file would not be the
  // single run's.
  for (const ShardFile* f : by_k) {
    for (std::size_t g = 0; g < f->group_rows.size(); ++g) {
      const bool study_last =
          f->info.range.end == f->info.total_samples && g + 1 == f->group_rows.size();
      const auto rows = static_cast<std::uint64_t>(f->group_rows[g]);
      if (rows != f->info.row_group_rows && !(study_last && rows < f->info.row_group_rows)) {
        fail(f->path + ": row group " + std::to_string(g) + " has " + std::to_string(rows) +
             " rows, not " + std::to_string(f->info.row_group_rows));
      }
    }
  }

  ShardSet set;
  set.row_group_rows = first.info.row_group_rows;
  set.total_samples = first.info.total_samples;
  set.schema = first.schema;
  set.created_by = first.created_by;
  set.key_value_metadata = first.without_shard_keys;
  // The schema's units and descriptions come first (ParquetWriter writes them so); the rest is
  // the study's.
  const std::vector<KeyValue> schema_entries = schema_key_value_metadata(first.schema);
  if (set.key_value_metadata.size() < schema_entries.size() ||
      !std::equal(schema_entries.begin(), schema_entries.end(), set.key_value_metadata.begin())) {
    fail(first.path +
         ": its metadata does not start with its columns' units and descriptions "
         "(not written by gwsweep?)");
  }
  set.study_key_value_metadata.assign(
      set.key_value_metadata.begin() + static_cast<std::ptrdiff_t>(schema_entries.size()),
      set.key_value_metadata.end());
  for (const ShardFile* f : by_k) {
    set.paths.push_back(f->path);
    set.shards.push_back(f->info);
  }
  return set;
}

}  // namespace gwsweep
