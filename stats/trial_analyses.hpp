#pragma once
// Runs a study's analyses (stats/analysis_spec.hpp) on its results table: every analysis at
// every grid point of the sweep, within every group, so that each conclusion comes with how it
// moves with mu, marker noise and the other swept parameters (docs/analyses.md).
//
// The unit of resampling is the trial: a compare pools, per level, every replicate of every
// trial that matches the level's filter, and its bootstrap and permutations move whole trials
// (stats/trial_analysis.hpp). A spread takes every matching row (each replicate's projected
// contact) as one observation of its trial's finger. All intervals and p-values of a report use
// the analysis seed, the same at every grid point (common random numbers: neighbouring grid
// points differ by the data, not by the draws).

#include <cstdint>
#include <string>
#include <vector>

#include "stats/analysis_spec.hpp"
#include "stats/trial_analysis.hpp"
#include "table/row_batch.hpp"
#include "table/table_schema.hpp"

namespace gwsweep {

/// One analysis at one grid point within one group.
struct AnalysisRow {
  std::size_t analysis = 0;        ///< index into AnalysisReport::names
  bool is_compare = false;         ///< a compare, else a spread
  std::size_t grid_index = 0;      ///< index into AnalysisReport::grid_points
  std::vector<std::string> group;  ///< the `by` columns' values
  // spread
  std::size_t trials = 0;        ///< distinct trials (spread: of the group; compare: a + b)
  std::size_t observations = 0;  ///< rows (replicates) that entered
  SpreadResult spread;
  // compare
  CompareResult compare;
};

struct AnalysisGridPoint {
  std::int64_t grid_point = 0;
  std::vector<double> values;  ///< one per AnalysisReport::grid_columns
};

struct AnalysisReport {
  AnalysisSpec spec;
  std::vector<std::string> names;         ///< spreads first, then compares (spec order)
  std::vector<std::string> grid_columns;  ///< "grid_mu", "grid_marker_sigma", ...
  std::vector<AnalysisGridPoint> grid_points;
  std::vector<std::string> fingers;  ///< those the spreads measured
  std::vector<AnalysisRow> rows;     ///< by analysis, then grid point, then group
};

/// Runs `spec` on a results table of a study of trials. Throws std::invalid_argument, one line
/// naming the analysis and the column, when the table has no `trial` or `grid_point` column, or
/// a metric, group or filter column is missing or of the wrong type, or a spread finds no
/// contact columns; std::invalid_argument from compare_levels when a metric value is NaN.
AnalysisReport run_analyses(const AnalysisSpec& spec, const TableSchema& schema,
                            const RowBatch& rows, int threads);

/// The report for a terminal: per analysis a table, and for a compare on a two-axis sweep, a
/// verdict matrix per group ('+' the CI of B - A is above 0, '-' below, '.' it contains 0,
/// ' ' undefined).
/// With `verdicts_only`, a compare prints only its title and verdict matrices (or, without a
/// two-axis sweep, its verdict column), and spreads are left out.
std::string format_analysis_text(const AnalysisReport& report, const std::string& source,
                                 bool verdicts_only = false);

/// The report as one CSV table (one row per AnalysisRow; columns that do not apply are empty).
std::string format_analysis_csv(const AnalysisReport& report, const std::string& source);

}  // namespace gwsweep
