#pragma once
// The outputs of `gwsweep summarize`: a readable table for the terminal, and the same numbers as
// files (CSV or Parquet), one row per (group, metric) and, with --compare, one row per
// (--by group, metric) in a second table.
//
// Undefined statistics (the mean of a group with no finite value, the sd of fewer than two, a
// comparison without finite values on one side) are never NaN: `-` on the terminal, an empty cell
// in CSV, and 0 in Parquet (whose gwsweep files have no nulls), where the boolean columns has_mean,
// has_sd and has_difference say which values hold. The bootstrap settings travel with the numbers:
// leading `# ` comment lines in CSV, key-value metadata "gwsweep.summarize.*" in Parquet.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "io/output_target.hpp"
#include "table/table_schema.hpp"
#include "stats/summary_stats.hpp"

namespace gwsweep {

/// One cell of an output table; monostate is an undefined value.
using SummaryCell = std::variant<std::monostate, bool, std::int64_t, double, std::string>;

/// An output table: its columns (names, types, descriptions) and rows of cells.
struct SummaryOutputTable {
  TableSchema columns;
  std::vector<std::vector<SummaryCell>> rows;
};

/// The per-group table (see docs/summarize.md for the columns).
SummaryOutputTable summary_output_table(const Summary& summary);
/// The comparison table; no rows without --compare.
SummaryOutputTable comparison_output_table(const Summary& summary);

/// The key-value records of the run: source file, resamples, seed, level, methods, generator.
std::vector<KeyValue> summary_provenance(const Summary& summary, const std::string& source);

/// The terminal view: a header line with the bootstrap settings, then the aligned per-group
/// table (4 significant digits, intervals as [lower, upper]) and, with --compare, the aligned
/// comparison table.
std::string format_summary_text(const Summary& summary, const std::string& source);

/// `table` as CSV (RFC 4180 quoting), preceded by one `# key: value` line per provenance entry.
/// Doubles in the shortest form that reads back exactly, +inf as `inf`.
std::string format_summary_csv(const SummaryOutputTable& table,
                               const std::vector<KeyValue>& provenance);

/// Writes `table` as a Parquet file to `target` (a regular file atomically, a stream straight:
/// see ParquetWriter), with `provenance` as key-value metadata. Throws std::runtime_error on I/O
/// errors and std::invalid_argument if a group column's name clashes with a statistics column.
void write_summary_parquet(const OutputTarget& target, const SummaryOutputTable& table,
                           const std::vector<KeyValue>& provenance);

/// Where the comparison table goes when the summary goes to `path`: "x.csv" -> "x.compare.csv".
std::string comparison_output_path(const std::string& path);

}  // namespace gwsweep
