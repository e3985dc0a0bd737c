#pragma once
// The `eval` command's pipeline: grasps in, one CSV row of metrics per grasp out, in input
// order, on all threads, in memory that does not grow with the input.
//
// A grasps CSV is read a block at a time. While one thread writes the rows of the block before
// and reads the block after, all threads evaluate and format the current block (a pipeline of
// depth two, as in the study runner), so parsing and writing overlap the evaluation. Every row
// depends only on its grasp, so the table is the same for any thread count, byte for byte.

#include <cstddef>
#include <functional>
#include <vector>

#include "engine/evaluation/grasp_evaluation.hpp"
#include "engine/formats/eval_table.hpp"
#include "engine/formats/grasp_csv.hpp"
#include "io/durable_file.hpp"

namespace gwsweep {

struct EvalPipelineOptions {
  int threads = 0;                  ///< <= 0: OpenMP's default (all cores, or OMP_NUM_THREADS)
  std::size_t block_grasps = 4096;  ///< grasps read per block (memory: two blocks and their rows)
};

/// What the pipeline evaluates with: the evaluation options and disturbances (one evaluator
/// per thread is made from them) and the table layout of the rows.
struct EvalPipelineModel {
  GraspEvalOptions eval;
  std::vector<Disturbance> disturbances;
  EvalTableLayout layout;
};

/// Writes the header and one row per grasp of `reader` to `out`, in file order. The layout must
/// have one Q_w label per disturbance and no contact columns. Input errors (InputError) come out
/// as they would from reading the file serially (the first bad line in file order); rows of the
/// blocks before it may already be in `out`, which the caller then discards or (a stream) leaves
/// incomplete. Returns the number of grasps.
std::uint64_t evaluate_grasps_csv(GraspCsvReader& reader, const EvalPipelineModel& model,
                                  PartialFile& out, const EvalPipelineOptions& options = {});

/// Makes row `index` of an in-memory table (grasps built from markers or trials) with the
/// thread's evaluator, which holds the model's disturbances.
using MakeEvalRow = std::function<void(std::size_t index, GraspEvaluator& evaluator, EvalRow& row)>;

/// Writes the header and rows 0..count-1 made by `make_row`, evaluated on all threads, to `out`
/// in index order. Returns count.
std::uint64_t evaluate_rows(std::size_t count, const MakeEvalRow& make_row,
                            const EvalPipelineModel& model, PartialFile& out,
                            const EvalPipelineOptions& options = {});

}  // namespace gwsweep
