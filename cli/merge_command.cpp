#include "cli/merge_command.hpp"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/results_file.hpp"
#include "cli/run_cli.hpp"
#include "io/output_target.hpp"
#include "jobs/shard_merge.hpp"

namespace gwsweep::cli {
namespace {

struct MergeArguments {
  std::vector<std::string> shards;
  std::string out;
  bool quiet = false;
};

void merge(const MergeArguments& args) {
  // Before reading anything: where the file goes, and whether it can be created there.
  const OutputTarget out = resolve_output_target(args.out);
  for (const std::string& shard : args.shards) {
    require_finished_results(shard);  // an unfinished shard: named, with how to resume it
    if (out.is_regular() && shard == out.path)
      throw usage_error("--out: " + args.out + " is also one of the shards");
  }
  const MergeOutcome outcome = merge_shards(args.shards, out);
  if (!args.quiet && out.kind != OutputKind::standard_output) {
    std::cerr << "gwsweep: merged " << outcome.shards << " shards (" << outcome.rows << " rows, "
              << outcome.row_groups << " row groups) into " << args.out << "\n";
  }
}

}  // namespace

void add_merge_command(CLI::App& app) {
  auto args = std::make_shared<MergeArguments>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Join all the shards of a run (run --shard K/N) into the file a single run writes, byte "
      "for byte; each problem (a missing, repeated or foreign shard) is named");
  cmd->add_option("SHARDS", args->shards, "The shard files, all N of them, in any order")
      ->required();
  cmd->add_option("--out", args->out,
                  "The merged Parquet file: written as FILE.partial and renamed when complete; a "
                  "device, FIFO or '-' (standard output) is written straight")
      ->required();
  cmd->add_flag("--quiet", args->quiet, "No summary line on stderr");
  cmd->callback([args] { merge(*args); });
}

}  // namespace gwsweep::cli
