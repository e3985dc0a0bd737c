#include "jobs/eval_pipeline.hpp"

#include <omp.h>

#include <algorithm>
#include <exception>
#include <string>

#include "parallel/first_error.hpp"

namespace gwsweep {
namespace {

// Grasps per unit of parallel work: one string of formatted rows each, so that rows are
// written in order without a string per row.
constexpr std::size_t kRowsPerChunk = 64;

int team_size(int threads) { return threads > 0 ? threads : omp_get_max_threads(); }

// Per thread: an evaluator (it owns the kernel's buffers) and a row reused from grasp to grasp.
struct Worker {
  Worker(const EvalPipelineModel& model) : evaluator(model.eval, model.disturbances) {}
  GraspEvaluator evaluator;
  EvalRow row;
};

std::vector<Worker> make_workers(const EvalPipelineModel& model, int team) {
  std::vector<Worker> workers;
  workers.reserve(static_cast<std::size_t>(team));
  for (int t = 0; t < team; ++t) workers.emplace_back(model);
  return workers;
}

// One block of grasps read from the file and the formatted rows of its chunks.
struct Block {
  std::vector<GraspRecord> grasps;
  std::size_t count = 0;
  std::vector<std::string> chunks;

  std::size_t chunk_count() const { return (count + kRowsPerChunk - 1) / kRowsPerChunk; }
};

// Evaluates and formats the rows of chunk `c` of `block` into block.chunks[c].
void evaluate_chunk(Block& block, std::size_t c, Worker& worker, const EvalPipelineModel& model) {
  std::string& text = block.chunks[c];
  text.clear();
  const std::size_t end = std::min(block.count, (c + 1) * kRowsPerChunk);
  EvalRow& row = worker.row;
  row.q_w.resize(model.disturbances.size());
  for (std::size_t i = c * kRowsPerChunk; i < end; ++i) {
    const GraspRecord& grasp = block.grasps[i];
    row.grasp = grasp.id;
    row.quality = worker.evaluator.evaluate(grasp.contacts, row.q_w);
    append_eval_row(text, row, model.layout);
  }
}

void write_block(const Block& block, PartialFile& out) {
  for (std::size_t c = 0; c < block.chunk_count(); ++c) out.write(block.chunks[c]);
}

}  // namespace

std::uint64_t evaluate_grasps_csv(GraspCsvReader& reader, const EvalPipelineModel& model,
                                  PartialFile& out, const EvalPipelineOptions& options) {
  out.write(eval_table_header(model.layout));
  const int team = team_size(options.threads);
  std::vector<Worker> workers = make_workers(model, team);
  const std::size_t capacity = std::max<std::size_t>(options.block_grasps, 1);
  Block blocks[2];
  for (Block& b : blocks) {
    b.grasps.resize(capacity);
    b.chunks.resize((capacity + kRowsPerChunk - 1) / kRowsPerChunk);
  }

  std::uint64_t total = 0;
  int current = 0;
  blocks[current].count = reader.read(blocks[current].grasps);
  bool written_previous = true;  // nothing before block 0
  while (blocks[current].count > 0) {
    Block& compute = blocks[current];
    Block& other = blocks[current ^ 1];
    FirstError io_error, compute_error;
    const auto chunks = static_cast<std::int64_t>(compute.chunk_count());
#pragma omp parallel num_threads(team)
    {
#pragma omp single nowait
      {
        // The serial part: the previous block's rows out, the next block in.
        try {
          if (!written_previous) write_block(other, out);
          other.count = 0;
          other.count = reader.read(other.grasps);
        } catch (...) {
          io_error.keep(0);
        }
      }
#pragma omp for schedule(dynamic, 1) nowait
      for (std::int64_t c = 0; c < chunks; ++c) {
        if (compute_error.any()) continue;
        try {
          evaluate_chunk(compute, static_cast<std::size_t>(c),
                         workers[static_cast<std::size_t>(omp_get_thread_num())], model);
        } catch (...) {
          compute_error.keep(static_cast<std::size_t>(c));
        }
      }
    }
    compute_error.rethrow_if_any();
    total += compute.count;
    if (io_error.any()) {
      // A bad line further on: the rows before this block are out; these go too, so the output
      // stops at a block boundary before the bad line, then the error is reported.
      write_block(compute, out);
      io_error.rethrow_if_any();
    }
    written_previous = false;
    current ^= 1;
  }
  // The last computed block (the one before the empty read).
  if (total > 0) write_block(blocks[current ^ 1], out);
  return total;
}

std::uint64_t evaluate_rows(std::size_t count, const MakeEvalRow& make_row,
                            const EvalPipelineModel& model, PartialFile& out,
                            const EvalPipelineOptions& options) {
  const std::string header = eval_table_header(model.layout);
  const int team = team_size(options.threads);
  std::vector<Worker> workers = make_workers(model, team);
  std::vector<std::string> chunks((count + kRowsPerChunk - 1) / kRowsPerChunk);
  FirstError error;
  const auto chunk_count = static_cast<std::int64_t>(chunks.size());
#pragma omp parallel for num_threads(team) schedule(dynamic, 1)
  for (std::int64_t c = 0; c < chunk_count; ++c) {
    if (error.any()) continue;
    try {
      Worker& worker = workers[static_cast<std::size_t>(omp_get_thread_num())];
      const auto first = static_cast<std::size_t>(c) * kRowsPerChunk;
      const std::size_t end = std::min(count, first + kRowsPerChunk);
      for (std::size_t i = first; i < end; ++i) {
        make_row(i, worker.evaluator, worker.row);
        append_eval_row(chunks[static_cast<std::size_t>(c)], worker.row, model.layout);
      }
    } catch (...) {
      error.keep(static_cast<std::size_t>(c));
    }
  }
  error.rethrow_if_any();
  // Everything is evaluated before the first byte is written: an in-memory table is all or
  // nothing, even on a stream.
  out.write(header);
  for (const std::string& chunk : chunks) out.write(chunk);
  return count;
}

}  // namespace gwsweep
