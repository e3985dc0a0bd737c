#include "stats/analysis_spec.hpp"

#include <limits>
#include <set>

#include "engine/formats/input_error.hpp"
#include "engine/formats/toml_fields.hpp"

namespace gwsweep {
namespace {

constexpr std::size_t kMinResamples = 100;
constexpr std::size_t kMaxDraws = std::numeric_limits<std::uint32_t>::max();

std::size_t count_in_range(const TomlFields& f, const toml::node& node, const std::string& path,
                           std::size_t minimum) {
  const auto* i = node.as_integer();
  if (!i) f.fail(node, path, "must be an integer");
  if (i->get() < static_cast<std::int64_t>(minimum) ||
      static_cast<std::uint64_t>(i->get()) > kMaxDraws) {
    f.fail(node, path,
           "must be in [" + std::to_string(minimum) + ", " + std::to_string(kMaxDraws) + "]");
  }
  return static_cast<std::size_t>(i->get());
}

// A filter value: a string or integer, as the text it is compared with.
std::string value_text(const TomlFields& f, const toml::node& node, const std::string& path) {
  if (const auto* s = node.as_string()) return s->get();
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  f.fail(node, path, "must be a string or an integer");
}

std::vector<std::string> value_list(const TomlFields& f, const toml::node& node,
                                    const std::string& path) {
  std::vector<std::string> values;
  if (const auto* list = node.as_array()) {
    if (list->empty()) f.fail(node, path, "must list at least one value");
    for (std::size_t i = 0; i < list->size(); ++i)
      values.push_back(value_text(f, (*list)[i], path + "[" + std::to_string(i) + "]"));
  } else {
    values.push_back(value_text(f, node, path));
  }
  return values;
}

RowFilter read_filter(const TomlFields& f, const toml::node& node, const std::string& path) {
  const toml::table& t = f.as_table(node, path);
  RowFilter filter;
  for (const auto& [key, value] : TomlFields::in_file_order(t)) {
    const std::string key_path = join_key(path, key->str());
    RowFilter::Condition c;
    c.column = std::string(key->str());
    if (const auto* negated = value->as_table()) {
      f.reject_unknown_keys(*negated, key_path, {"not"});
      c.negate = true;
      c.values = value_list(f, f.required(*negated, key_path, "not"), join_key(key_path, "not"));
    } else {
      c.values = value_list(f, *value, key_path);
    }
    filter.conditions.push_back(std::move(c));
  }
  return filter;
}

std::vector<std::string> read_by(const TomlFields& f, const toml::table& t,
                                 const std::string& path) {
  std::vector<std::string> by;
  const toml::node* node = t.get("by");
  if (!node) return by;
  const std::string key = join_key(path, "by");
  const toml::array& list = f.as_array(*node, key);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string name = f.as_string(list[i], key + "[" + std::to_string(i) + "]");
    for (const std::string& other : by)
      if (other == name) f.fail(list[i], key, "lists " + quoted_for_message(name) + " twice");
    by.push_back(name);
  }
  return by;
}

TrialStatistic read_statistic(const TomlFields& f, const toml::node& node,
                              const std::string& path) {
  const std::string name = f.as_string(node, path);
  if (name == "mean") return TrialStatistic::mean;
  if (name == "median") return TrialStatistic::median;
  if (name == "mean_resistance") return TrialStatistic::mean_resistance;
  f.fail(node, path, "must be mean, median or mean_resistance, not " + quoted_for_message(name));
}

// Each analysis's name is required, non-empty and unique (it labels the output rows).
std::string read_name(const TomlFields& f, const toml::table& t, const std::string& path,
                      std::set<std::string>& names) {
  const toml::node& node = f.required(t, path, "name");
  const std::string name = f.as_string(node, join_key(path, "name"));
  if (name.empty()) f.fail(node, join_key(path, "name"), "must not be empty");
  if (!names.insert(name).second)
    f.fail(node, join_key(path, "name"), "another analysis is named " + quoted_for_message(name));
  return name;
}

void read_compare(const TomlFields& f, const toml::table& t, const std::string& path,
                  std::set<std::string>& names, AnalysisSpec& spec) {
  f.reject_unknown_keys(t, path,
                        {"name", "metric", "statistic", "by", "where", "factor", "a", "b"});
  CompareAnalysis c;
  c.name = read_name(f, t, path, names);
  c.metric = f.as_string(f.required(t, path, "metric"), join_key(path, "metric"));
  if (const toml::node* n = t.get("statistic"))
    c.statistic = read_statistic(f, *n, join_key(path, "statistic"));
  c.by = read_by(f, t, path);
  if (const toml::node* n = t.get("where")) c.where = read_filter(f, *n, join_key(path, "where"));
  const toml::node& a = f.required(t, path, "a");
  const toml::node& b = f.required(t, path, "b");
  if (const toml::node* factor = t.get("factor")) {
    // Levels as values of one factor.
    const std::string column = f.as_string(*factor, join_key(path, "factor"));
    c.a_label = value_text(f, a, join_key(path, "a"));
    c.b_label = value_text(f, b, join_key(path, "b"));
    c.a.conditions.push_back({column, {c.a_label}, false});
    c.b.conditions.push_back({column, {c.b_label}, false});
  } else {
    if (!a.is_table())
      f.fail(a, join_key(path, "a"),
             "without 'factor', a and b are filters: {column = value, ...}");
    if (!b.is_table())
      f.fail(b, join_key(path, "b"),
             "without 'factor', a and b are filters: {column = value, ...}");
    c.a = read_filter(f, a, join_key(path, "a"));
    c.b = read_filter(f, b, join_key(path, "b"));
    c.a_label = c.a.describe();
    c.b_label = c.b.describe();
  }
  spec.compares.push_back(std::move(c));
}

void read_spread(const TomlFields& f, const toml::table& t, const std::string& path,
                 std::set<std::string>& names, AnalysisSpec& spec) {
  f.reject_unknown_keys(t, path, {"name", "by", "where"});
  SpreadAnalysis s;
  s.name = read_name(f, t, path, names);
  s.by = read_by(f, t, path);
  if (const toml::node* n = t.get("where")) s.where = read_filter(f, *n, join_key(path, "where"));
  spec.spreads.push_back(std::move(s));
}

}  // namespace

