#include "stats/summary_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "parquet/parquet_writer.hpp"
#include "table/row_batch.hpp"

namespace gwsweep {
namespace {

constexpr const char* kMethods = "percentile,bca";
// Which generators drew the resamples, so that files from another scheme can be told apart.
constexpr const char* kGenerator =
    "philox4x32-10 (mean), philox4x64-10 (median; exact rank tables up to 1024 values)";

SummaryCell optional_cell(const std::optional<double>& value) {
  if (value) return *value;
  return std::monostate{};
}

SummaryCell key_cell(const RowBatch& keys, std::size_t column, std::size_t row) {
  return std::visit(
      [row](const auto& values) -> SummaryCell {
        using T = typename std::decay_t<decltype(values)>::value_type;
        if constexpr (std::is_same_v<T, bool>) {
          return static_cast<bool>(values[row]);
        } else if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::string>) {
          return values[row];
        } else {
          return static_cast<std::int64_t>(values[row]);
        }
      },
      keys.columns.at(column));
}

// Five cells: estimate, percentile lower/upper, BCa lower/upper, then the BCa status.
void append_interval(std::vector<SummaryCell>& row, const std::optional<BootstrapInterval>& ci) {
  if (!ci) {
    for (int k = 0; k < 5; ++k) row.emplace_back(std::monostate{});
    row.emplace_back(std::string());
    return;
  }
  row.emplace_back(ci->estimate);
  row.emplace_back(ci->percentile.lower);
  row.emplace_back(ci->percentile.upper);
  row.emplace_back(ci->bca.lower);
  row.emplace_back(ci->bca.upper);
  row.emplace_back(std::string(bca_status_name(ci->bca_status)));
}

void add_interval_columns(TableSchema& columns, const std::string& name, const std::string& what) {
  columns.push_back(double_column(name, "", what));
  columns.push_back(
      double_column(name + "_pct_lo", "", "percentile interval, lower end, of the " + what));
  columns.push_back(
      double_column(name + "_pct_hi", "", "percentile interval, upper end, of the " + what));
  columns.push_back(double_column(name + "_bca_lo", "", "BCa interval, lower end, of the " + what));
  columns.push_back(double_column(name + "_bca_hi", "", "BCa interval, upper end, of the " + what));
  columns.push_back(string_column(name + "_bca_status",
                                  "how the BCa interval was obtained (ok, "
                                  "no_acceleration, percentile_fallback, degenerate)"));
}

// Text of a statistic on the terminal: 4 significant digits, `-` when undefined.
std::string short_number(const std::optional<double>& value) {
  if (!value) return "-";
  if (std::isinf(*value)) return *value > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", *value);
  return buffer;
}

std::string short_interval(const std::optional<BootstrapInterval>& ci, bool bca) {
  if (!ci) return "-";
  const ConfidenceInterval& i = bca ? ci->bca : ci->percentile;
  std::string text = "[";
  text += short_number(i.lower);
  text += ", ";
  text += short_number(i.upper);
  text += "]";
  return text;
}

// Aligned columns: text columns (left[c]) to the left, numbers to the right.
std::string aligned(const std::vector<std::string>& header,
                    const std::vector<std::vector<std::string>>& rows,
                    const std::vector<bool>& left) {
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) width[c] = header[c].size();
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::ostringstream out;
  auto line = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string pad(width[c] - cells[c].size(), ' ');
      if (c) text += "  ";
      if (!left[c]) text += pad;
      text += cells[c];
      if (left[c]) text += pad;
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out << text << '\n';
  };
  line(header);
  for (const auto& row : rows) line(row);
  return out.str();
}

std::string percent(double level) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g%%", level * 100.0);
  return buffer;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string csv_cell(const SummaryCell& cell) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return "";
        } else if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          return std::to_string(v);
        } else if constexpr (std::is_same_v<T, double>) {
          return format_double(v);
        } else {
          return csv_field(v);
        }
      },
      cell);
}

