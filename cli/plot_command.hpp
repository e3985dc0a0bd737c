#pragma once
// `gwsweep plot gws`: pictures of the grasp wrench space of chosen grasps (docs/visualisation.md):
// a self-contained interactive HTML page (--out) and/or a static SVG (--svg). The grasps come
// as for `eval` (a grasps CSV, or --object with --markers or --trials; the same options, from
// cli/grasp_inputs.hpp), in `slice` or `projection` space.

#include <CLI/CLI.hpp>

namespace gwsweep::cli {

/// Adds the `plot` subcommand with its `gws` subcommand. Errors as every command: one line,
/// exit status 2 for the command line (6d space, an unknown --grasp id), 1 for bad input files;
/// nothing is written then.
void add_plot_command(CLI::App& app);

}  // namespace gwsweep::cli