std::string RowFilter::describe() const {
  std::string text;
  for (const Condition& c : conditions) {
    if (!text.empty()) text += ", ";
    text += c.column + (c.negate ? "!=" : "=");
    for (std::size_t i = 0; i < c.values.size(); ++i) text += (i ? "|" : "") + c.values[i];
  }
  return text.empty() ? std::string("all") : text;
}

AnalysisSpec parse_analysis_spec(const std::string& study_text,
                                 const std::filesystem::path& source) {
  const TomlFields f(source);
  const toml::table root = parse_toml_text(study_text, source);
  AnalysisSpec spec;
  const toml::node* node = root.get("analysis");
  if (!node) return spec;
  const toml::table& t = f.as_table(*node, "analysis");
  f.reject_unknown_keys(t, "analysis",
                        {"resamples", "permutations", "level", "seed", "spread", "compare"});
  if (const toml::node* n = t.get("resamples"))
    spec.resamples = count_in_range(f, *n, "analysis.resamples", kMinResamples);
  if (const toml::node* n = t.get("permutations"))
    spec.permutations = count_in_range(f, *n, "analysis.permutations", kMinResamples);
  if (const toml::node* n = t.get("level")) {
    spec.level = f.as_finite(*n, "analysis.level");
    if (!(spec.level > 0.0 && spec.level < 1.0))
      f.fail(*n, "analysis.level", "must be in (0, 1), e.g. 0.95");
  }
  if (const toml::node* n = t.get("seed")) {
    const auto* i = n->as_integer();
    if (!i || i->get() < 0) f.fail(*n, "analysis.seed", "must be an integer >= 0");
    spec.seed = static_cast<std::uint64_t>(i->get());
  }
  std::set<std::string> names;
  for (const char* kind : {"spread", "compare"}) {
    const toml::node* list_node = t.get(kind);
    if (!list_node) continue;
    const std::string key = std::string("analysis.") + kind;
    const toml::array& list = f.as_array(*list_node, key);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string path = key + "[" + std::to_string(i) + "]";
      const toml::table& entry = f.as_table(list[i], path);
      if (std::string_view(kind) == "spread")
        read_spread(f, entry, path, names, spec);
      else
        read_compare(f, entry, path, names, spec);
    }
  }
  return spec;
}

}  // namespace gwsweep
