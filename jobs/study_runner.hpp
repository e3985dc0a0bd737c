#pragma once
// Runs a study: draws and evaluates every sample in parallel (OpenMP; one of the two parallel
// loops, the bootstrap's is the other) and streams the rows, in sample order, to a Parquet file.
//
// Chunks: samples are computed in chunks of at most kChunkSamples that never cross a row-group
// boundary; each chunk is evaluated in parallel (one GraspEvaluator per thread) into per-sample
// records, then appended in sample order. The appending is pipelined: while all threads compute
// chunk k, one of them first appends chunk k - 1 and writes it, so the serial part overlaps the
// parallel one. Memory is two chunks of records plus one row group of buffered columns, whatever
// the number of samples (chunk_samples_for keeps the records within kChunkMemoryBytes).
//
// Checkpoints and resume: after each complete row group the writer checkpoints (fsync) and the
// runner appends that row group's record to the checkpoint journal "<out>.partial.checkpoint"
// (parquet/checkpoint_journal.hpp: created with the first checkpoint, then one fdatasync'ed
// record per row group, so a checkpoint costs the same however many came before). --resume
// reads it, checks that the study, seed and row-group size are those of the partial file, takes
// the longest prefix of valid records (a record torn by a kill is ignored and cut off), cuts the
// partial file back to the size the last valid record gives (a torn row group goes) and
// continues from the next sample. Because every sample's numbers depend only on (seed, index)
// and row groups always hold row_group_rows rows, the finished file is byte for byte the file
// an uninterrupted run writes.
//
// Resume from any kill: without a checkpoint (killed before the first row group was complete)
// --resume starts from sample 0; when the final file exists and nothing is partial, it reports
// the run complete and does nothing. Temporary checkpoint files a kill left behind
// ("<out>.partial.checkpoint.tmp.PID.N", from creating the journal) are removed once the run
// holds the partial file.
//
// Shards (RunOptions::shard, jobs/study_shards.hpp): the same loop over one shard's samples
// only, which start at a row-group boundary, so its file's row groups are the single run's.
//
// Signals: while run_study runs, the first SIGINT or SIGTERM asks it to stop; it finishes the
// current row group, checkpoints, keeps the partial file, and returns completed = false (the
// chunk of the next row group computed meanwhile is dropped). A second
// signal kills the process the default way (the last checkpoint still resumes).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "jobs/study_shards.hpp"
#include "jobs/study_spec.hpp"

namespace gwsweep {

/// Samples per parallel chunk (at most; chunks end at row-group boundaries, and are smaller for
/// studies whose samples are large: chunk_samples_for).
inline constexpr std::uint64_t kChunkSamples = 4096;

/// Memory for the chunks' per-sample records and the batch of rows they become: the runner
/// holds two chunks of records (one computed while the other is written) and one batch.
inline constexpr std::uint64_t kChunkMemoryBytes = std::uint64_t{64} << 20;

/// Samples per chunk for `spec`: kChunkSamples, or fewer (at least 16) when two chunks of its
/// records and their batch of `columns` values per row would exceed kChunkMemoryBytes. A record
/// holds, per disturbance, its drawn copy, bins, mass and Q_w: with a thousand disturbance sets,
/// 4096-sample chunks took 0.9 GB. The chunk size never changes the file (rows reach the writer
/// in sample order whatever the chunks), only how often the threads synchronise.
std::uint64_t chunk_samples_for(const StudySpec& spec, std::size_t columns);

/// The ZSTD level of study files: zstd's first fast level. Measured on the runner benchmark's
/// projection study (results/runner-benchmarks.md, 2026-12-24): ZSTD took 0.28 us per sample at
/// level 3 (a fifth of the kernel's time without the facet count) and 0.06 us at -1, for files
/// 9% larger (219.6 against 201.7 bytes per sample; level 1 saves only a tenth of the time). The
/// values are the same; pages are plain zstd frames that every reader decodes whatever the level.
inline constexpr int kStudyZstdLevel = -1;

struct RunOptions {
  /// The final Parquet path: a regular file (or a symlink to one, whose target is written), or a
  /// stream (character device, FIFO, "-" for standard output) written straight, which can be
  /// neither checkpointed nor resumed. Checked before any sample is computed.
  std::string out;
  int threads = 0;                       ///< <= 0: OpenMP's default (all cores, or OMP_NUM_THREADS)
  bool resume = false;                   ///< continue "<out>.partial" from its checkpoint file
  bool progress = false;                 ///< a progress line on stderr (the CLI sets it for a tty)
  std::uint64_t row_group_rows = 16384;  ///< > 0
  bool handle_signals = true;            ///< install the SIGINT/SIGTERM handlers for the run
  /// Compute and write only this shard's samples (jobs/study_shards.hpp), with the shard in the
  /// file's metadata; resumable like a whole run. nullopt: the whole study.
  std::optional<ShardId> shard;
  /// Test hook (the resume tests): the process kills itself with SIGKILL once this many rows
  /// (of this file) have been handed to the writer (0: never). Set from GWSWEEP_TEST_KILL_AFTER_ROWS by the CLI.
  std::uint64_t test_kill_after_rows = 0;
  /// Test hook: SIGKILL while writing checkpoint number K (1-based) (0: never); for K = 1 after
  /// the new journal's temporary file is on disk and before it is renamed into place, for K > 1
  /// after half of the K-th record is appended (a torn record). GWSWEEP_TEST_KILL_IN_CHECKPOINT.
  std::uint64_t test_kill_in_checkpoint = 0;
  /// Called with (rows written, total rows) each time a chunk of rows has been handed to the
  /// writer, in order, from whichever thread writes (one call at a time; the Python module's
  /// progress bar). An exception it throws ends the run as a write error would. Empty: none.
  std::function<void(std::uint64_t done, std::uint64_t total)> on_progress;
};

struct RunOutcome {
  bool completed = false;             ///< false: stopped by a signal, partial file kept
  std::uint64_t samples_written = 0;  ///< rows in the file (or in its complete row groups)
  std::uint64_t total_samples = 0;    ///< rows the file has when complete (the shard's, for one)
  std::uint64_t resumed_from = 0;     ///< rows already there when resuming
  bool already_complete = false;      ///< --resume found the finished file and nothing to resume
  std::string partial_path;  ///< the partial file kept when not completed ("" for a stream)
};

/// The checkpoint file that goes with the output `out`.
std::string checkpoint_path_for(const std::string& out);

/// Runs `spec` into options.out. Throws std::runtime_error (one line, naming the file) on I/O
/// errors, and for --resume when there is no partial or checkpoint file or they belong to a
/// different study, seed or row-group size. Throws std::invalid_argument for bad options.
RunOutcome run_study(const StudySpec& spec, const RunOptions& options);

}  // namespace gwsweep
