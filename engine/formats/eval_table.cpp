#include "engine/formats/eval_table.hpp"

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
// The contact columns of one finger, <finger>_<suffix>, in output order; contact_values gives
// the numbers in the same order.
constexpr std::array<std::string_view, 7> kContactColumnSuffixes = {
    "x", "y", "z", "nx", "ny", "nz", "marker_distance"};
// 17 significant digits are enough for any double to read back exactly.
constexpr int kSignificantDigits = 17;

// Adding +0.0 turns -0 into 0 (and changes nothing else), so that a normal along an axis
// prints as 0 rather than -0.
std::array<double, kContactColumnSuffixes.size()> contact_values(const EvalContact& c) {
  return {c.point.x() + 0.0,         c.point.y() + 0.0,         c.point.z() + 0.0,
          c.inward_normal.x() + 0.0, c.inward_normal.y() + 0.0, c.inward_normal.z() + 0.0,
          c.marker_distance + 0.0};
}

// RFC 4180: a field with a separator, a quote or a line break is quoted, quotes doubled.
std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  quoted += '"';
  return quoted;
}

}  // namespace

EvalTableLayout indexed_layout(std::size_t disturbance_count) {
  EvalTableLayout layout;
  for (std::size_t k = 0; k < disturbance_count; ++k)
    layout.disturbance_labels.push_back(std::to_string(k));
  return layout;
}

std::vector<std::string> eval_table_columns(const EvalTableLayout& layout) {
  std::vector<std::string> columns = {layout.id_column};
  columns.insert(columns.end(), layout.factor_names.begin(), layout.factor_names.end());
  columns.insert(columns.end(), kMetricColumns.begin(), kMetricColumns.end());
  for (const std::string& label : layout.disturbance_labels)
    columns.push_back(std::string(kQwColumnPrefix) + label);
  if (layout.applied) columns.push_back(std::string(kQwColumnPrefix) + "applied");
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
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // to_chars in general format with a precision is specified as printf("%.*g"), without locale.
  std::array<char, 64> buffer;
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::general, kSignificantDigits);
  return std::string(buffer.data(), result.ptr);
}

void write_eval_table(std::ostream& out, std::span<const EvalRow> rows,
                      const EvalTableLayout& layout) {
  // Check everything first, so that a caller bug never leaves half a table behind.
  if (const auto column = duplicate_eval_column(layout))
    throw std::invalid_argument("write_eval_table: column '" + *column + "' appears twice");
  const std::size_t disturbance_count = layout.disturbance_labels.size();
  for (const EvalRow& row : rows) {
    if (row.q_w.size() != disturbance_count)
      throw std::invalid_argument("write_eval_table: grasp '" + row.grasp + "' has " +
                                  std::to_string(row.q_w.size()) + " Q_w values, expected " +
                                  std::to_string(disturbance_count));
    if (row.factors.size() != layout.factor_names.size())
      throw std::invalid_argument("write_eval_table: grasp '" + row.grasp + "' has " +
                                  std::to_string(row.factors.size()) + " factors, expected " +
                                  std::to_string(layout.factor_names.size()));
    if (row.contacts.size() != layout.fingers.size())
      throw std::invalid_argument(
          "write_eval_table: grasp '" + row.grasp + "' has " + std::to_string(row.contacts.size()) +
          " contact column groups, expected " + std::to_string(layout.fingers.size()));
  }

  const std::vector<std::string> columns = eval_table_columns(layout);
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << csv_field(columns[i]);
  out << '\n';

  for (const EvalRow& row : rows) {
    out << csv_field(row.grasp);
    for (const std::string& value : row.factors) out << ',' << csv_field(value);
    out << ',' << (row.quality.force_closure ? 1 : 0) << ',' << format_metric(row.quality.q_eps)
        << ',' << format_metric(row.quality.q_eps_signed) << ','
        << std::to_string(row.quality.n_facets);
    for (double q : row.q_w) out << ',' << format_metric(q);
    if (layout.applied) out << ',' << format_metric(row.q_w_applied);
    for (const EvalContact& contact : row.contacts)
      for (double v : contact_values(contact)) out << ',' << format_metric(v);
    out << '\n';
  }
}

void write_eval_table(std::ostream& out, std::span<const EvalRow> rows,
                      std::size_t disturbance_count) {
  write_eval_table(out, rows, indexed_layout(disturbance_count));
}

}  // namespace gwsweep
