#pragma once
// Checks on a results file named on the command line (summarize, analyze) that the Parquet
// reader cannot make: an unfinished run's partial file is named as such, with how to finish it.

#include <string>

namespace gwsweep::cli {

/// Throws std::runtime_error when `path` is a run's partial file ("X.partial"), or does not exist
/// while "X.partial" does: the message says the run is unfinished and how to resume it.
void require_finished_results(const std::string& path);

}  // namespace gwsweep::cli
