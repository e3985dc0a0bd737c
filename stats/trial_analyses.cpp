#include "stats/trial_analyses.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <omp.h>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "parallel/first_error.hpp"

namespace gwsweep {
namespace {

constexpr std::string_view kGridPrefix = "grid_";
// A level needs this many trials for its bootstrap interval to mean anything.
constexpr std::size_t kMinTrialsPerLevel = 2;

// One comparison of two levels' trials, waiting to be computed into report.rows[row].
struct CompareJob {
  std::size_t row = 0;
  TrialStatistic statistic = TrialStatistic::mean;
  std::vector<TrialValues> a, b;
};

void compare_into(const CompareJob& job, CompareOptions options, AnalysisRow& row) {
  options.statistic = job.statistic;
  row.compare = compare_levels(job.a, job.b, options);
  // One trial in a level: resampling it always gives it back, so the interval would show no
  // trial-to-trial variation at all. The estimates stay; no interval, no verdict.
  if (job.a.size() < kMinTrialsPerLevel || job.b.size() < kMinTrialsPerLevel) {
    row.compare.defined = false;
    row.compare.reason = "fewer than " + std::to_string(kMinTrialsPerLevel) +
                         " trials in a level: no interval";
  }
}

// Every comparison, in one of two ways that give the same numbers (no number depends on the
// threads: each resample and permutation has its own counter-based stream). With at least
// kJobsPerThread comparisons per thread, the comparisons themselves are shared out, each on one
// thread: a study's analyses are hundreds of small comparisons (2000 resamples of ~100 trials,
// a fraction of a millisecond each), and one parallel region per comparison spent most of
// analyze's CPU time in OpenMP's fork, join and spinning barriers (perf: 62% in libgomp on the
// bundled trials file). With fewer, each comparison's resamples are shared out as before.
void run_compare_jobs(const std::vector<CompareJob>& jobs, const CompareOptions& options,
                      std::vector<AnalysisRow>& rows) {
  constexpr std::size_t kJobsPerThread = 4;
  const int team = options.threads > 0 ? options.threads : omp_get_max_threads();
  if (team <= 1 || jobs.size() < kJobsPerThread * static_cast<std::size_t>(team)) {
    for (const CompareJob& job : jobs) compare_into(job, options, rows[job.row]);
    return;
  }
  CompareOptions one_thread = options;
  one_thread.threads = 1;
  FirstError error;  // exceptions never leave the parallel region; the lowest job's is kept
  const auto count = static_cast<std::int64_t>(jobs.size());
#pragma omp parallel for schedule(dynamic) num_threads(team)
  for (std::int64_t j = 0; j < count; ++j) {
    if (error.any()) continue;
    const CompareJob& job = jobs[static_cast<std::size_t>(j)];
    run_keeping_errors(error, static_cast<std::size_t>(j),
                       [&] { compare_into(job, one_thread, rows[job.row]); });
  }
  error.rethrow_if_any();
}

int find_column(const TableSchema& schema, const std::string& name) {
  for (std::size_t c = 0; c < schema.size(); ++c)
    if (schema[c].name == name) return static_cast<int>(c);
  return -1;
}

[[noreturn]] void fail(const std::string& analysis, const std::string& problem) {
  throw std::invalid_argument("analysis '" + analysis + "': " + problem);
}

// Text views of the string and integer columns the filters and groups read, built once.
class ColumnTexts {
 public:
  ColumnTexts(const TableSchema& schema, const RowBatch& rows) : schema_(schema), rows_(rows) {}

  const std::vector<std::string>& of(const std::string& analysis, const std::string& column) {
    auto found = cache_.find(column);
    if (found != cache_.end()) return found->second;
    const int c = find_column(schema_, column);
    if (c < 0) fail(analysis, "the results have no column '" + column + "'");
    std::vector<std::string> texts;
    const ColumnValues& values = rows_.columns[static_cast<std::size_t>(c)];
    if (const auto* s = std::get_if<std::vector<std::string>>(&values)) {
      texts = *s;
    } else if (const auto* i32 = std::get_if<std::vector<std::int32_t>>(&values)) {
      for (std::int32_t v : *i32) texts.push_back(std::to_string(v));
    } else if (const auto* i64 = std::get_if<std::vector<std::int64_t>>(&values)) {
      for (std::int64_t v : *i64) texts.push_back(std::to_string(v));
    } else {
      fail(analysis, "column '" + column +
                         "' is not a string or integer column (filters and groups "
                         "compare text)");
    }
    return cache_.emplace(column, std::move(texts)).first->second;
  }

