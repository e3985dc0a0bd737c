#include "engine/formats/eval_table.hpp"

#include "engine/evaluation/disturbance_sets.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string_view>

namespace gwsweep {
namespace {

// The metric columns before the Q_w block, in output order (after the id and factor columns).
constexpr std::array<std::string_view, 4> kMetricColumns = {"force_closure", "q_eps",
                                                            "q_eps_signed", "n_facets"};
constexpr std::string_view kQwColumnPrefix = "q_w_";
constexpr std::array<std::string_view, 2> kLinfMetricColumns = {"force_closure", "q_eps_linf"};
constexpr std::string_view kLinfQwColumnPrefix = "q_w_linf_";
// The contact columns of one finger, <finger>_<suffix>, in output order; contact_values gives
// the numbers in the same order.
constexpr std::array<std::string_view, 7> kContactColumnSuffixes = {
    "x", "y", "z", "nx", "ny", "nz", "marker_distance"};
// Longest text to_chars gives for a double in its shortest form ("-2.2250738585072014e-308").
constexpr std::size_t kMaxDoubleChars = 32;

// Adding +0.0 turns -0 into 0 (and changes nothing else), so that a normal along an axis
// prints as 0 rather than -0.
std::array<double, kContactColumnSuffixes.size()> contact_values(const EvalContact& c) {
  return {c.point.x() + 0.0,         c.point.y() + 0.0,         c.point.z() + 0.0,
          c.inward_normal.x() + 0.0, c.inward_normal.y() + 0.0, c.inward_normal.z() + 0.0,
          c.marker_distance + 0.0};
}

// RFC 4180: a field with a separator, a quote or a line break is quoted, quotes doubled.
void append_csv_field(std::string& out, std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    out += text;
    return;
  }
  out += '"';
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

void append_metric(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";
  } else if (std::isinf(value)) {
    out += value > 0 ? "inf" : "-inf";
  } else {
    // Shortest form that reads back to the same double (to_chars without a precision), in the
    // C locale's digits whatever the process locale.
    std::array<char, kMaxDoubleChars> buffer;
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    out.append(buffer.data(), result.ptr);
  }
}

void append_integer(std::string& out, long long value) {
  std::array<char, 24> buffer;
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

}  // namespace

SetColumnNames set_column_names(const std::string& label, bool linf) {
  const std::string infix = linf ? "_linf_" : "_";
  return {"q_w_worst" + infix + label, "resisted_fraction" + infix + label,
          "tws_scale" + infix + label};
}

EvalTableLayout indexed_layout(std::size_t disturbance_count) {
  EvalTableLayout layout;
  for (std::size_t k = 0; k < disturbance_count; ++k)
    layout.disturbance_labels.push_back(std::to_string(k));
  return layout;
}

std::vector<std::string> eval_table_columns(const EvalTableLayout& layout) {
  std::vector<std::string> columns = {layout.id_column};
  columns.insert(columns.end(), layout.factor_names.begin(), layout.factor_names.end());
  if (layout.linf)
    columns.insert(columns.end(), kLinfMetricColumns.begin(), kLinfMetricColumns.end());
  else
    columns.insert(columns.end(), kMetricColumns.begin(), kMetricColumns.end());
  const std::string prefix(layout.linf ? kLinfQwColumnPrefix : kQwColumnPrefix);
  for (const std::string& label : layout.disturbance_labels) columns.push_back(prefix + label);
  if (layout.applied) columns.push_back(prefix + "applied");
  for (const std::string& label : layout.set_labels) {
    SetColumnNames names = set_column_names(label, layout.linf);
    columns.push_back(std::move(names.q_w_worst));
    columns.push_back(std::move(names.resisted_fraction));
    columns.push_back(std::move(names.tws_scale));
  }
  for (const std::string& finger : layout.fingers)
    for (std::string_view suffix : kContactColumnSuffixes)
      columns.push_back(finger + "_" + std::string(suffix));
  return columns;
}

std::vector<std::string> eval_table_columns(std::size_t disturbance_count) {
  return eval_table_columns(indexed_layout(disturbance_count));
}

std::optional<std::string> duplicate_eval_column(const EvalTableLayout& layout) {
  std::set<std::string> seen;
  for (const std::string& column : eval_table_columns(layout))
    if (!seen.insert(column).second) return column;
  return std::nullopt;
}

std::string format_metric(double value) {
  std::string text;
  append_metric(text, value);
  return text;
}

void check_eval_layout(const EvalTableLayout& layout) {
  if (const auto column = duplicate_eval_column(layout))
    throw std::invalid_argument("write_eval_table: column '" + *column + "' appears twice");
}

std::size_t q_w_count(const EvalTableLayout& layout) {
  std::size_t n = layout.disturbance_labels.size();
  for (std::size_t members : layout.set_members) n += members;
  return n;
}

void check_eval_row(const EvalRow& row, const EvalTableLayout& layout) {
  if (layout.set_members.size() != layout.set_labels.size())
    throw std::invalid_argument("write_eval_table: " + std::to_string(layout.set_labels.size()) +
                                " set labels but " + std::to_string(layout.set_members.size()) +
                                " member counts");
  if (row.q_w.size() != q_w_count(layout))
    throw std::invalid_argument("write_eval_table: grasp '" + row.grasp + "' has " +
                                std::to_string(row.q_w.size()) + " Q_w values, expected " +
                                std::to_string(q_w_count(layout)));
  if (row.factors.size() != layout.factor_names.size())
    throw std::invalid_argument("write_eval_table: grasp '" + row.grasp + "' has " +
                                std::to_string(row.factors.size()) + " factors, expected " +
                                std::to_string(layout.factor_names.size()));
  if (row.contacts.size() != layout.fingers.size())
    throw std::invalid_argument(
        "write_eval_table: grasp '" + row.grasp + "' has " + std::to_string(row.contacts.size()) +
        " contact column groups, expected " + std::to_string(layout.fingers.size()));
}

std::string eval_table_header(const EvalTableLayout& layout) {
  check_eval_layout(layout);
  std::string out;
  const std::vector<std::string> columns = eval_table_columns(layout);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) out += ',';
    append_csv_field(out, columns[i]);
  }
  out += '\n';
  return out;
}

