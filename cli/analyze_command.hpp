#pragma once
// `gwsweep analyze RESULTS.parquet [--analyses FILE.toml] [--out FILE.csv] [--resamples N]
// [--permutations N] [--seed S] [--threads N]`: runs the [analysis] section of the study that
// wrote RESULTS (recorded in the file), or of FILE.toml, at every grid point
// (stats/trial_analyses.hpp), prints the tables and verdict matrices, and optionally writes
// them as one CSV. docs/analyses.md is the user's guide.

#include <CLI/CLI.hpp>

namespace gwsweep::cli {

/// Adds the `analyze` subcommand to `app`. Bad option values and analyses that do not fit the
/// file (a missing column) are usage errors (exit 2); an unreadable file, a malformed [analysis]
/// section or an unwritable output, input errors (exit 1). Nothing is written unless every
/// analysis was computed.
void add_analyze_command(CLI::App& app);

}  // namespace gwsweep::cli
