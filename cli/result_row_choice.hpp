#pragma once
// Picking rows of a study's result table for `gwsweep plot gws --results`: by sample id
// (--sample N), or by trial id (--trial ID) with --replicate and --grid-point to settle which of
// the trial's rows. Every miss is one line that says what the file has instead.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "table/row_batch.hpp"
#include "table/table_schema.hpp"

namespace gwsweep::cli {

/// The row whose `sample` is `sample`. Throws std::runtime_error naming `source` and the range
/// of its sample ids when there is none.
std::size_t row_of_sample(const std::string& source, const TableSchema& schema,
                          const RowBatch& rows, std::int64_t sample);

struct TrialChoice {
  std::string trial;
  std::optional<std::int32_t> replicate;
  std::optional<std::int32_t> grid_point;
};

/// The one row of `choice.trial` with the given replicate and grid point. Throws
/// std::runtime_error naming `source` when the file is not a study of trials, has no such
/// trial (listing its first ids), no such replicate or grid point of it, or several rows match
/// (listing the grid points and replicates to choose from).
std::size_t row_of_trial(const std::string& source, const TableSchema& schema, const RowBatch& rows,
                         const TrialChoice& choice);

}  // namespace gwsweep::cli
