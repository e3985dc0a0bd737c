#include "stats/summary_stats.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <numeric>
#include <system_error>
#include <type_traits>
#include <unordered_map>

namespace gwsweep {
namespace {

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text.empty() ? "(none)" : text;
}

bool is_numeric(PhysicalType type) {
  return type == PhysicalType::float64 || type == PhysicalType::int32 ||
         type == PhysicalType::int64;
}

std::vector<std::string> column_names(const TableSchema& schema, bool numeric_only) {
  std::vector<std::string> names;
  for (const ColumnSpec& c : schema)
    if (!numeric_only || is_numeric(c.type)) names.push_back(c.name);
  return names;
}

// Column name -> index, with the error that lists what exists.
class ColumnIndex {
 public:
  explicit ColumnIndex(const TableSchema& schema) : schema_(schema) {
    for (std::size_t i = 0; i < schema.size(); ++i) index_[schema[i].name] = i;
  }
  std::size_t find(const std::string& name, const std::string& option) const {
    const auto it = index_.find(name);
    if (it == index_.end()) {
      throw SummaryRequestError(option + ": no column '" + name +
                                "' in the file; columns: " + join(column_names(schema_, false)));
    }
    return it->second;
  }
  bool contains(const std::string& name) const { return index_.count(name) > 0; }

 private:
  const TableSchema& schema_;
  std::unordered_map<std::string, std::size_t> index_;
};

// Dense codes of a column's values in sorted order (equal values share a code), and the first row
// (in sorted order) of each code, which stands for the value.
struct ColumnCodes {
  std::vector<std::uint32_t> codes;
  std::vector<std::size_t> representative;
};

ColumnCodes code_column(const ColumnValues& column) {
  return std::visit(
      [](const auto& values) {
        ColumnCodes result;
        std::vector<std::size_t> order(values.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        auto less = [&](std::size_t a, std::size_t b) {
          return static_cast<bool>(values[a] < values[b]);
        };
        std::stable_sort(order.begin(), order.end(), less);
        result.codes.resize(values.size());
        std::uint32_t code = 0;
        for (std::size_t k = 0; k < order.size(); ++k) {
          if (k == 0 || less(order[k - 1], order[k])) {
            if (k > 0) ++code;
            result.representative.push_back(order[k]);
          }
          result.codes[order[k]] = code;
        }
        return result;
      },
      column);
}

// Appends row `row` of `from` to `to` (same alternative).
void append_cell(ColumnValues& to, const ColumnValues& from, std::size_t row) {
  std::visit(
      [&](auto& target) {
        using Vector = std::decay_t<decltype(target)>;
        target.push_back(std::get<Vector>(from)[row]);
      },
      to);
}

std::vector<double> as_doubles(const ColumnValues& column) {
  return std::visit(
      [](const auto& values) {
        using T = typename std::decay_t<decltype(values)>::value_type;
        std::vector<double> out;
        if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::int32_t> ||
                      std::is_same_v<T, std::int64_t>) {
          out.reserve(values.size());
          for (const auto v : values) out.push_back(static_cast<double>(v));
        }
        return out;
      },
      column);
}

// Rows per group, keyed by the codes of the group columns (std::map: sorted keys).
using GroupRows = std::map<std::vector<std::uint32_t>, std::vector<std::size_t>>;

GroupRows group_rows(const std::vector<const ColumnCodes*>& columns, std::size_t num_rows) {
  GroupRows groups;
  std::vector<std::uint32_t> key(columns.size());
  for (std::size_t r = 0; r < num_rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) key[c] = columns[c]->codes[r];
    groups[key].push_back(r);
  }
  return groups;
}

std::vector<double> gather(const std::vector<double>& column,
                           const std::vector<std::size_t>& rows) {
  std::vector<double> out;
  out.reserve(rows.size());
  for (std::size_t r : rows) out.push_back(column[r]);
  return out;
}

