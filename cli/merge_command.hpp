#pragma once
// `gwsweep merge SHARDS... --out FILE`: the single run's file from all the shards of a run
// (jobs/shard_merge.hpp).

#include <CLI/CLI.hpp>

namespace gwsweep::cli {

void add_merge_command(CLI::App& app);

}  // namespace gwsweep::cli
