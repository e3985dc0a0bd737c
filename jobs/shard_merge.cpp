#include "jobs/shard_merge.hpp"

#include <fstream>
#include <stdexcept>

#include "jobs/shard_set.hpp"
#include "parquet/parquet_reader.hpp"
#include "parquet/parquet_writer.hpp"

namespace gwsweep {

MergeOutcome merge_shards(const std::vector<std::string>& shard_paths, const OutputTarget& out) {
  const ShardSet set = check_shard_set(shard_paths);
  ParquetWriterOptions options;
  options.row_group_rows = set.row_group_rows;
  options.created_by = set.created_by;
  ParquetWriter writer;
  writer.open(out, set.schema, options, set.study_key_value_metadata);

  MergeOutcome outcome;
  outcome.shards = set.paths.size();
  std::string bytes;  // one row group at a time, reused
  for (const std::string& path : set.paths) {
    const ParquetReader reader(path);  // its footer: the row groups' metadata
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open");
    in.seekg(0, std::ios::end);
    const auto file_size = static_cast<std::uint64_t>(in.tellg());
    for (std::size_t g = 0; g < reader.num_row_groups(); ++g) {
      const parquet_format::RowGroupMetaData& group = reader.row_group(g);
      // The group's bytes lie between the leading magic and the footer's length word.
      const auto offset = static_cast<std::uint64_t>(group.file_offset);
      const auto size = static_cast<std::uint64_t>(group.total_compressed_size);
      if (group.file_offset < 4 || group.total_compressed_size <= 0 || offset > file_size ||
          size > file_size - offset || offset + size > file_size - 8) {
        throw std::runtime_error(path + ": row group " + std::to_string(g) +
                                 " lies outside the file (offset " + std::to_string(offset) + ", " +
                                 std::to_string(size) + " bytes, file " +
                                 std::to_string(file_size) + " bytes)");
      }
      bytes.resize(static_cast<std::size_t>(size));
      in.seekg(static_cast<std::streamoff>(offset));
      in.read(bytes.data(), static_cast<std::streamsize>(size));
      if (!in) throw std::runtime_error(path + ": read error in row group " + std::to_string(g));
      try {
        writer.append_encoded_row_group(bytes, group);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(path + ": row group " + std::to_string(g) + ": " + e.what());
      }
      outcome.bytes_copied += size;
      ++outcome.row_groups;
      outcome.rows += static_cast<std::uint64_t>(group.num_rows);
    }
  }
  writer.close();
  return outcome;
}

}  // namespace gwsweep