 private:
  const TableSchema& schema_;
  const RowBatch& rows_;
  std::unordered_map<std::string, std::vector<std::string>> cache_;
};

// A filter with its columns resolved.
struct BoundFilter {
  struct Condition {
    const std::vector<std::string>* texts;
    const std::vector<std::string>* values;
    bool negate;
  };
  std::vector<Condition> conditions;

  bool matches(std::size_t row) const {
    for (const Condition& c : conditions) {
      const std::string& text = (*c.texts)[row];
      const bool listed = std::find(c.values->begin(), c.values->end(), text) != c.values->end();
      if (listed == c.negate) return false;
    }
    return true;
  }
};

BoundFilter bind(const RowFilter& filter, const std::string& analysis, ColumnTexts& texts) {
  BoundFilter bound;
  for (const RowFilter::Condition& c : filter.conditions)
    bound.conditions.push_back({&texts.of(analysis, c.column), &c.values, c.negate});
  return bound;
}

const std::vector<double>& metric_column(const TableSchema& schema, const RowBatch& rows,
                                         const std::string& analysis, const std::string& metric) {
  const int c = find_column(schema, metric);
  if (c < 0) fail(analysis, "the results have no metric column '" + metric + "'");
  const auto* values = std::get_if<std::vector<double>>(&rows.columns[static_cast<std::size_t>(c)]);
  if (!values) fail(analysis, "metric column '" + metric + "' is not a floating-point column");
  return *values;
}

// Fingers with contact columns: a name F with F_x, F_y, F_z, F_nx, F_ny, F_nz (doubles).
std::vector<std::string> contact_fingers(const TableSchema& schema) {
  std::vector<std::string> fingers;
  for (const ColumnSpec& column : schema) {
    const std::string& n = column.name;
    if (n.size() <= 3 || n.compare(n.size() - 3, 3, "_nx") != 0) continue;
    const std::string finger = n.substr(0, n.size() - 3);
    bool all = true;
    for (const char* suffix : {"_x", "_y", "_z", "_ny", "_nz"}) {
      const int c = find_column(schema, finger + suffix);
      all = all && c >= 0 && schema[static_cast<std::size_t>(c)].type == PhysicalType::float64;
    }
    if (all) fingers.push_back(finger);
  }
  return fingers;
}

// Rows of each group, groups in increasing order of their values (text order: S1 < S2, D1 < D2).
struct Groups {
  std::vector<std::vector<std::string>> keys;
  std::vector<std::vector<std::size_t>> rows;
};

Groups group_rows(const std::vector<std::size_t>& rows,
                  const std::vector<const std::vector<std::string>*>& by) {
  std::map<std::vector<std::string>, std::vector<std::size_t>> sorted;
  std::vector<std::string> values(by.size());
  for (std::size_t row : rows) {
    for (std::size_t i = 0; i < by.size(); ++i) values[i] = (*by[i])[row];
    sorted[values].push_back(row);
  }
  Groups groups;
  for (auto& [key, members] : sorted) {
    groups.keys.push_back(key);
    groups.rows.push_back(std::move(members));
  }
  return groups;
}

// The level's trials: the metric values of its rows, gathered by trial (first appearance order).
std::vector<TrialValues> level_trials(const std::vector<std::size_t>& rows,
                                      const BoundFilter& level,
                                      const std::vector<std::string>& trial,
                                      const std::vector<double>& metric,
                                      std::size_t& observations) {
  std::vector<TrialValues> trials;
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t row : rows) {
    if (!level.matches(row)) continue;
    auto [it, inserted] = index.emplace(trial[row], trials.size());
    if (inserted) trials.emplace_back();
    trials[it->second].replicates.push_back(metric[row]);
    ++observations;
  }
  return trials;
}

std::string number(double value, int digits) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 64> buffer;
  const auto r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                               std::chars_format::general, digits);
  return std::string(buffer.data(), r.ptr);
}

