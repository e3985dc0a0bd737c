#pragma once
// `gwsweep eval GRASPS.csv --torque-scale RHO [options]`: force closure, Q_eps and Q_w of every
// grasp in a grasps CSV (engine/formats/grasp_csv.hpp), written as the eval table (engine/formats/eval_table.hpp).
// `gwsweep eval --object OBJECT.toml --markers MARKERS.csv [options]`: the same for the grasps made
// by projecting recorded markers (engine/formats/marker_csv.hpp) onto the object's surface
// (engine/formats/object_loader.hpp), in the object's torque frame; `--disturbance` may then also name the
// object's disturbance sets (or `all`), and the table adds per finger the projected contact point,
// inward normal and marker distance. docs/objects-and-markers.md is the user guide.

#include <CLI/CLI.hpp>

namespace gwsweep::cli {

/// Adds the `eval` subcommand, with its options and its callback, to `app`. The callback reads
/// and evaluates every grasp and builds the whole table in memory before writing anything, so a
/// failure never leaves partial output. It throws CLI::ValidationError for command-line errors
/// and gwsweep::InputError or std::runtime_error for bad data or I/O; run_cli (cli/run_cli.hpp)
/// turns those into one error line and an exit status.
void add_eval_command(CLI::App& app);

}  // namespace gwsweep::cli
