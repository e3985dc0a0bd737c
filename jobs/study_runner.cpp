#include "jobs/study_runner.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "engine/evaluation/grasp_evaluation.hpp"
#include "io/durable_file.hpp"
#include "io/output_target.hpp"
#include "parquet/checkpoint_journal.hpp"
#include "parquet/parquet_metadata_decoder.hpp"
#include "parquet/parquet_writer.hpp"
#include "jobs/study_sample.hpp"
#include "jobs/study_schema.hpp"
#include "parallel/first_error.hpp"

namespace gwsweep {
namespace {

// Set by the signal handler, read between chunks.
std::atomic<bool> g_stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void request_stop(int) { g_stop_requested.store(true); }

// Installs the stop handler for SIGINT and SIGTERM (one-shot: a second signal acts as default)
// and restores the previous handlers on destruction.
class StopSignals {
 public:
  explicit StopSignals(bool install) : installed_(install) {
    g_stop_requested.store(false);
    if (!installed_) return;
    struct sigaction action {};
    action.sa_handler = request_stop;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopSignals() {
    if (!installed_) return;
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  bool installed_;
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

// Records a checkpoint: the row group the writer has just made durable (checkpoint()), as one
// journal record, so a checkpoint costs the same whatever the number of row groups before it.
// The first checkpoint creates the journal (header and first record, atomically). The test hook
// `kill_in_it` dies inside the checkpoint: for the first, with the journal's temporary written
// and not yet renamed; for a later one, with half its record appended (a torn record).
void write_checkpoint(CheckpointJournal& journal, const std::string& path,
                      const ParquetWriter& writer, std::uint64_t row_group_rows, bool kill_in_it) {
  const std::string record =
      checkpoint_journal::encode_row_group(writer.last_row_group(), writer.checkpoint_bytes());
  if (journal.is_open()) {
    if (kill_in_it) {
      journal.append(std::string_view(record).substr(0, record.size() / 2));
      std::raise(SIGKILL);
    }
    journal.append(record);
    return;
  }
  const std::string start =
      checkpoint_journal::encode_start({row_group_rows, writer.footer_without_row_groups()});
  if (kill_in_it) {
    std::ofstream(path + ".tmp." + std::to_string(::getpid()) + ".0", std::ios::binary)
        << start << record;
    std::raise(SIGKILL);
  }
  journal.create(path, start, record);
}

// Removes "<checkpoint>.tmp.*" files that killed writers left (only called while holding the
// partial file's lock, so no live writer of this output is writing one).
void remove_stale_checkpoint_temporaries(const std::string& checkpoint_path) {
  const std::filesystem::path checkpoint(checkpoint_path);
  std::filesystem::path directory = checkpoint.parent_path();
  if (directory.empty()) directory = ".";
  const std::string prefix = checkpoint.filename().string() + ".tmp.";
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0) {
      std::filesystem::remove(entry.path(), error);
    }
  }
}

// A progress line on stderr, redrawn at most every 0.5 s.
class Progress {
 public:
  Progress(bool enabled, std::uint64_t total, std::uint64_t done)
      : enabled_(enabled), total_(total), start_done_(done), start_(Clock::now()) {}

