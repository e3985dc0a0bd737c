#include "mpi/mpi_study_run.hpp"

#include <mpi.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "io/durable_file.hpp"
#include "io/output_target.hpp"
#include "jobs/shard_merge.hpp"

namespace gwsweep {
namespace {

// MPI_Init on construction, MPI_Finalize on destruction (also when unwinding), so no exit path
// leaves mpirun waiting for a rank that never finalised.
class MpiSession {
 public:
  MpiSession() {
    int provided = 0;
    // Only the main thread calls MPI (outside the OpenMP regions): FUNNELED is enough.
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
      throw std::runtime_error("MPI_Init_thread failed");
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
  }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int ranks() const { return ranks_; }

  // The smallest of every rank's `value`.
  int all_min(int value) const {
    int result = 0;
    MPI_Allreduce(&value, &result, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return result;
  }

 private:
  int rank_ = 0;
  int ranks_ = 1;
};

bool exists(const std::string& path) {
  std::error_code ignored;
  return std::filesystem::exists(path, ignored);
}

}  // namespace

bool started_by_mpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr; }

std::string mpi_shard_path(const std::string& out, int rank, int ranks) {
  return out + ".shard-" + std::to_string(rank + 1) + "-of-" + std::to_string(ranks);
}

MpiRunOutcome run_study_under_mpi(const StudySpec& spec, RunOptions options) {
  if (options.shard) throw std::invalid_argument("--shard cannot be combined with mpirun");
  const OutputTarget target = resolve_output_target(options.out);
  if (!target.is_regular())
    throw std::runtime_error(options.out + ": under mpirun the output must be a regular file");
  MpiSession mpi;
  MpiRunOutcome outcome;
  outcome.rank = mpi.rank();
  outcome.ranks = mpi.ranks();
  const auto ranks = static_cast<std::uint64_t>(mpi.ranks());
  std::vector<std::string> shard_paths;
  for (int r = 0; r < mpi.ranks(); ++r) shard_paths.push_back(mpi_shard_path(target.path, r, mpi.ranks()));
  const std::string& mine = shard_paths[static_cast<std::size_t>(mpi.rank())];

  // --resume after the merge: the output is there and the shards are gone.
  const bool finished_before = options.resume && exists(target.path) && !exists(mine) &&
                               !exists(PartialFile::partial_path_for(mine));
  std::exception_ptr error;
  if (!finished_before) {
    try {
      RunOptions shard_options = options;
      shard_options.out = mine;
      shard_options.shard = ShardId{static_cast<std::uint64_t>(mpi.rank()) + 1, ranks};
      outcome.shard = run_study(spec, shard_options);
    } catch (...) {
      error = std::current_exception();
    }
  }
  const int done = finished_before || (!error && outcome.shard.completed) ? 1 : 0;
  // 1 only when every rank has its shard complete (or the run was merged before).
  outcome.all_done = mpi.all_min(done) == 1;
  const int all_finished_before = mpi.all_min(finished_before ? 1 : 0);
  if (error) {
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& e) {
      throw std::runtime_error("rank " + std::to_string(mpi.rank()) + " of " +
                               std::to_string(mpi.ranks()) + ": " + e.what());
    }
  }
  if (all_finished_before == 1) {
    outcome.shard.already_complete = true;
    outcome.shard.completed = true;
    return outcome;
  }
  if (!outcome.all_done) {
    if (mpi.rank() == 0 && done == 1)
      throw std::runtime_error("another rank did not finish its shard; the shards (" +
                               mpi_shard_path(target.path, 0, mpi.ranks()) +
                               " ...) are kept: run the same command with --resume");
    return outcome;  // this rank's own stop is reported by its outcome
  }
  if (mpi.rank() == 0) {
    merge_shards(shard_paths, target);
    for (const std::string& path : shard_paths) std::filesystem::remove(path);
    outcome.merged = true;
  }
  return outcome;
}

}  // namespace gwsweep