std::string optional_number(const std::optional<double>& value, int digits) {
  return value ? number(*value, digits) : std::string();
}

std::string group_text(const std::vector<std::string>& by, const std::vector<std::string>& values) {
  if (by.empty()) return "all";
  std::string text;
  for (std::size_t i = 0; i < by.size(); ++i) text += (i ? " " : "") + by[i] + "=" + values[i];
  return text;
}

// '+' B - A is above 0 with confidence, '-' below, '.' unclear, ' ' undefined.
char verdict_mark(const CompareResult& c) {
  if (!c.defined) return ' ';
  if (c.ci_low > 0.0) return '+';
  if (c.ci_high < 0.0) return '-';
  return '.';
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// Column-aligned text table.
std::string aligned(const std::vector<std::vector<std::string>>& table) {
  std::vector<std::size_t> width;
  for (const auto& row : table)
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (width.size() <= c) width.push_back(0);
      width[c] = std::max(width[c], row[c].size());
    }
  std::string out;
  for (const auto& row : table) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(width[c] - row[c].size() + 2, ' ');
    }
    out += line + "\n";
  }
  return out;
}

const std::vector<std::string>& analysis_by(const AnalysisReport& report, const AnalysisRow& row) {
  return row.is_compare ? report.spec.compares[row.analysis - report.spec.spreads.size()].by
                        : report.spec.spreads[row.analysis].by;
}

}  // namespace

