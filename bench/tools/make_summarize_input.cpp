// Writes a results file for the summarize CLI benchmark (bench/tools/summarize_before_after.sh):
// GROUPS groups (int32 column grid_point) of VALUES rows each, with a boolean force_closure and
// one Q-like metric q_eps (lognormal, fixed seed), through gwsweep's own Parquet writer.
//
//   make_summarize_input GROUPS VALUES OUT.parquet

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

#include "parquet/parquet_writer.hpp"

int main(int argc, char** argv) {
  using namespace gwsweep;
  if (argc != 4) {
    std::cerr << "usage: make_summarize_input GROUPS VALUES OUT.parquet\n";
    return 2;
  }
  const long groups = std::atol(argv[1]), values = std::atol(argv[2]);
  if (groups < 1 || values < 1) {
    std::cerr << "make_summarize_input: GROUPS and VALUES must be positive integers\n";
    return 2;
  }
  const TableSchema schema = {int32_column("grid_point", "", "group"),
                              bool_column("force_closure", "force closure"),
                              double_column("q_eps", "N", "Q-like lognormal values")};
  RowBatch batch = RowBatch::for_schema(schema);
  std::mt19937_64 engine(20261213);
  std::lognormal_distribution<double> lognormal(-3.0, 0.75);
  for (long g = 0; g < groups; ++g) {
    for (long i = 0; i < values; ++i) {
      batch.values<std::int32_t>(0).push_back(static_cast<std::int32_t>(g));
      const double q = lognormal(engine);
      batch.values<bool>(1).push_back(q > 0.02);
      batch.values<double>(2).push_back(q);
    }
  }
  ParquetWriter writer;
  writer.open(std::string(argv[3]), schema);
  writer.append(batch);
  writer.close();
  return 0;
}