  void update(std::uint64_t done, bool final = false) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (!final && now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    const double rate = seconds > 0 ? static_cast<double>(done - start_done_) / seconds : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\r%llu / %llu samples (%.1f%%), %.0f samples/s, ETA %.0f s   %s",
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_),
                 total_ ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0,
                 rate, eta, final ? "\n" : "");
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  std::uint64_t total_, start_done_;
  Clock::time_point start_, last_{};
};

}  // namespace

std::string checkpoint_path_for(const std::string& out) {
  return PartialFile::partial_path_for(out) + ".checkpoint";
}

std::uint64_t chunk_samples_for(const StudySpec& spec, std::size_t columns) {
  // What one SampleRecord holds beyond its own size: per disturbance the drawn Disturbance (and
  // its name, when too long for the string's inline buffer), the bins vector, mass and Q_w; per
  // finger a contact and its mu. An estimate, within a small factor of the allocations.
  std::uint64_t record = sizeof(SampleRecord) + 1024;
  for (const Disturbance& d : spec.nominal_disturbances) {
    record += sizeof(Disturbance) + sizeof(std::vector<int>) + 2 * sizeof(double) + d.name.size();
  }
  // A set's members each hold a Q_w in every record (up to 4096 per set).
  for (const DisturbanceSet& set : spec.disturbance_sets)
    record += set.members.size() * sizeof(double) + sizeof(SetMetrics);
  const std::uint64_t per_sample = 2 * record + columns * sizeof(double);
  return std::clamp<std::uint64_t>(kChunkMemoryBytes / per_sample, 16, kChunkSamples);
}

RunOutcome run_study(const StudySpec& spec, const RunOptions& options) {
  if (options.row_group_rows == 0) throw std::invalid_argument("row_group_rows must be > 0");
  if (options.out.empty()) throw std::invalid_argument("no output path");
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  // The samples of this file: the whole study, or one shard's whole row groups.
  const SampleRange range =
      options.shard
          ? shard_sample_range(spec.total_samples(), options.row_group_rows, *options.shard)
          : SampleRange{0, spec.total_samples()};
  const std::uint64_t total = range.size();
  // Before any work: where the file goes, and whether it can be created there.
  const OutputTarget target = resolve_output_target(options.out);
  // A stream (device, FIFO, standard output) is written straight: no partial file, no
  // checkpoints, no resume.
  const bool streamed = !target.is_regular();
  if (streamed && options.resume) {
    throw std::runtime_error(options.out +
                             ": --resume needs a regular output file (a stream cannot be resumed)");
  }
  const std::string checkpoint_path = streamed ? std::string() : checkpoint_path_for(target.path);

  TableSchema schema = study_schema(spec);
  std::vector<KeyValue> metadata = study_key_value_metadata(spec);
  if (options.shard) {
    for (KeyValue& kv : shard_key_value_metadata(*options.shard, range, options.row_group_rows))
      metadata.push_back(std::move(kv));
  }
  ParquetWriterOptions writer_options;
  writer_options.row_group_rows = options.row_group_rows;
  writer_options.zstd_level = kStudyZstdLevel;

  ParquetWriter writer;
  RunOutcome outcome;
  outcome.total_samples = total;
  if (!streamed) outcome.partial_path = PartialFile::partial_path_for(target.path);
  bool resume = options.resume;
  // error_code forms: what cannot be looked at counts as absent (the open that follows names it).
  const auto exists = [](const std::filesystem::path& p) {
    std::error_code ignored;
    return std::filesystem::exists(p, ignored);
  };
  if (resume && !exists(checkpoint_path)) {
    if (!exists(outcome.partial_path) && exists(target.path)) {
      // Finished earlier: the partial file was renamed and the checkpoint removed.
      outcome.already_complete = true;
      outcome.completed = true;
      return outcome;
    }
    resume = false;  // killed before the first checkpoint: nothing kept, start from sample 0
  }
  CheckpointJournal journal;
  if (resume) {
    CheckpointJournalContents c = read_checkpoint_journal(checkpoint_path);
    parquet_format::DecodedFileMetaData decoded;
    try {
      decoded = parquet_format::decode_file_metadata(c.header.footer);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(checkpoint_path + ": damaged checkpoint footer: " + e.what());
    }
    // The file must continue the same study: same metadata (study text, seed, schema units) and
    // the same row-group size, or the result would not be the uninterrupted run's file.
    std::vector<KeyValue> expected = schema_key_value_metadata(schema);
    expected.insert(expected.end(), metadata.begin(), metadata.end());
    std::string differs;
    if (c.header.row_group_rows != options.row_group_rows) {
      differs = "--row-group-rows: it was written with " + std::to_string(c.header.row_group_rows) +
                ", this run has " + std::to_string(options.row_group_rows);
    } else if (decoded.schema.size() != schema.size() + 1 ||
               decoded.key_value_metadata.size() != expected.size()) {
      differs = "its columns";
    } else {
      for (std::size_t i = 0; i < expected.size() && differs.empty(); ++i) {
        if (!(decoded.key_value_metadata[i] == expected[i])) {
          differs = decoded.key_value_metadata[i].key;
        }
      }
    }
    if (!differs.empty()) {
      throw std::runtime_error(outcome.partial_path +
                               ": was written by a different study (it differs in " + differs +
                               "); run without --resume to start over");
    }
    for (std::size_t g = 0; g < c.row_groups.size(); ++g) {
      // Checkpoints are taken at row-group boundaries only: every group recorded is full.
      if (c.row_groups[g].num_rows != static_cast<std::int64_t>(options.row_group_rows)) {
        throw std::runtime_error(checkpoint_path + ": checkpoint record " + std::to_string(g + 1) +
                                 " has " + std::to_string(c.row_groups[g].num_rows) +
                                 " rows, not " + std::to_string(options.row_group_rows));
      }
    }
    writer.resume(target.path, schema, writer_options, metadata, std::move(c.row_groups),
                  c.partial_bytes);
    // Only now, holding the partial file's lock: a torn last record goes before new ones follow.
    journal.reopen(checkpoint_path, c.valid_bytes);
    outcome.resumed_from = writer.num_rows();
  } else {
    writer.open(target, schema, writer_options, metadata);
    if (!streamed) std::filesystem::remove(checkpoint_path);
  }
  if (!streamed) remove_stale_checkpoint_temporaries(checkpoint_path);
  std::uint64_t checkpoints_written = 0;  // by this process (the test hook counts them)

  StopSignals signals(options.handle_signals);
  Progress progress(options.progress, total, writer.num_rows());

  // Per-thread evaluators, allocated once.
  std::vector<GraspEvaluator> evaluators;
  evaluators.reserve(static_cast<std::size_t>(threads));
  const std::vector<Disturbance> disturbances = evaluator_disturbances(spec);
  for (int t = 0; t < threads; ++t) evaluators.emplace_back(spec.eval, disturbances);
  // Two chunks of records: one is computed while the other is written.
  const std::uint64_t chunk_samples = chunk_samples_for(spec, schema.size());
  const auto chunk_capacity =
      static_cast<std::size_t>(std::min(chunk_samples, std::max<std::uint64_t>(total, 1)));
  std::vector<SampleRecord> records[2] = {std::vector<SampleRecord>(chunk_capacity),
                                          std::vector<SampleRecord>(chunk_capacity)};
  RowBatch batch = RowBatch::for_schema(schema);

  // Appends a computed chunk of samples [begin, end) in sample order; at a row-group boundary
  // (the writer has just flushed the group) checkpoints. Returns true when the run is to stop
  // there. Sample indices are the study's; `done` counts this file's rows.
  const auto write_chunk = [&](const std::vector<SampleRecord>& chunk, std::uint64_t begin,
                               std::uint64_t end) {
    batch.clear();
    for (std::uint64_t s = begin; s < end; ++s) append_sample_row(spec, chunk[s - begin], batch);
    writer.append(batch);
    const std::uint64_t done = end - range.first;
    if (options.test_kill_after_rows != 0 && done >= options.test_kill_after_rows)
      std::raise(SIGKILL);
    progress.update(done);
    if (options.on_progress) options.on_progress(done, total);
    // (range.first is a row-group boundary, so the study's sample index tells where groups end.)
    if (end % options.row_group_rows != 0 || end == range.end) return false;
    if (streamed) return g_stop_requested.load();
    writer.checkpoint();
    ++checkpoints_written;
    write_checkpoint(journal, checkpoint_path, writer, options.row_group_rows,
                     checkpoints_written == options.test_kill_in_checkpoint);
    return g_stop_requested.load();
  };

  // Chunk k is computed by all threads while one of them first writes chunk k - 1 (a pipeline
  // of depth two), so the serial writing overlaps the parallel evaluation.
  struct Chunk {
    std::uint64_t begin = 0, end = 0;
    int buffer = 0;
  };
  std::optional<Chunk> pending;  // computed, not yet written
  std::uint64_t next = range.first + writer.num_rows();
  int buffer = 0;
  while (next < range.end || pending) {
    Chunk compute{next, next, buffer};
    if (next < range.end) {
      const std::uint64_t to_group_end = options.row_group_rows - next % options.row_group_rows;
      compute.end = std::min({range.end, next + chunk_samples, next + to_group_end});
    }
    const auto count = static_cast<std::int64_t>(compute.end - compute.begin);
    std::vector<SampleRecord>& out = records[buffer];
    bool stop = false;
    FirstError write_error, compute_error;  // exceptions never leave the parallel region
    // The parallel loop: each sample is a pure function of (spec, index), written to its slot.
#pragma omp parallel num_threads(threads)
    {
#pragma omp single nowait
      if (pending) {
        run_keeping_errors(write_error, 0, [&] {
          stop = write_chunk(records[pending->buffer], pending->begin, pending->end);
        });
      }
#pragma omp for schedule(dynamic, 16) nowait
      for (std::int64_t i = 0; i < count; ++i) {
        if (compute_error.any()) continue;
        run_keeping_errors(compute_error, static_cast<std::size_t>(i), [&] {
          compute_sample(spec, compute.begin + static_cast<std::uint64_t>(i),
                         evaluators[static_cast<std::size_t>(omp_get_thread_num())],
                         out[static_cast<std::size_t>(i)]);
        });
      }
    }
    write_error.rethrow_if_any();
    compute_error.rethrow_if_any();
    if (stop && streamed) {
      throw std::runtime_error(target.named + ": interrupted after " +
                               std::to_string(pending->end - range.first) + " of " +
                               std::to_string(total) +
                               " samples; what was written there is an incomplete file");
    }
    if (stop) {
      // Stopped at a checkpoint: the chunk computed meanwhile is dropped (resume recomputes it).
      const std::uint64_t written = pending->end - range.first;
      writer.suspend();
      progress.update(written, true);
      outcome.samples_written = written;
      return outcome;
    }
    pending.reset();
    if (count > 0) pending = compute;
    next = compute.end;
    buffer ^= 1;
  }
  writer.close();
  journal.close();
  if (!streamed) std::filesystem::remove(checkpoint_path);
  progress.update(next - range.first, true);
  outcome.completed = true;
  outcome.samples_written = next - range.first;
  return outcome;
}

}  // namespace gwsweep