AnalysisReport run_analyses(const AnalysisSpec& spec, const TableSchema& schema,
                            const RowBatch& rows, int threads) {
  AnalysisReport report;
  report.spec = spec;
  for (const SpreadAnalysis& s : spec.spreads) report.names.push_back(s.name);
  for (const CompareAnalysis& c : spec.compares) report.names.push_back(c.name);
  if (spec.empty()) return report;
  const std::string first = report.names.front();

  const int trial_column = find_column(schema, "trial");
  if (trial_column < 0)
    fail(first,
         "the results have no 'trial' column: analyses need a study of trials ([grasp] trials)");
  const auto* trial =
      std::get_if<std::vector<std::string>>(&rows.columns[static_cast<std::size_t>(trial_column)]);
  const int grid_column = find_column(schema, "grid_point");
  if (!trial || grid_column < 0)
    fail(first, "the results have no string 'trial' and 'grid_point' columns");
  const auto* grid =
      std::get_if<std::vector<std::int32_t>>(&rows.columns[static_cast<std::size_t>(grid_column)]);
  if (!grid) fail(first, "column 'grid_point' is not an int32 column");

  // The grid points in file order, with their swept values (read off their first row).
  std::vector<int> grid_value_columns;
  for (std::size_t c = 0; c < schema.size(); ++c) {
    if (schema[c].name.rfind(kGridPrefix, 0) == 0 && schema[c].type == PhysicalType::float64) {
      report.grid_columns.push_back(schema[c].name);
      grid_value_columns.push_back(static_cast<int>(c));
    }
  }
  std::vector<std::vector<std::size_t>> grid_rows;
  std::map<std::int32_t, std::size_t> grid_index;
  const std::size_t n = rows.num_rows();
  for (std::size_t r = 0; r < n; ++r) {
    auto [it, inserted] = grid_index.emplace((*grid)[r], report.grid_points.size());
    if (inserted) {
      AnalysisGridPoint g;
      g.grid_point = (*grid)[r];
      for (int c : grid_value_columns)
        g.values.push_back(rows.values<double>(static_cast<std::size_t>(c))[r]);
      report.grid_points.push_back(std::move(g));
      grid_rows.emplace_back();
    }
    grid_rows[it->second].push_back(r);
  }

  ColumnTexts texts(schema, rows);
  const auto by_texts = [&](const std::string& analysis, const std::vector<std::string>& by) {
    std::vector<const std::vector<std::string>*> out;
    for (const std::string& column : by) out.push_back(&texts.of(analysis, column));
    return out;
  };

  // Spreads: every matching row is one observation of its trial's fingers.
  if (!spec.spreads.empty()) {
    report.fingers = contact_fingers(schema);
    if (report.fingers.empty())
      fail(spec.spreads.front().name, "the results have no contact columns (F_x .. F_nz)");
  }
  std::vector<std::array<const std::vector<double>*, 3>> finger_columns;
  for (const std::string& finger : report.fingers) {
    std::array<const std::vector<double>*, 3> xyz{};
    for (int k = 0; k < 3; ++k) {
      const char* suffix[] = {"_x", "_y", "_z"};
      xyz[static_cast<std::size_t>(k)] =
          &rows.values<double>(static_cast<std::size_t>(find_column(schema, finger + suffix[k])));
    }
    finger_columns.push_back(xyz);
  }
  for (std::size_t s = 0; s < spec.spreads.size(); ++s) {
    const SpreadAnalysis& a = spec.spreads[s];
    const BoundFilter where = bind(a.where, a.name, texts);
    const auto by = by_texts(a.name, a.by);
    for (std::size_t g = 0; g < report.grid_points.size(); ++g) {
      std::vector<std::size_t> kept;
      for (std::size_t r : grid_rows[g])
        if (where.matches(r)) kept.push_back(r);
      const Groups groups = group_rows(kept, by);
      for (std::size_t k = 0; k < groups.keys.size(); ++k) {
        AnalysisRow row;
        row.analysis = s;
        row.grid_index = g;
        row.group = groups.keys[k];
        std::vector<std::vector<ContactPoint>> contacts;
        std::unordered_map<std::string, bool> seen;
        for (std::size_t r : groups.rows[k]) {
          seen[(*trial)[r]] = true;
          std::vector<ContactPoint>& per_finger = contacts.emplace_back();
          for (const auto& xyz : finger_columns)
            per_finger.push_back({(*xyz[0])[r], (*xyz[1])[r], (*xyz[2])[r]});
        }
        row.trials = seen.size();
        row.observations = groups.rows[k].size();
        row.spread = contact_spread(contacts);
        report.rows.push_back(std::move(row));
      }
    }
  }

  // Compares: whole trials are the unit of the bootstrap and of the permutations.
  CompareOptions options;
  options.level = spec.level;
  options.resamples = spec.resamples;
  options.permutations = spec.permutations;
  options.seed = spec.seed;
  options.threads = threads;
  std::vector<CompareJob> jobs;
  for (std::size_t i = 0; i < spec.compares.size(); ++i) {
    const CompareAnalysis& a = spec.compares[i];
    const std::vector<double>& metric = metric_column(schema, rows, a.name, a.metric);
    const BoundFilter where = bind(a.where, a.name, texts);
    const BoundFilter level_a = bind(a.a, a.name, texts);
    const BoundFilter level_b = bind(a.b, a.name, texts);
    const auto by = by_texts(a.name, a.by);
    for (std::size_t g = 0; g < report.grid_points.size(); ++g) {
      std::vector<std::size_t> kept;
      for (std::size_t r : grid_rows[g])
        if (where.matches(r)) kept.push_back(r);
      const Groups groups = group_rows(kept, by);
      for (std::size_t k = 0; k < groups.keys.size(); ++k) {
        AnalysisRow row;
        row.analysis = spec.spreads.size() + i;
        row.is_compare = true;
        row.grid_index = g;
        row.group = groups.keys[k];
        CompareJob job;
        job.row = report.rows.size();
        job.statistic = a.statistic;
        job.a = level_trials(groups.rows[k], level_a, *trial, metric, row.observations);
        job.b = level_trials(groups.rows[k], level_b, *trial, metric, row.observations);
        row.trials = job.a.size() + job.b.size();
        if (job.a.empty() || job.b.empty()) {
          row.compare.trials_a = job.a.size();
          row.compare.trials_b = job.b.size();
          row.compare.reason = job.a.empty() ? "no trial in level A" : "no trial in level B";
        } else {
          jobs.push_back(std::move(job));
        }
        report.rows.push_back(std::move(row));
      }
    }
  }
  run_compare_jobs(jobs, options, report.rows);
  return report;
}

