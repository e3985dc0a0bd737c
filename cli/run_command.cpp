#include "cli/run_command.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "cli/option_values.hpp"
#include "cli/run_cli.hpp"
#include "jobs/study_runner.hpp"
#include "jobs/study_shards.hpp"
#include "jobs/study_spec.hpp"
#ifdef GWSWEEP_WITH_MPI
#include "mpi/mpi_study_run.hpp"
#endif

namespace gwsweep::cli {
namespace {

struct RunArguments {
  std::string study;
  std::string out;
  std::string threads = "0";
  std::string row_group_rows = "16384";
  std::string shard;
  bool resume = false;
  bool quiet = false;
};

// A shell word for the resume hint: quoted only when it needs to be.
std::string shell_word(const std::string& s) {
  if (s.find_first_not_of(
          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_./-+=:,") ==
      std::string::npos)
    return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void run(const RunArguments& args) {
  RunOptions options;
  options.out =
      args.out.empty() ? std::filesystem::path(args.study).stem().string() + ".parquet" : args.out;
  options.threads = parse_integer(args.threads, "--threads");
  options.row_group_rows =
      static_cast<std::uint64_t>(parse_integer(args.row_group_rows, "--row-group-rows"));
  options.resume = args.resume;
  if (!args.shard.empty()) {
    try {
      options.shard = parse_shard_id(args.shard);
    } catch (const std::invalid_argument& e) {
      throw usage_error(std::string("--shard: ") + e.what());
    }
    // A shard needs a name of its own: the default name is the whole study's.
    if (args.out.empty())
      throw usage_error(
          "--shard needs --out (each shard is its own file; gwsweep merge joins them)");
  }
  options.progress = !args.quiet && ::isatty(STDERR_FILENO);

  // Test hooks of the resume tests (docs/testing.md): never set them in production.
  if (const char* rows = std::getenv("GWSWEEP_TEST_KILL_AFTER_ROWS"))
    options.test_kill_after_rows = std::strtoull(rows, nullptr, 10);
  if (const char* k = std::getenv("GWSWEEP_TEST_KILL_IN_CHECKPOINT"))
    options.test_kill_in_checkpoint = std::strtoull(k, nullptr, 10);

  const StudySpec spec = load_study_spec(args.study);
#ifdef GWSWEEP_WITH_MPI
  // Under mpirun: one shard per rank, merged by rank 0 (mpi/mpi_study_run.hpp).
  if (started_by_mpirun()) {
    if (options.shard) throw usage_error("--shard cannot be used under mpirun (each rank is a shard)");
    const MpiRunOutcome mpi = run_study_under_mpi(spec, options);
    if (mpi.rank == 0 && mpi.shard.already_complete && !args.quiet)
      std::cerr << "gwsweep: " << options.out << " is complete: nothing to resume\n";
    if (mpi.merged && !args.quiet)
      std::cerr << "gwsweep: " << mpi.ranks << " ranks; shards merged into " << options.out << "\n";
    if (!mpi.shard.completed && !mpi.shard.already_complete)
      throw std::runtime_error("rank " + std::to_string(mpi.rank) + " of " +
                               std::to_string(mpi.ranks) + ": interrupted after " +
                               std::to_string(mpi.shard.samples_written) + " of " +
                               std::to_string(mpi.shard.total_samples) +
                               " samples of its shard; continue with the same mpirun command "
                               "and --resume");
    return;
  }
#endif
  const RunOutcome outcome = run_study(spec, options);
  // Where a resume continued (printed even with --quiet, as "is complete" is: a batch system's
  // log then shows that a requeued task did not start over).
  if (outcome.resumed_from > 0) {
    std::cerr << "gwsweep: resumed " << options.out << " from its checkpoint at row "
              << outcome.resumed_from << " of " << outcome.total_samples << "\n";
  }
  if (outcome.already_complete) {
    std::cerr << "gwsweep: " << options.out << " is complete: nothing to resume\n";
    return;
  }
  if (!outcome.completed) {
    throw std::runtime_error(
        "interrupted after " + std::to_string(outcome.samples_written) + " of " +
        std::to_string(outcome.total_samples) + " samples; " + outcome.partial_path +
        " is kept; continue with: gwsweep run " + shell_word(args.study) + " --out " +
        shell_word(options.out) + " --row-group-rows " + std::to_string(options.row_group_rows) +
        (options.shard ? " --shard " + shard_id_text(*options.shard) : "") + " --resume");
  }
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run a Monte Carlo study (STUDY.toml) and write every sample to a Parquet file");
  cmd->add_option("study", args->study, "Study file (TOML)")->required();
  cmd->add_option("--out", args->out,
                  "Output Parquet file (default: the study's name with .parquet, here); written "
                  "as FILE.partial and renamed when complete. A symlink's target is written; a "
                  "device, FIFO or '-' (standard output) is written straight (no resume)");
  cmd->add_option("--threads", args->threads, "Threads (default: all cores, or OMP_NUM_THREADS)")
      ->check(integer_in_range(1, kMaxThreads));
  cmd->add_option("--row-group-rows", args->row_group_rows,
                  "Rows per Parquet row group, and samples between checkpoints (default 16384)")
      ->check(integer_at_least(1));
  cmd->add_option("--shard", args->shard,
                  "Compute only shard K of N (K = 1..N: whole row groups, sizes within one row "
                  "group of each other) into --out; gwsweep merge joins the N files into the "
                  "single run's file, byte for byte");
  cmd->add_flag("--resume", args->resume,
                "Continue FILE.partial from its last checkpoint (same study and options)");
  cmd->add_flag("--quiet", args->quiet, "No progress line (it is shown only on a terminal)");
  cmd->callback([args] { run(*args); });
}

}  // namespace gwsweep::cli