// A strict number: the whole text, as from_chars reads it.
bool parse_number(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

// Whether row `row` of `column` (of `type`) equals the typed text `text`.
bool cell_matches(const ColumnValues& column, PhysicalType type, std::size_t row,
                  const std::string& text) {
  switch (type) {
    case PhysicalType::boolean: {
      const bool v = std::get<std::vector<bool>>(column)[row];
      return (v && (text == "true" || text == "1")) || (!v && (text == "false" || text == "0"));
    }
    case PhysicalType::byte_array:
      return std::get<std::vector<std::string>>(column)[row] == text;
    default: {
      double number = 0.0;
      if (!parse_number(text, number)) return false;
      const double value = std::visit(
          [row](const auto& values) -> double {
            using T = typename std::decay_t<decltype(values)>::value_type;
            if constexpr (std::is_arithmetic_v<T>) return static_cast<double>(values[row]);
            return 0.0;
          },
          column);
      return value == number;
    }
  }
}

// The code of the compare column whose value matches `text`, or a SummaryRequestError listing the
// values there are.
std::uint32_t matching_code(const RowBatch& rows, const ColumnSpec& spec, std::size_t column,
                            const ColumnCodes& codes, const std::string& text) {
  std::vector<std::string> present;
  for (std::uint32_t code = 0; code < codes.representative.size(); ++code) {
    const std::size_t row = codes.representative[code];
    if (cell_matches(rows.columns[column], spec.type, row, text)) return code;
    present.push_back(format_cell(rows, column, row));
  }
  if (present.size() > 20) {
    present.resize(20);
    present.push_back("...");
  }
  throw SummaryRequestError("--compare: no row has " + spec.name + " = " + text +
                            "; values: " + join(present));
}

// Label of a --by group for messages: "mu=0.5, marker_sigma=1".
std::string group_label(const RowBatch& rows, const TableSchema& schema,
                        const std::vector<std::size_t>& columns, std::size_t row) {
  std::string label;
  for (std::size_t c : columns)
    label += (label.empty() ? "" : ", ") + schema[c].name + "=" + format_cell(rows, c, row);
  return label.empty() ? "(all rows)" : label;
}

// The bootstrap stream of a resampled quantity, named by what it is rather than where it stands:
// the group's columns and values ("mu=0.5"), the metric and the role ("mean", "median",
// "difference"). Each part is length-prefixed, so different parts never give the same text. A
// file filtered elsewhere (or with groups added or removed) gives a group the same resamples.
BootstrapStream stream_of(const RowBatch& rows, const TableSchema& schema,
                          const std::vector<std::size_t>& columns, std::size_t row,
                          const std::string& metric, std::string_view role,
                          const std::string* compare_part = nullptr) {
  std::string identity;
  auto add = [&](std::string_view part) {
    identity += std::to_string(part.size());
    identity += ':';
    identity += part;
  };
  for (std::size_t c : columns) add(schema[c].name + "=" + format_cell(rows, c, row));
  if (compare_part) add(*compare_part);
  add(metric);
  add(role);
  return bootstrap_stream(identity);
}

}  // namespace

CompareSpec parse_compare_spec(const std::string& text) {
  const std::string usage = "--compare: expected COLUMN=A,B (e.g. mu=0.5,0.3), not '" + text + "'";
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw SummaryRequestError(usage);
  const std::string values = text.substr(eq + 1);
  const std::size_t comma = values.find(',');
  if (comma == std::string::npos || values.find(',', comma + 1) != std::string::npos) {
    throw SummaryRequestError(usage);
  }
  CompareSpec spec{text.substr(0, eq), values.substr(0, comma), values.substr(comma + 1)};
  if (spec.a.empty() || spec.b.empty()) throw SummaryRequestError(usage);
  if (spec.a == spec.b)
    throw SummaryRequestError("--compare: A and B are the same value '" + spec.a + "'");
  return spec;
}

MetricDescription describe_values(std::span<const double> values) {
  MetricDescription d;
  d.count = values.size();
  const std::vector<double> finite = finite_values(values);
  d.finite = finite.size();
  if (!finite.empty()) d.mean = sample_mean(finite);
  if (finite.size() >= 2) {
    double squares = 0.0;
    for (double v : finite) squares += (v - *d.mean) * (v - *d.mean);
    d.sd = std::sqrt(squares / double(finite.size() - 1));
  }
  std::vector<double> comparable;
  for (double v : values)
    if (!std::isnan(v)) comparable.push_back(v);
  if (!comparable.empty()) d.median = sample_median(comparable);
  return d;
}

