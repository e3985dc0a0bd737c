#pragma once
// A study under mpirun (OpenMPI): rank r of P computes shard r+1 of P (jobs/study_shards.hpp)
// into "<out>.shard-<r+1>-of-<P>" with its own OpenMP threads; when every rank has finished its
// shard, rank 0 merges them into <out> (byte for byte the single run's file) and removes them.
//
// Failure and resume: the ranks share nothing but one reduction at the end, so a rank that dies
// costs only its own shard's unfinished row group. mpirun then stops the others with SIGTERM:
// each finishes its current row group, checkpoints and keeps its partial shard (the runner's
// signal handling). Re-running the same command with --resume (and the same P) resumes every
// shard from its checkpoint, skips the finished ones, and merges. When <out> is already there
// and no shard is, --resume reports the run complete.

#include <string>

#include "jobs/study_runner.hpp"
#include "jobs/study_spec.hpp"

namespace gwsweep {

/// True when this process was started by OpenMPI's mpirun (OMPI_COMM_WORLD_SIZE is set).
bool started_by_mpirun();

/// The shard file of rank `rank` (0-based) of `ranks` for the output `out`.
std::string mpi_shard_path(const std::string& out, int rank, int ranks);

struct MpiRunOutcome {
  int rank = 0;
  int ranks = 1;
  RunOutcome shard;       ///< this rank's shard run
  bool merged = false;    ///< rank 0: the shards were merged into the output
  bool all_done = false;  ///< every rank completed its shard
};

/// Runs `spec` under MPI as described above: MPI_Init, this rank's shard (options.shard must be
/// unset; options.out is the final file, a regular file), the reduction, rank 0's merge,
/// MPI_Finalize. A rank's own error is rethrown (std::runtime_error prefixed "rank R of P: ")
/// after the reduction, so that no rank waits forever for another. Throws std::runtime_error on
/// rank 0 when another rank failed (its shards are kept for --resume).
MpiRunOutcome run_study_under_mpi(const StudySpec& spec, RunOptions options);

}  // namespace gwsweep
