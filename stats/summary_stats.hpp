#pragma once
// The statistics of `gwsweep summarize`, as pure functions of a result table (a schema and its
// rows): groups by the values of some columns, and per group the row count, the force-closure
// fraction, and per metric the mean, sd and median with bootstrap intervals, plus optional
// differences of means between two values of one column.
//
// Conventions (docs/semantics.md section 8): infinite values (Q_w = +inf: the disturbance is not resisted)
// are counted, never averaged. The mean, the sd and the mean's intervals are over the finite
// values; the median and its intervals are over all values (the median may be +inf). For q_w_*
// metrics the resisted fraction (finite / all) is reported. A statistic that is undefined (the
// mean of zero finite values, the sd of fewer than two) is std::nullopt, never NaN.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "stats/bootstrap.hpp"
#include "table/table_schema.hpp"
#include "table/row_batch.hpp"

namespace gwsweep {

/// A request that does not fit the table: an unknown column, a column of the wrong type, a
/// comparison value that is not present. The message names the option and lists what exists.
class SummaryRequestError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// `--compare COLUMN=A,B`: mean(B) - mean(A) between the rows where COLUMN is A and where it is B.
struct CompareSpec {
  std::string column;
  std::string a;  ///< as typed; numbers match numerically ("0.50" matches 0.5)
  std::string b;
};

/// Parses "COLUMN=A,B". Throws SummaryRequestError for anything else (no '=', not exactly two
/// values, an empty part, A equal to B).
CompareSpec parse_compare_spec(const std::string& text);

struct SummaryRequest {
  std::vector<std::string> by;       ///< group columns, in order; empty: one group of all rows
  std::vector<std::string> metrics;  ///< numeric columns; empty: default_metrics(schema)
  std::optional<CompareSpec> compare;
  BootstrapOptions bootstrap;
};

/// The statistics of one column's values in one group.
struct MetricDescription {
  std::size_t count = 0;         ///< all values
  std::size_t finite = 0;        ///< finite values (resisted, for Q_w)
  std::optional<double> mean;    ///< over finite values; nullopt when finite == 0
  std::optional<double> sd;      ///< sample sd (n - 1) over finite values; nullopt when finite < 2
  std::optional<double> median;  ///< over all values (may be +inf); nullopt when count == 0
};

/// Count, finite count, mean, sd and median of `values` (no NaN expected; a NaN is treated as
/// not finite and is excluded from everything but the count).
MetricDescription describe_values(std::span<const double> values);

/// The finite values of `values`, in order.
std::vector<double> finite_values(std::span<const double> values);

/// True for the metrics whose resisted fraction is reported: names starting with "q_w_".
bool is_q_w_metric(const std::string& name);

struct MetricSummary {
  std::string metric;
  MetricDescription description;
  std::optional<BootstrapInterval> mean_ci;    ///< nullopt when there is no finite value
  std::optional<BootstrapInterval> median_ci;  ///< nullopt only for an empty group
  /// finite / count for q_w_* metrics; nullopt for the others.
  std::optional<double> resisted_fraction;
};

struct GroupSummary {
  std::size_t count = 0;                         ///< rows in the group
  std::optional<double> force_closure_fraction;  ///< when the table has a force_closure column
  std::vector<MetricSummary> metrics;            ///< in request order
};

struct ComparisonRow {
  std::size_t group = 0;  ///< row of Summary::comparison_keys
  std::string metric;
  MetricDescription a;  ///< the metric where COLUMN == A (within the group)
  MetricDescription b;
  std::optional<double> difference;  ///< mean(b) - mean(a); needs finite values in both
  std::optional<BootstrapInterval> difference_ci;
};

struct Summary {
  /// The group columns (specs as in the file) and their values: keys.columns[c][g] is group g's
  /// value of column c. With --compare, the compare column is appended to the group columns
  /// (unless already there), so each compared value has its own summary rows.
  TableSchema key_columns;
  RowBatch keys;
  std::vector<GroupSummary> groups;  ///< in the order of the sorted keys
  std::vector<std::string> metrics;
  bool has_force_closure = false;

  std::optional<CompareSpec> compare;
  TableSchema comparison_key_columns;  ///< the --by columns
  RowBatch comparison_keys;            ///< one row per --by group
  std::vector<ComparisonRow> comparisons;
  BootstrapOptions bootstrap;
};

/// The float64 columns whose names start with "q_", in file order (the Q metrics of a study).
std::vector<std::string> default_metrics(const TableSchema& schema);

/// Computes the whole summary of `rows` (laid out as `schema`). Groups are sorted by their key
/// values (numbers numerically, strings bytewise, false before true). Bootstrap streams are named
/// by the group's columns and values, the metric and the role (mean, median; difference with the
/// compare value for A and B), never by position, so every interval is reproducible on its own
/// and a group gets the same intervals in a file filtered to it or with other groups or metrics.
/// Throws SummaryRequestError for an unknown or non-numeric metric, an unknown group column, a
/// bad comparison (unknown column, A or B absent from the file or from one --by group), and
/// std::invalid_argument from the bootstrap for bad options.
Summary summarize_table(const TableSchema& schema, const RowBatch& rows,
                        const SummaryRequest& request);

/// A value of column `column` of `batch` as text: integers in decimal, doubles in the shortest
/// form that reads back the same ("inf" for +inf), booleans as true/false, strings as they are.
std::string format_cell(const RowBatch& batch, std::size_t column, std::size_t row);

/// The shortest decimal text that reads back as `value`; "inf" / "-inf" for infinities.
std::string format_double(double value);

}  // namespace gwsweep
