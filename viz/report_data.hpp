#pragma once
// The data model of `gwsweep report` (docs/report.md): everything the page shows about a study,
// computed from its result table with the stats module, so that every number on the page is one
// that `gwsweep summarize` or `gwsweep analyze` would print for the same file and options.
//
// "Sample what is drawn; the statistics use every row": every statistic here uses all rows; what
// reaches the page is O(groups x bins), never one entry per row, so a study of any size opens as
// fast as a small one.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stats/bootstrap.hpp"
#include "stats/summary_stats.hpp"
#include "stats/trial_analyses.hpp"
#include "table/row_batch.hpp"
#include "table/table_schema.hpp"
#include "viz/gws_scene.hpp"

namespace gwsweep::viz {

/// A result table as loaded (cli/results_file.hpp load_results gives these four).
struct ReportInput {
  std::string label;  ///< how the page names its source (a path, or shard paths joined by " + ")
  const TableSchema* schema = nullptr;
  const RowBatch* rows = nullptr;
  const std::vector<KeyValue>* metadata = nullptr;
};

struct ReportOptions {
  /// The intervals of the fractions and the sensitivity curves: summarize's defaults, so that
  /// `gwsweep summarize --by grid_mu` prints the page's numbers.
  BootstrapOptions bootstrap;
  std::size_t histogram_bins = 40;
  /// Called with a short line before each stage (the CLI prints it on a terminal); may be empty.
  std::function<void(std::string_view)> progress;
};

/// One row of the settings table: a label for people and the value as recorded in the file.
struct ReportSetting {
  std::string key;    ///< the metadata key ("gwsweep.seed") or a derived name ("rows")
  std::string label;  ///< "seed"
  std::string value;
};

/// A histogram of one metric over every row, with bins shared by all grid points.
/// Values that cannot sit on a numeric axis are counted beside the bins, never binned:
/// `infinite` (Q_w = +inf: not resisted) and, for Q_w, `zero` (Q_w = 0: resistance +inf).
struct ReportHistogram {
  std::string metric;               ///< the column ("q_eps", "q_w_D1")
  std::string scale;                ///< what is binned: "q_eps" or "resistance" (1 / Q_w)
  std::string unit;                 ///< of the binned value: "N" or "1/N"
  std::vector<double> edges;        ///< bins + 1 increasing edges (empty: no finite value)
  std::vector<std::size_t> counts;  ///< over all rows, per bin (the last bin is closed)
  std::vector<std::vector<std::size_t>> counts_by_group;  ///< [group][bin], groups as fractions
  std::size_t total = 0;
  std::size_t infinite = 0;
  std::size_t zero = 0;
  std::vector<std::size_t> infinite_by_group;
};

/// A sample chosen for a GWS picture.
struct ReportSample {
  std::string role;  ///< "nominal", "best", "worst"
  std::int64_t sample = 0;
  std::int64_t grid_point = 0;
  double q_eps = 0.0;
  std::string why;      ///< how it was chosen, for the page
  std::size_t row = 0;  ///< its row in the table
  /// Its GWS picture, rebuilt from the file (viz/result_row_scene.hpp) in the file's space, or
  /// in the paper's slice for a study evaluated in 6d space; none when it cannot be drawn.
  std::optional<GwsScene> scene;
  std::string not_drawn;  ///< why there is no picture (a file without provenance, a failed row)
};

struct ReportData {
  std::string source;
  std::size_t rows = 0;
  std::vector<ReportSetting> settings;
  std::string study_toml;  ///< the study's text (empty for a file not written by gwsweep run)
  std::vector<std::string> axes;     ///< the swept columns (grid_mu, grid_marker_sigma, ...)
  std::vector<std::string> metrics;  ///< q_eps and every q_w_* (summarize's default Q metrics)
  BootstrapOptions bootstrap;

  /// Per grid point (grouped by every swept axis; one group without a sweep): the summary of
  /// the force-closure and resisted indicators (columns "force_closure" and "resisted_<D>", 1
  /// or 0), whose mean intervals are the fractions' bootstrap CIs; each mean is set to
  /// summarize's fraction (ones / rows) exactly, which the summed mean can miss in the last bit.
  Summary fractions;
  /// Per grid point, summarize's statistics of every metric (`summarize --by <all axes>`).
  Summary by_grid_point;
  /// Per swept axis, `summarize --by <axis>` of every metric: the sensitivity curves.
  std::vector<Summary> by_axis;
  std::vector<ReportHistogram> histograms;
  /// `analyze` with the study's own [analysis] settings, when the study has one.
  std::optional<AnalysisReport> analyses;
  std::vector<ReportSample> samples;
};

/// Builds the report of a result table. Throws std::invalid_argument for a table that is not a
/// study's results (no q_eps column), SummaryRequestError / std::invalid_argument from the
/// statistics, InputError from a malformed [analysis] section in the recorded study text.
ReportData build_report_data(const ReportInput& input, const ReportOptions& options);

/// The model as JSON (docs/report.md#data): numbers in the shortest form that reads back to the
/// same double, +inf as the string "inf", undefined statistics as null; never NaN or Infinity.
std::string report_data_json(const ReportData& data);

}  // namespace gwsweep::viz
