#include "engine/formats/toml_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/formats/input_error.hpp"
#include "engine/formats/input_file.hpp"
#include "engine/formats/toml_text_check.hpp"

namespace gwsweep {

namespace {

const char* type_name(toml::node_type type) {
  switch (type) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

std::string got(const toml::node& node) { return std::string(", got ") + type_name(node.type()); }

// The line at which toml++'s own checks stop on `text`: the first line whose prefix (lines 1 to
// k) already makes a check fail. toml++ reads front to back and stops there, so the prefixes
// that fail are exactly those that reach that line: a binary search finds it in a few parses.
long line_where_check_fails(const std::string& text, const std::filesystem::path& source) {
  std::vector<std::size_t> line_ends;  // byte offset after each line's '\n'
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_ends.push_back(i + 1);
  line_ends.push_back(text.size());
  const auto check_fails = [&](std::size_t lines) {
    try {
      static_cast<void>(toml::parse(std::string_view(text).substr(0, line_ends[lines - 1]),
                                    std::string_view(source.native())));
    } catch (const TomlParserCheckFailed&) {
      return true;
    } catch (const toml::parse_error&) {
    }
    return false;
  };
  std::size_t lo = 1, hi = line_ends.size();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (check_fails(mid))
      hi = mid;
    else
      lo = mid + 1;
  }
  return static_cast<long>(lo);
}

}  // namespace

toml::table parse_toml_text(const std::string& text, const std::filesystem::path& source) {
  check_toml_text(text, source);
  try {
    return toml::parse(std::string_view(text), std::string_view(source.native()));
  } catch (const toml::parse_error& e) {
    throw InputError(source.string(), static_cast<int>(e.source().begin.line),
                     "invalid TOML: " + std::string(e.description()));
  } catch (const TomlParserCheckFailed&) {
    // toml++ 3.3.0 meets malformed input it does not report by itself (`[=`, `x = [},]`).
    throw InputError(source.string(), static_cast<int>(line_where_check_fails(text, source)),
                     "invalid TOML: malformed key, table header, array or inline table (a "
                     "misplaced '=', ',', ']' or '}'?)");
  }
}

std::string join_key(std::string_view parent, std::string_view key) {
  if (parent.empty()) return std::string(key);
  std::string out(parent);
  out += '.';
  out += key;
  return out;
}

void TomlFields::fail(const toml::node& node, std::string_view path,
                      std::string_view problem) const {
  fail_at_line(static_cast<long>(node.source().begin.line), path, problem);
}

void TomlFields::fail_at_line(long line, std::string_view path, std::string_view problem) const {
  throw InputError(file_.string(), static_cast<int>(line), std::string(path), std::string(problem));
}

std::vector<std::pair<const toml::key*, const toml::node*>> TomlFields::in_file_order(
    const toml::table& table) {
  std::vector<std::pair<const toml::key*, const toml::node*>> entries;
  for (auto it = table.begin(); it != table.end(); ++it)
    entries.emplace_back(&it->first, &it->second);
  std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    const auto& pa = a.first->source().begin;
    const auto& pb = b.first->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  return entries;
}

void TomlFields::reject_unknown_keys(const toml::table& table, std::string_view path,
                                     std::initializer_list<std::string_view> allowed) const {
  reject_unknown_keys(table, path,
                      std::span<const std::string_view>(allowed.begin(), allowed.size()));
}

void TomlFields::reject_unknown_keys(const toml::table& table, std::string_view path,
                                     std::span<const std::string_view> allowed) const {
  for (const auto& [key, node] : in_file_order(table)) {
    if (std::find(allowed.begin(), allowed.end(), key->str()) != allowed.end()) continue;
    std::string expected;
    for (std::string_view a : allowed) expected += (expected.empty() ? "" : ", ") + std::string(a);
    fail_at_line(static_cast<long>(key->source().begin.line), join_key(path, key->str()),
                 "unknown key (expected one of: " + expected + ")");
  }
}

const toml::node& TomlFields::required(const toml::table& table, std::string_view parent,
                                       std::string_view key) const {
  if (const toml::node* node = table.get(key)) return *node;
  fail(table, join_key(parent, key), "missing required key");
}

const toml::table& TomlFields::as_table(const toml::node& node, std::string_view path) const {
  if (const toml::table* t = node.as_table()) return *t;
  fail(node, path, "must be a table" + got(node));
}

const toml::array& TomlFields::as_array(const toml::node& node, std::string_view path) const {
  if (const toml::array* a = node.as_array()) return *a;
  fail(node, path, "must be an array" + got(node));
}

std::string TomlFields::as_string(const toml::node& node, std::string_view path) const {
  if (const auto* s = node.as_string()) return s->get();
  fail(node, path, "must be a string" + got(node));
}

std::filesystem::path TomlFields::as_readable_file(const toml::node& node,
                                                  std::string_view path) const {
  const std::string name = as_string(node, path);
  if (name.empty()) fail(node, path, "must not be empty");
  const std::filesystem::path named = file_.parent_path() / name;
  if (const std::string reason = unreadable_file_reason(named); !reason.empty())
    fail(node, path, reason + ": " + named.string());
  return named;
}

bool TomlFields::as_bool(const toml::node& node, std::string_view path) const {
  if (const auto* b = node.as_boolean()) return b->get();
  fail(node, path, "must be true or false" + got(node));
}

double TomlFields::as_finite(const toml::node& node, std::string_view path) const {
  double value = 0.0;
  if (const auto* f = node.as_floating_point())
    value = f->get();
  else if (const auto* i = node.as_integer())
    value = static_cast<double>(i->get());
  else
    fail(node, path, "must be a number" + got(node));
  if (!std::isfinite(value)) fail(node, path, "must be finite (not nan or inf)");
  return value;
}

double TomlFields::as_positive(const toml::node& node, std::string_view path) const {
  const double value = as_finite(node, path);
  if (!(value > 0.0)) fail(node, path, "must be > 0, got " + format_number(value));
  return value;
}

double TomlFields::as_non_negative(const toml::node& node, std::string_view path) const {
  const double value = as_finite(node, path);
  if (value < 0.0) fail(node, path, "must be >= 0, got " + format_number(value));
  return value;
}

double TomlFields::as_in_range(const toml::node& node, std::string_view path, double lo,
                               double hi) const {
  const double value = as_finite(node, path);
  if (const std::string problem = input_limits::range_problem(value, lo, hi); !problem.empty())
    fail(node, path, problem);
  return value;
}

Vec3 TomlFields::as_vec3(const toml::node& node, std::string_view path, double max_abs) const {
  const toml::array* a = node.as_array();
  if (!a || a->size() != 3)
    fail(node, path,
         a ? "must be an array of 3 numbers, got " + std::to_string(a->size()) + " element(s)"
           : "must be an array of 3 numbers" + got(node));
  Vec3 v;
  for (int k = 0; k < 3; ++k)
    v[k] =
        as_in_range((*a)[k], std::string(path) + "[" + std::to_string(k) + "]", -max_abs, max_abs);
  return v;
}

}  // namespace gwsweep
