// Writes small Parquet files with gwsweep's own writer into the folder argv[1]: the seeds of the
// Parquet fuzzer (scripts/fuzz.sh). Generated rather than committed, so they follow the writer
// when its format changes. Together they cover every column type, both codecs, several row groups
// and pages, zero rows, and the key-value metadata `analyze` reads.

#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "parquet/parquet_writer.hpp"
#include "table/row_batch.hpp"
#include "table/table_schema.hpp"

namespace {

using namespace gwsweep;

TableSchema seed_schema() {
  return {
      int64_column("sample", "", "sample index"),    int32_column("grid_point", "", "grid point"),
      bool_column("force_closure", "force closure"), double_column("q_eps", "N", "Q_eps"),
      double_column("q_w_D1", "N", "Q_w of D1"),     string_column("trial", "trial id")};
}

RowBatch seed_rows(int n) {
  RowBatch batch = RowBatch::for_schema(seed_schema());
  for (int r = 0; r < n; ++r) {
    batch.values<std::int64_t>(0).push_back(r);
    batch.values<std::int32_t>(1).push_back(r % 3);
    batch.values<bool>(2).push_back(r % 2 == 0);
    batch.values<double>(3).push_back(r * 0.01);
    batch.values<double>(4).push_back(r % 4 == 0 ? std::numeric_limits<double>::infinity() : r);
    batch.values<std::string>(5).push_back("S0" + std::to_string(r % 2) + "_t" + std::to_string(r));
  }
  return batch;
}

void write_seed(const std::filesystem::path& path, int rows, ParquetWriterOptions options) {
  const std::vector<KeyValue> metadata = {
      {"gwsweep.study_file", "study.toml"},
      {"gwsweep.study_toml", "[analysis]\n[[analysis.spread]]\nname = \"s\"\n"}};
  ParquetWriter writer;
  writer.open(path.string(), seed_schema(), options, metadata);
  writer.append(seed_rows(rows));
  writer.close();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FOLDER\n", argv[0]);
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    ParquetWriterOptions plain;
    plain.compression = ParquetCompression::uncompressed;
    ParquetWriterOptions zstd;  // the default codec
    ParquetWriterOptions groups = plain;
    groups.row_group_rows = 4;  // three row groups for 10 rows
    ParquetWriterOptions pages = zstd;
    pages.page_bytes = 1024;  // several pages per chunk
    write_seed(dir / "plain.parquet", 6, plain);
    write_seed(dir / "zstd.parquet", 6, zstd);
    write_seed(dir / "row_groups.parquet", 10, groups);
    write_seed(dir / "pages.parquet", 300, pages);
    write_seed(dir / "zero_rows.parquet", 0, plain);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_parquet_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
