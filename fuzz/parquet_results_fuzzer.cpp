// Fuzzes the Parquet reader (`gwsweep summarize` / `analyze RESULTS.parquet`): ParquetReader on the
// bytes written to a scratch file, then read_all(), as those commands do. The documented failure
// is std::runtime_error naming the file (InputError is one too).

#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz/fuzz_support.hpp"
#include "parquet/parquet_reader.hpp"
#include "table/row_batch.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gwsweep;
  const std::filesystem::path path = fuzz::write_scratch_file("results.parquet", data, size);
  try {
    ParquetReader reader(path.string());
    const RowBatch rows = reader.read_all();
    fuzz::require(rows.columns.size() == reader.schema().size(), "a column missing");
    for (const ColumnValues& column : rows.columns) {
      fuzz::require(column_size(column) == reader.num_rows(), "a column of another length");
    }
  } catch (const std::runtime_error& e) {
    fuzz::rejected(e);
  }
  return 0;
}