// Appends `cell` to a Parquet column of `type`; undefined cells become the type's zero.
void append_parquet(ColumnValues& column, PhysicalType type, const SummaryCell& cell) {
  switch (type) {
    case PhysicalType::boolean: {
      const bool* v = std::get_if<bool>(&cell);
      std::get<std::vector<bool>>(column).push_back(v ? *v : false);
      break;
    }
    case PhysicalType::int32: {
      const std::int64_t* v = std::get_if<std::int64_t>(&cell);
      std::get<std::vector<std::int32_t>>(column).push_back(v ? static_cast<std::int32_t>(*v) : 0);
      break;
    }
    case PhysicalType::int64: {
      const std::int64_t* v = std::get_if<std::int64_t>(&cell);
      std::get<std::vector<std::int64_t>>(column).push_back(v ? *v : 0);
      break;
    }
    case PhysicalType::float64: {
      const double* v = std::get_if<double>(&cell);
      std::get<std::vector<double>>(column).push_back(v ? *v : 0.0);
      break;
    }
    case PhysicalType::byte_array: {
      const std::string* v = std::get_if<std::string>(&cell);
      std::get<std::vector<std::string>>(column).push_back(v ? *v : std::string());
      break;
    }
  }
}

}  // namespace

SummaryOutputTable summary_output_table(const Summary& summary) {
  SummaryOutputTable table;
  table.columns = summary.key_columns;
  table.columns.push_back(int64_column("n", "", "rows in the group"));
  if (summary.has_force_closure) {
    table.columns.push_back(double_column("force_closure_fraction", "",
                                          "fraction of the group's rows in force closure"));
  }
  table.columns.push_back(string_column("metric", "the summarised column"));
  table.columns.push_back(
      int64_column("n_finite", "", "finite values (for Q_w: resisted samples)"));
  table.columns.push_back(
      double_column("finite_fraction", "", "n_finite / n (for Q_w: the resisted fraction)"));
  table.columns.push_back(
      bool_column("has_mean", "whether mean columns hold a value (n_finite >= 1)"));
  add_interval_columns(table.columns, "mean", "mean over finite values");
  table.columns.push_back(bool_column("has_sd", "whether sd holds a value (n_finite >= 2)"));
  table.columns.push_back(
      double_column("sd", "", "sample standard deviation (n - 1) over finite values"));
  add_interval_columns(table.columns, "median", "median over all values (may be inf)");

  for (std::size_t g = 0; g < summary.groups.size(); ++g) {
    const GroupSummary& group = summary.groups[g];
    for (const MetricSummary& metric : group.metrics) {
      std::vector<SummaryCell> row;
      for (std::size_t k = 0; k < summary.key_columns.size(); ++k)
        row.push_back(key_cell(summary.keys, k, g));
      row.emplace_back(static_cast<std::int64_t>(group.count));
      if (summary.has_force_closure) row.push_back(optional_cell(group.force_closure_fraction));
      row.emplace_back(metric.metric);
      const MetricDescription& d = metric.description;
      row.emplace_back(static_cast<std::int64_t>(d.finite));
      row.emplace_back(d.count ? double(d.finite) / double(d.count) : 0.0);
      row.emplace_back(d.mean.has_value());
      append_interval(row, metric.mean_ci);
      row.emplace_back(d.sd.has_value());
      row.push_back(optional_cell(d.sd));
      append_interval(row, metric.median_ci);
      table.rows.push_back(std::move(row));
    }
  }
  return table;
}

