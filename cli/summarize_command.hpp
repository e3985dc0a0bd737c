#pragma once
// `gwsweep summarize RESULTS.parquet [--by COL,...] [--metrics M,...] [--ci 0.95]
// [--resamples 10000] [--seed S] [--out FILE.csv|FILE.parquet] [--compare COL=A,B] [--threads N]`:
// per-group statistics of a result file's Q metrics with bootstrap confidence intervals
// (stats/summary_stats.hpp), printed as a table and optionally written to a file
// (stats/summary_table.hpp). docs/summarize.md is the user's guide.

#include <CLI/CLI.hpp>

namespace gwsweep::cli {

/// Adds the `summarize` subcommand to `app`. Option values are checked before the file is read
/// (CLI::ValidationError, exit status 2); a request that does not fit the file (unknown column,
/// absent comparison value) is also a usage error; an unreadable or foreign file, or an output
/// that cannot be written, is an input error (exit status 1). Nothing is written unless the
/// whole summary was computed.
void add_summarize_command(CLI::App& app);

}  // namespace gwsweep::cli
