#pragma once
// `gwsweep report RESULTS.parquet... --out REPORT.html [--resamples N] [--seed S] [--threads N]
// [--quiet]`: one self-contained HTML page of a study (viz/report_data.hpp, viz/report_page.hpp):
// its settings, fractions per grid point, distributions, sensitivity curves with bootstrap
// bands, the analyses of a study of trials, and the samples chosen for GWS pictures.
// docs/report.md is the user's guide.

#include <CLI/CLI.hpp>

namespace gwsweep::cli {

/// Adds the `report` subcommand to `app`. Bad options and an --out that cannot be written are
/// refused before the results are read (exit 2); an unreadable file or a malformed [analysis],
/// input errors (exit 1). The page is written atomically once everything is computed.
void add_report_command(CLI::App& app);

}  // namespace gwsweep::cli