std::string format_analysis_text(const AnalysisReport& report, const std::string& source,
                                 bool verdicts_only) {
  std::ostringstream out;
  const AnalysisSpec& spec = report.spec;
  out << source << ": " << report.names.size() << " analyses at " << report.grid_points.size()
      << " grid points; trial bootstrap " << spec.resamples << " resamples, " << spec.permutations
      << " permutations, seed " << spec.seed << ", " << number(100.0 * spec.level, 4)
      << "% intervals\n";
  for (std::size_t a = 0; a < report.names.size(); ++a) {
    const bool is_compare = a >= spec.spreads.size();
    if (verdicts_only && !is_compare) continue;
    std::vector<std::vector<std::string>> table;
    std::vector<std::string> header = report.grid_columns;
    header.push_back("group");
    if (is_compare) {
      const CompareAnalysis& c = spec.compares[a - spec.spreads.size()];
      out << "\n== " << report.names[a] << ": " << trial_statistic_name(c.statistic) << " of "
          << c.metric << ", B - A with A = " << c.a_label << ", B = " << c.b_label
          << (c.where.conditions.empty() ? "" : ", where " + c.where.describe()) << "\n";
      for (const char* h : {"trials_a", "trials_b", "A", "B", "B-A", "CI", "p", "verdict"})
        header.push_back(h);
    } else {
      const SpreadAnalysis& s = spec.spreads[a];
      out << "\n== " << report.names[a]
          << ": contact spread (mm; RMS 3-D distance to each finger's "
          << "mean contact, mean over fingers; per axis: sd)"
          << (s.where.conditions.empty() ? "" : ", where " + s.where.describe()) << "\n";
      for (const char* h : {"trials", "rows", "rms_3d", "sd_x", "sd_y", "sd_z"})
        header.push_back(h);
    }
    table.push_back(header);
    for (const AnalysisRow& row : report.rows) {
      if (row.analysis != a) continue;
      std::vector<std::string> line;
      for (double v : report.grid_points[row.grid_index].values) line.push_back(number(v, 4));
      line.push_back(group_text(analysis_by(report, row), row.group));
      if (is_compare) {
        const CompareResult& c = row.compare;
        line.push_back(std::to_string(c.trials_a));
        line.push_back(std::to_string(c.trials_b));
        line.push_back(c.estimate_a ? number(*c.estimate_a, 4) : "-");
        line.push_back(c.estimate_b ? number(*c.estimate_b, 4) : "-");
        line.push_back(c.difference ? number(*c.difference, 4) : "-");
        line.push_back(c.defined ? "[" + number(c.ci_low, 4) + ", " + number(c.ci_high, 4) + "]"
                                 : "-");
        line.push_back(c.defined ? number(c.p_value, 3) : "-");
        line.push_back(c.defined ? c.verdict() : "undefined");
      } else {
        line.push_back(std::to_string(row.trials));
        line.push_back(std::to_string(row.observations));
        line.push_back(number(row.spread.rms_3d, 4));
        for (double v : row.spread.rms_axis) line.push_back(number(v, 4));
      }
      if (verdicts_only && is_compare)
        line.erase(line.begin() + static_cast<long>(header.size()) - 8, line.end() - 1);
      table.push_back(std::move(line));
    }
    const bool matrix = is_compare && report.grid_columns.size() == 2;
    if (verdicts_only && is_compare) {
      table.front().erase(table.front().begin() + static_cast<long>(header.size()) - 8,
                          table.front().end() - 1);
    }
    if (!(verdicts_only && matrix)) out << aligned(table);

    // The sensitivity matrix of a compare on a two-axis sweep: one per group.
    if (!matrix) continue;
    std::vector<double> axis0, axis1;
    for (const AnalysisGridPoint& g : report.grid_points) {
      if (std::find(axis0.begin(), axis0.end(), g.values[0]) == axis0.end())
        axis0.push_back(g.values[0]);
      if (std::find(axis1.begin(), axis1.end(), g.values[1]) == axis1.end())
        axis1.push_back(g.values[1]);
    }
    std::map<std::vector<std::string>, std::map<std::pair<double, double>, char>> marks;
    std::vector<std::vector<std::string>> group_order;
    for (const AnalysisRow& row : report.rows) {
      if (row.analysis != a) continue;
      if (!marks.count(row.group)) group_order.push_back(row.group);
      const std::vector<double>& v = report.grid_points[row.grid_index].values;
      marks[row.group][{v[0], v[1]}] = verdict_mark(row.compare);
    }
    out << "verdicts ('+' B > A, '-' B < A, '.' unclear): rows " << report.grid_columns[0]
        << ", columns " << report.grid_columns[1] << "\n";
    for (const auto& group : group_order) {
      std::vector<std::vector<std::string>> matrix;
      std::vector<std::string> head = {
          group_text(spec.compares[a - spec.spreads.size()].by, group)};
      for (double v : axis1) head.push_back(number(v, 4));
      matrix.push_back(head);
      for (double v0 : axis0) {
        std::vector<std::string> line = {"  " + number(v0, 4)};
        for (double v1 : axis1) {
          const auto it = marks[group].find({v0, v1});
          line.push_back(std::string(1, it == marks[group].end() ? ' ' : it->second));
        }
        matrix.push_back(line);
      }
      out << aligned(matrix);
    }
  }
  return out.str();
}