SummaryOutputTable comparison_output_table(const Summary& summary) {
  SummaryOutputTable table;
  table.columns = summary.comparison_key_columns;
  table.columns.push_back(string_column("metric", "the compared column"));
  table.columns.push_back(string_column("compare", "the column whose values A and B are compared"));
  table.columns.push_back(string_column("a", "value A of the compare column"));
  table.columns.push_back(string_column("b", "value B of the compare column"));
  table.columns.push_back(int64_column("n_a", "", "rows with the compare column = A"));
  table.columns.push_back(int64_column("n_finite_a", "", "finite values among them"));
  table.columns.push_back(int64_column("n_b", "", "rows with the compare column = B"));
  table.columns.push_back(int64_column("n_finite_b", "", "finite values among them"));
  table.columns.push_back(bool_column(
      "has_difference", "whether the mean columns hold values (n_finite_a, n_finite_b >= 1)"));
  table.columns.push_back(double_column("mean_a", "", "mean over finite values, A"));
  table.columns.push_back(double_column("mean_b", "", "mean over finite values, B"));
  add_interval_columns(table.columns, "difference", "difference of means, B - A");
  if (!summary.compare) return table;
  for (const ComparisonRow& c : summary.comparisons) {
    std::vector<SummaryCell> row;
    for (std::size_t k = 0; k < summary.comparison_key_columns.size(); ++k)
      row.push_back(key_cell(summary.comparison_keys, k, c.group));
    row.emplace_back(c.metric);
    row.emplace_back(summary.compare->column);
    row.emplace_back(summary.compare->a);
    row.emplace_back(summary.compare->b);
    row.emplace_back(static_cast<std::int64_t>(c.a.count));
    row.emplace_back(static_cast<std::int64_t>(c.a.finite));
    row.emplace_back(static_cast<std::int64_t>(c.b.count));
    row.emplace_back(static_cast<std::int64_t>(c.b.finite));
    row.emplace_back(c.difference.has_value());
    row.push_back(optional_cell(c.a.mean));
    row.push_back(optional_cell(c.b.mean));
    append_interval(row, c.difference_ci);
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::vector<KeyValue> summary_provenance(const Summary& summary, const std::string& source) {
  const BootstrapOptions& b = summary.bootstrap;
  std::vector<KeyValue> records = {
      {"gwsweep.summarize.source", source},
      {"gwsweep.summarize.resamples", std::to_string(b.resamples)},
      {"gwsweep.summarize.seed", std::to_string(b.seed)},
      {"gwsweep.summarize.ci_level", format_double(b.level)},
      {"gwsweep.summarize.methods", kMethods},
      {"gwsweep.summarize.generator", kGenerator},
      {"gwsweep.summarize.conventions",
       "means, sd and their intervals over finite values; medians over all values; Q_w = inf is "
       "counted in n - n_finite, never averaged"},
  };
  if (summary.compare) {
    records.push_back(
        {"gwsweep.summarize.compare",
         summary.compare->column + "=" + summary.compare->a + "," + summary.compare->b});
  }
  return records;
}

std::string format_summary_text(const Summary& summary, const std::string& source) {
  const BootstrapOptions& b = summary.bootstrap;
  const std::string level = percent(b.level);
  std::size_t total = 0;
  for (const GroupSummary& g : summary.groups) total += g.count;
  std::ostringstream out;
  out << source << ": " << total << " rows, " << summary.groups.size() << " group"
      << (summary.groups.size() == 1 ? "" : "s") << "; bootstrap " << b.resamples
      << " resamples, seed " << b.seed << ", " << level << " intervals (percentile and BCa)\n";
  out << "means and sd over finite values (n_fin); medians over all values; '-' = undefined\n\n";

  std::vector<std::string> header;
  for (const ColumnSpec& c : summary.key_columns) header.push_back(c.name);
  const std::size_t keys = header.size();
  header.push_back("n");
  if (summary.has_force_closure) header.push_back("fc");
  header.insert(header.end(), {"metric", "n_fin", "resisted", "mean", "mean " + level + " pct",
                               "mean " + level + " BCa", "sd", "median", "median " + level + " pct",
                               "median " + level + " BCa"});
  std::vector<std::vector<std::string>> rows;
  for (std::size_t g = 0; g < summary.groups.size(); ++g) {
    const GroupSummary& group = summary.groups[g];
    for (const MetricSummary& m : group.metrics) {
      std::vector<std::string> row;
      for (std::size_t k = 0; k < keys; ++k) row.push_back(format_cell(summary.keys, k, g));
      row.push_back(std::to_string(group.count));
      if (summary.has_force_closure) row.push_back(short_number(group.force_closure_fraction));
      row.push_back(m.metric);
      row.push_back(std::to_string(m.description.finite));
      row.push_back(short_number(m.resisted_fraction));
      row.push_back(short_number(m.description.mean));
      row.push_back(short_interval(m.mean_ci, false));
      row.push_back(short_interval(m.mean_ci, true));
      row.push_back(short_number(m.description.sd));
      row.push_back(short_number(m.description.median));
      row.push_back(short_interval(m.median_ci, false));
      row.push_back(short_interval(m.median_ci, true));
      rows.push_back(std::move(row));
    }
  }
  // Key columns and the metric name are text; the metric column sits after n (and fc).
  std::vector<bool> left(header.size(), false);
  for (std::size_t k = 0; k < keys; ++k) left[k] = true;
  left[keys + (summary.has_force_closure ? 2 : 1)] = true;
  out << aligned(header, rows, left);

  if (summary.compare) {
    const CompareSpec& c = *summary.compare;
    out << "\ndifference of means " << c.column << "=" << c.b << " minus " << c.column << "=" << c.a
        << " (finite values; A and B resampled independently)\n\n";
    std::vector<std::string> h;
    for (const ColumnSpec& col : summary.comparison_key_columns) h.push_back(col.name);
    const std::size_t ckeys = h.size();
    h.insert(h.end(), {"metric", "n_fin_a", "n_fin_b", "mean_a", "mean_b", "diff",
                       "diff " + level + " pct", "diff " + level + " BCa"});
    std::vector<std::vector<std::string>> crows;
    for (const ComparisonRow& r : summary.comparisons) {
      std::vector<std::string> row;
      for (std::size_t k = 0; k < ckeys; ++k)
        row.push_back(format_cell(summary.comparison_keys, k, r.group));
      row.push_back(r.metric);
      row.push_back(std::to_string(r.a.finite));
      row.push_back(std::to_string(r.b.finite));
      row.push_back(short_number(r.a.mean));
      row.push_back(short_number(r.b.mean));
      row.push_back(short_number(r.difference));
      row.push_back(short_interval(r.difference_ci, false));
      row.push_back(short_interval(r.difference_ci, true));
      crows.push_back(std::move(row));
    }
    std::vector<bool> cleft(h.size(), false);
    for (std::size_t k = 0; k <= ckeys; ++k) cleft[k] = true;
    out << aligned(h, crows, cleft);
  }
  return out.str();
}

std::string format_summary_csv(const SummaryOutputTable& table,
                               const std::vector<KeyValue>& provenance) {
  std::ostringstream out;
  for (const KeyValue& kv : provenance) {
    std::string value = kv.value;
    std::replace(value.begin(), value.end(), '\n', ' ');
    out << "# " << kv.key << ": " << value << '\n';
  }
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    out << (c ? "," : "") << csv_field(table.columns[c].name);
  out << '\n';
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << csv_cell(row[c]);
    out << '\n';
  }
  return out.str();
}

void write_summary_parquet(const OutputTarget& target, const SummaryOutputTable& table,
                           const std::vector<KeyValue>& provenance) {
  ParquetWriter writer;
  writer.open(target, table.columns, ParquetWriterOptions{}, provenance);
  RowBatch batch = RowBatch::for_schema(table.columns);
  for (const auto& row : table.rows)
    for (std::size_t c = 0; c < row.size(); ++c)
      append_parquet(batch.columns[c], table.columns[c].type, row[c]);
  writer.append(batch);
  writer.close();
}

std::string comparison_output_path(const std::string& path) {
  std::filesystem::path p(path);
  const std::string extension = p.extension().string();
  p.replace_extension();
  return p.string() + ".compare" + extension;
}

}  // namespace gwsweep