std::vector<double> finite_values(std::span<const double> values) {
  std::vector<double> finite;
  finite.reserve(values.size());
  for (double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  return finite;
}

bool is_q_w_metric(const std::string& name) { return name.rfind("q_w_", 0) == 0; }

std::vector<std::string> default_metrics(const TableSchema& schema) {
  std::vector<std::string> names;
  for (const ColumnSpec& c : schema)
    if (c.type == PhysicalType::float64 && c.name.rfind("q_", 0) == 0) names.push_back(c.name);
  return names;
}

Summary summarize_table(const TableSchema& schema, const RowBatch& rows,
                        const SummaryRequest& request) {
  const ColumnIndex index(schema);
  Summary summary;
  summary.bootstrap = request.bootstrap;
  summary.compare = request.compare;

  // Metrics: numeric columns, named or the default q_* ones.
  summary.metrics = request.metrics.empty() ? default_metrics(schema) : request.metrics;
  if (summary.metrics.empty()) {
    throw SummaryRequestError(
        "the file has no q_* columns: name the metrics with --metrics; "
        "numeric columns: " +
        join(column_names(schema, true)));
  }
  std::vector<std::vector<double>> metric_values;
  for (const std::string& name : summary.metrics) {
    const std::size_t c = index.find(name, "--metrics");
    if (!is_numeric(schema[c].type)) {
      throw SummaryRequestError("--metrics: column '" + name + "' is not numeric (" +
                                std::string(physical_type_name(schema[c].type)) +
                                "); numeric columns: " + join(column_names(schema, true)));
    }
    metric_values.push_back(as_doubles(rows.columns[c]));
  }

  // Group columns: --by, then the compare column.
  std::vector<std::size_t> by_columns;
  for (const std::string& name : request.by) {
    const std::size_t c = index.find(name, "--by");
    if (std::find(by_columns.begin(), by_columns.end(), c) != by_columns.end()) {
      throw SummaryRequestError("--by: column '" + name + "' is named twice");
    }
    by_columns.push_back(c);
  }
  std::vector<std::size_t> group_columns = by_columns;
  std::size_t compare_column = 0;
  if (request.compare) {
    compare_column = index.find(request.compare->column, "--compare");
    if (std::find(by_columns.begin(), by_columns.end(), compare_column) != by_columns.end()) {
      throw SummaryRequestError("--compare: column '" + request.compare->column +
                                "' is also a --by column");
    }
    group_columns.push_back(compare_column);
  }
  std::map<std::size_t, ColumnCodes> codes;
  for (std::size_t c : group_columns) codes[c] = code_column(rows.columns[c]);
  auto codes_of = [&](const std::vector<std::size_t>& columns) {
    std::vector<const ColumnCodes*> list;
    for (std::size_t c : columns) list.push_back(&codes.at(c));
    return list;
  };

  std::optional<std::size_t> force_closure;
  if (index.contains("force_closure")) {
    const std::size_t c = index.find("force_closure", "");
    if (schema[c].type == PhysicalType::boolean) force_closure = c;
  }
  summary.has_force_closure = force_closure.has_value();

  // Per group: count, force closure, and each metric with its intervals.
  for (std::size_t c : group_columns) summary.key_columns.push_back(schema[c]);
  summary.keys = RowBatch::for_schema(summary.key_columns);
  const GroupRows groups = group_rows(codes_of(group_columns), rows.num_rows());
  struct PendingInterval {
    std::size_t group;
    std::uint32_t metric;
    BootstrapStatistic statistic;
    BootstrapStream stream;
    std::vector<double> values;
  };
  std::vector<PendingInterval> pending;
  for (const auto& [key, members] : groups) {
    for (std::size_t k = 0; k < group_columns.size(); ++k)
      append_cell(summary.keys.columns[k], rows.columns[group_columns[k]], members.front());
    GroupSummary group;
    group.count = members.size();
    if (force_closure) {
      const auto& fc = std::get<std::vector<bool>>(rows.columns[*force_closure]);
      std::size_t closed = 0;
      for (std::size_t r : members) closed += fc[r] ? 1 : 0;
      group.force_closure_fraction = double(closed) / double(members.size());
    }
    const std::size_t first = members.front();
    for (std::uint32_t m = 0; m < summary.metrics.size(); ++m) {
      MetricSummary metric;
      metric.metric = summary.metrics[m];
      const std::vector<double> values = gather(metric_values[m], members);
      metric.description = describe_values(values);
      // The intervals are computed below, all at once (bootstrap_intervals).
      std::vector<double> finite = finite_values(values);
      if (!finite.empty()) {
        pending.push_back({summary.groups.size(), m, BootstrapStatistic::mean,
                           stream_of(rows, schema, group_columns, first, metric.metric, "mean"),
                           std::move(finite)});
      }
      pending.push_back({summary.groups.size(), m, BootstrapStatistic::median,
                         stream_of(rows, schema, group_columns, first, metric.metric, "median"),
                         values});
      if (is_q_w_metric(metric.metric)) {
        metric.resisted_fraction = double(metric.description.finite) / double(values.size());
      }
      group.metrics.push_back(std::move(metric));
    }
    summary.groups.push_back(std::move(group));
  }

  {
    std::vector<std::string> contexts;
    contexts.reserve(pending.size());
    std::vector<BootstrapJob> jobs;
    jobs.reserve(pending.size());
    for (const PendingInterval& p : pending) {
      contexts.push_back("metric '" + summary.metrics[p.metric] + "'");
      jobs.push_back({p.values, p.statistic, p.stream, contexts.back()});
    }
    std::vector<BootstrapInterval> intervals = bootstrap_intervals(jobs, request.bootstrap);
    for (std::size_t k = 0; k < pending.size(); ++k) {
      MetricSummary& metric = summary.groups[pending[k].group].metrics[pending[k].metric];
      (pending[k].statistic == BootstrapStatistic::mean ? metric.mean_ci : metric.median_ci) =
          std::move(intervals[k]);
    }
  }

  // Comparisons: within each --by group, the rows with COLUMN == A against those with == B.
  if (request.compare) {
    const ColumnSpec& spec = schema[compare_column];
    const ColumnCodes& compare_codes = codes.at(compare_column);
    const std::uint32_t code_a =
        matching_code(rows, spec, compare_column, compare_codes, request.compare->a);
    const std::uint32_t code_b =
        matching_code(rows, spec, compare_column, compare_codes, request.compare->b);
    if (code_a == code_b) {
      throw SummaryRequestError("--compare: " + request.compare->a + " and " + request.compare->b +
                                " are the same value of " + spec.name);
    }
    for (std::size_t c : by_columns) summary.comparison_key_columns.push_back(schema[c]);
    summary.comparison_keys = RowBatch::for_schema(summary.comparison_key_columns);
    const GroupRows by_groups = group_rows(codes_of(by_columns), rows.num_rows());
    std::uint32_t cg = 0;
    for (const auto& [key, members] : by_groups) {
      std::vector<std::size_t> rows_a, rows_b;
      for (std::size_t r : members) {
        if (compare_codes.codes[r] == code_a) rows_a.push_back(r);
        if (compare_codes.codes[r] == code_b) rows_b.push_back(r);
      }
      for (const auto* side : {&rows_a, &rows_b}) {
        if (side->empty()) {
          throw SummaryRequestError("--compare: no row has " + spec.name + " = " +
                                    (side == &rows_a ? request.compare->a : request.compare->b) +
                                    " in the group " +
                                    group_label(rows, schema, by_columns, members.front()));
        }
      }
      for (std::size_t k = 0; k < by_columns.size(); ++k)
        append_cell(summary.comparison_keys.columns[k], rows.columns[by_columns[k]],
                    members.front());
      for (std::uint32_t m = 0; m < summary.metrics.size(); ++m) {
        ComparisonRow row;
        row.group = cg;
        row.metric = summary.metrics[m];
        const std::vector<double> a = gather(metric_values[m], rows_a);
        const std::vector<double> b = gather(metric_values[m], rows_b);
        row.a = describe_values(a);
        row.b = describe_values(b);
        if (row.a.mean && row.b.mean) {
          row.difference = *row.b.mean - *row.a.mean;
          // A and B each named by their compare value as it reads in the file.
          const std::string part_a = spec.name + "=" + format_cell(rows, compare_column, rows_a[0]);
          const std::string part_b = spec.name + "=" + format_cell(rows, compare_column, rows_b[0]);
          row.difference_ci =
              bootstrap_mean_difference(finite_values(a), finite_values(b), request.bootstrap,
                                        stream_of(rows, schema, by_columns, members.front(),
                                                  row.metric, "difference", &part_a),
                                        stream_of(rows, schema, by_columns, members.front(),
                                                  row.metric, "difference", &part_b));
        }
        summary.comparisons.push_back(std::move(row));
      }
      ++cg;
    }
  }
  return summary;
}

std::string format_double(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (std::isnan(value)) return "nan";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string format_cell(const RowBatch& batch, std::size_t column, std::size_t row) {
  return std::visit(
      [&](const auto& values) -> std::string {
        using T = typename std::decay_t<decltype(values)>::value_type;
        if constexpr (std::is_same_v<T, bool>) {
          return values[row] ? "true" : "false";
        } else if constexpr (std::is_same_v<T, double>) {
          return format_double(values[row]);
        } else if constexpr (std::is_same_v<T, std::string>) {
          return values[row];
        } else {
          return std::to_string(values[row]);
        }
      },
      batch.columns.at(column));
}

}  // namespace gwsweep