std::string format_analysis_csv(const AnalysisReport& report, const std::string& source) {
  std::ostringstream out;
  const AnalysisSpec& spec = report.spec;
  out << "# gwsweep.analyze.source: " << source << "\n# resamples " << spec.resamples
      << ", permutations " << spec.permutations << ", seed " << spec.seed << ", level "
      << number(spec.level, 17) << "; resampling unit: the trial\n";
  std::vector<std::string> header = {"analysis", "kind", "grid_point"};
  header.insert(header.end(), report.grid_columns.begin(), report.grid_columns.end());
  for (const char* h :
       {"group",      "metric",     "statistic",  "level_a", "level_b", "trials_a", "trials_b",
        "estimate_a", "estimate_b", "difference", "ci_low",  "ci_high", "p_value",  "p_exact",
        "verdict",    "trials",     "rows",       "rms_3d",  "sd_x",    "sd_y",     "sd_z"})
    header.push_back(h);
  for (std::size_t i = 0; i < header.size(); ++i) out << (i ? "," : "") << header[i];
  out << "\n";
  for (const AnalysisRow& row : report.rows) {
    std::vector<std::string> f = {report.names[row.analysis], row.is_compare ? "compare" : "spread",
                                  std::to_string(report.grid_points[row.grid_index].grid_point)};
    for (double v : report.grid_points[row.grid_index].values) f.push_back(number(v, 17));
    f.push_back(group_text(analysis_by(report, row), row.group));
    if (row.is_compare) {
      const CompareAnalysis& c = spec.compares[row.analysis - spec.spreads.size()];
      const CompareResult& r = row.compare;
      for (const std::string& s :
           {c.metric, std::string(trial_statistic_name(c.statistic)), c.a_label, c.b_label,
            std::to_string(r.trials_a), std::to_string(r.trials_b),
            optional_number(r.estimate_a, 17), optional_number(r.estimate_b, 17),
            optional_number(r.difference, 17), r.defined ? number(r.ci_low, 17) : "",
            r.defined ? number(r.ci_high, 17) : "", r.defined ? number(r.p_value, 17) : "",
            std::string(r.defined ? (r.permutation_exact ? "1" : "0") : ""),
            r.defined ? r.verdict() : "undefined"})
        f.push_back(s);
      for (int k = 0; k < 6; ++k) f.push_back("");
    } else {
      for (int k = 0; k < 14; ++k) f.push_back("");
      f.push_back(std::to_string(row.trials));
      f.push_back(std::to_string(row.observations));
      f.push_back(number(row.spread.rms_3d, 17));
      for (double v : row.spread.rms_axis) f.push_back(number(v, 17));
    }
    for (std::size_t i = 0; i < f.size(); ++i) out << (i ? "," : "") << csv_field(f[i]);
    out << "\n";
  }
  return out.str();
}

}  // namespace gwsweep
