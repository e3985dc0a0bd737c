#pragma once
// The analyses of a study of trials (docs/analyses.md): the reference paper's tables as
// definitions in the study file's [analysis] section, run by `gwsweep analyze` on the results
// file (which records the study text, so the analyses travel with the data).
//
//   [analysis]                       all keys optional
//   resamples = 10000                bootstrap resamples (trial-clustered), >= 100
//   permutations = 10000             Monte Carlo permutations (exact enumeration when smaller)
//   level = 0.95                     confidence level, in (0, 1)
//   seed = 0                         random numbers of every interval and p-value
//
//   [[analysis.spread]]              contact spread (the paper's Table 1)
//   name = "table1"                  required, unique among the analyses
//   by = ["subject"]                 groups (factor columns); default: one group
//   where = {condition = "blocked"}  which rows count (see filters)
//
//   [[analysis.compare]]             a metric between two levels (Tables 2 and 3)
//   name = "table2"
//   metric = "q_w_applied"           a numeric column (q_eps, q_w_D1, q_w_applied, ...)
//   statistic = "mean_resistance"    mean | median | mean_resistance (default)
//   by = ["disturbance"]             compared within each group
//   where = {...}                    rows of both levels
//   factor = "condition"             with a and b as values: level A is condition = a ...
//   a = "random"                     ... or a and b as filters (derived levels):
//   b = "blocked"                    a = {position_in_block = "1"}, b = {position_in_block = {not = "1"}}
//
// Filters: a table of column = value, where value is a string or integer (compared with the
// column's text), a list of them (any of), or {not = value or list} (none of); all keys must
// hold. Filter and group columns are string or integer columns of the results (factors, trial,
// status, grid_point, replicate).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "stats/trial_analysis.hpp"

namespace gwsweep {

/// Rows whose columns all match: each condition's column text is in (or, negated, not in) values.
struct RowFilter {
  struct Condition {
    std::string column;
    std::vector<std::string> values;
    bool negate = false;
  };
  std::vector<Condition> conditions;
  /// "condition=blocked, position_in_block!=1" (for reports).
  std::string describe() const;
};

struct SpreadAnalysis {
  std::string name;
  std::vector<std::string> by;
  RowFilter where;
};

struct CompareAnalysis {
  std::string name;
  std::string metric;
  TrialStatistic statistic = TrialStatistic::mean_resistance;
  std::vector<std::string> by;
  RowFilter where;
  RowFilter a, b;
  std::string a_label, b_label;  ///< "random", or the filter's description
};

struct AnalysisSpec {
  std::size_t resamples = 10000;
  std::size_t permutations = 10000;
  double level = 0.95;
  std::uint64_t seed = 0;
  std::vector<SpreadAnalysis> spreads;    ///< in file order
  std::vector<CompareAnalysis> compares;  ///< in file order
  bool empty() const { return spreads.empty() && compares.empty(); }
};

/// The [analysis] section of a study's text (an empty spec when there is none). Throws
/// InputError `SOURCE:LINE: field 'analysis.compare[0].metric': problem` for malformed TOML,
/// unknown keys, wrong types, a missing name or metric, duplicate names, a statistic that is not
/// one of the three, out-of-range resamples, permutations or level, and levels given both ways.
AnalysisSpec parse_analysis_spec(const std::string& study_text,
                                 const std::filesystem::path& source);

}  // namespace gwsweep
