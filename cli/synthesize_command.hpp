#pragma once
// `gwsweep synthesize-trials DESIGN.toml [--out FILE.csv]`: writes a SYNTHETIC trials CSV (one row
// per finger per trial, engine/formats/trials_csv.hpp) generated from a design file by
// jobs/trial_synthesis.hpp: tripod grasps of the sphere of an object file, blocked and random
// conditions, a tunable adaptation of the contacts to the expected disturbance, per-subject
// contact spreads. Not recorded data; docs/synthetic-trials.md is the user guide.

#include <CLI/CLI.hpp>

namespace gwsweep::cli {

/// Adds the `synthesize-trials` subcommand to `app`. The callback checks --out before reading
/// anything, generates every trial in memory and then writes the file (atomically for a regular
/// file, straight for '-' = standard output or a device), so a failure leaves no partial output.
/// It throws gwsweep::InputError for a bad design or object file and std::runtime_error for I/O
/// errors; run_cli (cli/run_cli.hpp) turns them into one error line and an exit status.
void add_synthesize_command(CLI::App& app);

}  // namespace gwsweep::cli
