// Writes N shard files of a synthetic study, for timing `gwsweep merge` on a gigabyte
// (bench/tools/merge_speed.sh): 40 double columns of pseudo-random values, uncompressed so the
// files are written fast, with the metadata of `gwsweep run --shard K/N` (jobs/study_shards.hpp).
//
//   make_merge_shards OUT_PREFIX SAMPLES SHARDS [ROW_GROUP_ROWS]
// writes OUT_PREFIX1.parquet .. OUT_PREFIX<SHARDS>.parquet.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "jobs/study_shards.hpp"
#include "parquet/parquet_writer.hpp"

int main(int argc, char** argv) {
  using namespace gwsweep;
  if (argc < 4) {
    std::fprintf(stderr, "usage: make_merge_shards OUT_PREFIX SAMPLES SHARDS [ROW_GROUP_ROWS]\n");
    return 2;
  }
  const std::string prefix = argv[1];
  const std::uint64_t samples = std::strtoull(argv[2], nullptr, 10);
  const std::uint64_t shards = std::strtoull(argv[3], nullptr, 10);
  const std::uint64_t group_rows = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 16384;
  if (samples == 0 || shards == 0 || shards > kMaxShards || group_rows == 0) {
    std::fprintf(stderr, "make_merge_shards: SAMPLES, SHARDS and ROW_GROUP_ROWS must be > 0\n");
    return 2;
  }
  TableSchema schema = {int64_column("sample", "", "sample index")};
  for (int c = 0; c < 40; ++c)
    schema.push_back(double_column("value_" + std::to_string(c), "", "pseudo-random"));
  const std::vector<KeyValue> study = {{"gwsweep.study_toml", "synthetic (make_merge_shards)"},
                                       {"gwsweep.total_samples", std::to_string(samples)}};
  ParquetWriterOptions options;
  options.row_group_rows = group_rows;
  options.compression = ParquetCompression::uncompressed;
  std::uint64_t state = 0x9E3779B97F4A7C15ull;  // splitmix64: fast, deterministic
  const auto next = [&state] {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  for (std::uint64_t k = 1; k <= shards; ++k) {
    const SampleRange range = shard_sample_range(samples, group_rows, {k, shards});
    std::vector<KeyValue> metadata = study;
    for (KeyValue& kv : shard_key_value_metadata({k, shards}, range, group_rows))
      metadata.push_back(kv);
    ParquetWriter writer;
    writer.open(prefix + std::to_string(k) + ".parquet", schema, options, metadata);
    RowBatch batch = RowBatch::for_schema(schema);
    for (std::uint64_t s = range.first; s < range.end; s += group_rows) {
      batch.clear();
      const std::uint64_t end = std::min(range.end, s + group_rows);
      for (std::uint64_t i = s; i < end; ++i) {
        batch.values<std::int64_t>(0).push_back(static_cast<std::int64_t>(i));
        for (std::size_t c = 1; c < schema.size(); ++c) batch.values<double>(c).push_back(next());
      }
      writer.append(batch);
    }
    writer.close();
  }
  return 0;
}