void append_eval_row(std::string& out, const EvalRow& row, const EvalTableLayout& layout) {
  check_eval_row(row, layout);
  append_csv_field(out, row.grasp);
  for (const std::string& value : row.factors) {
    out += ',';
    append_csv_field(out, value);
  }
  out += row.quality.force_closure ? ",1," : ",0,";
  append_metric(out, row.quality.q_eps);
  if (!layout.linf) {
    out += ',';
    append_metric(out, row.quality.q_eps_signed);
    out += ',';
    append_integer(out, row.quality.n_facets);
  }
  const std::size_t labelled = layout.disturbance_labels.size();
  for (std::size_t k = 0; k < labelled; ++k) {
    out += ',';
    append_metric(out, row.q_w[k]);
  }
  if (layout.applied) {
    out += ',';
    append_metric(out, row.q_w_applied);
  }
  std::size_t first = labelled;
  for (std::size_t members : layout.set_members) {
    const SetMetrics m = set_metrics(std::span<const double>(row.q_w).subspan(first, members));
    first += members;
    for (double v : {m.q_w_worst, m.resisted_fraction, m.tws_scale}) {
      out += ',';
      append_metric(out, v);
    }
  }
  for (const EvalContact& contact : row.contacts)
    for (double v : contact_values(contact)) {
      out += ',';
      append_metric(out, v);
    }
  out += '\n';
}

void write_eval_table(std::ostream& out, std::span<const EvalRow> rows,
                      const EvalTableLayout& layout) {
  // Check everything first, so that a caller bug never leaves half a table behind.
  check_eval_layout(layout);
  for (const EvalRow& row : rows) check_eval_row(row, layout);
  std::string text = eval_table_header(layout);
  for (const EvalRow& row : rows) append_eval_row(text, row, layout);
  out << text;
}

void write_eval_table(std::ostream& out, std::span<const EvalRow> rows,
                      std::size_t disturbance_count) {
  write_eval_table(out, rows, indexed_layout(disturbance_count));
}

}  // namespace gwsweep
