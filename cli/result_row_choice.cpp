#include "cli/result_row_choice.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <vector>

#include "engine/formats/input_error.hpp"

namespace gwsweep::cli {
namespace {

std::optional<std::size_t> find_column(const TableSchema& schema, const std::string& name,
                                       PhysicalType type) {
  for (std::size_t c = 0; c < schema.size(); ++c)
    if (schema[c].name == name && schema[c].type == type) return c;
  return std::nullopt;
}

// "0..15" for a run of consecutive values, else the values (the first 10, then "...").
template <typename T>
std::string values_text(const std::set<T>& values) {
  if (values.empty()) return "none";
  const T first = *values.begin();
  const T last = *values.rbegin();
  if (values.size() > 2 && static_cast<std::size_t>(last - first) + 1 == values.size())
    return std::to_string(first) + ".." + std::to_string(last);
  std::string out;
  std::size_t shown = 0;
  for (const T& v : values) {
    if (shown == 10) {
      out += ", ...";
      break;
    }
    out += (shown++ ? ", " : "") + std::to_string(v);
  }
  return out;
}

}  // namespace

std::size_t row_of_sample(const std::string& source, const TableSchema& schema,
                          const RowBatch& rows, std::int64_t sample) {
  const std::optional<std::size_t> c = find_column(schema, "sample", PhysicalType::int64);
  if (!c) throw std::runtime_error(source + ": no sample column: not the results of a study");
  const std::vector<std::int64_t>& ids = rows.values<std::int64_t>(*c);
  const auto it = std::find(ids.begin(), ids.end(), sample);
  if (it != ids.end()) return static_cast<std::size_t>(it - ids.begin());
  if (ids.empty())
    throw std::runtime_error(source + ": no rows, so no sample " + std::to_string(sample));
  const auto [lo, hi] = std::minmax_element(ids.begin(), ids.end());
  throw std::runtime_error("--sample " + std::to_string(sample) + ": no such sample in " + source +
                           " (its " + std::to_string(ids.size()) + " rows hold samples " +
                           std::to_string(*lo) + ".." + std::to_string(*hi) + ")");
}

std::size_t row_of_trial(const std::string& source, const TableSchema& schema, const RowBatch& rows,
                         const TrialChoice& choice) {
  const std::optional<std::size_t> trial_c = find_column(schema, "trial", PhysicalType::byte_array);
  const std::optional<std::size_t> replicate_c =
      find_column(schema, "replicate", PhysicalType::int32);
  const std::optional<std::size_t> grid_c = find_column(schema, "grid_point", PhysicalType::int32);
  if (!trial_c || !replicate_c || !grid_c)
    throw std::runtime_error("--trial: " + source +
                             " is not a study of trials (no trial and replicate columns): pick "
                             "its rows with --sample N");
  const auto& trials = rows.values<std::string>(*trial_c);
  const auto& replicates = rows.values<std::int32_t>(*replicate_c);
  const auto& grid = rows.values<std::int32_t>(*grid_c);
  const std::string what = "--trial " + quoted_for_message(choice.trial);

  std::vector<std::size_t> of_trial;
  for (std::size_t r = 0; r < trials.size(); ++r)
    if (trials[r] == choice.trial) of_trial.push_back(r);
  if (of_trial.empty()) {
    // The file's first trial ids, in the order they first appear.
    std::vector<std::string> known;
    std::set<std::string> seen;
    for (const std::string& t : trials)
      if (seen.insert(t).second && known.size() < 6) known.push_back(t);
    std::string list;
    for (std::size_t i = 0; i < known.size() && i < 5; ++i) list += (i ? ", " : "") + known[i];
    if (seen.size() > 5) list += ", ...";
    throw std::runtime_error(what + ": no such trial in " + source + " (it has " +
                             std::to_string(seen.size()) + " trials: " + list + ")");
  }
  std::set<std::int32_t> all_grid, all_replicates;
  for (std::size_t r : of_trial) {
    all_grid.insert(grid[r]);
    all_replicates.insert(replicates[r]);
  }
  if (choice.grid_point && !all_grid.count(*choice.grid_point))
    throw std::runtime_error(what + " --grid-point " + std::to_string(*choice.grid_point) +
                             ": no such row in " + source +
                             " (the trial's grid points: " + values_text(all_grid) + ")");
  if (choice.replicate && !all_replicates.count(*choice.replicate))
    throw std::runtime_error(what + " --replicate " + std::to_string(*choice.replicate) +
                             ": no such row in " + source +
                             " (the trial's replicates: " + values_text(all_replicates) + ")");
  std::vector<std::size_t> matches;
  std::set<std::int32_t> grid_left, replicates_left;
  for (std::size_t r : of_trial) {
    if (choice.grid_point && grid[r] != *choice.grid_point) continue;
    if (choice.replicate && replicates[r] != *choice.replicate) continue;
    matches.push_back(r);
    grid_left.insert(grid[r]);
    replicates_left.insert(replicates[r]);
  }
  if (matches.size() == 1) return matches.front();
  // Several rows: say which choices would settle it.
  std::string ask;
  if (grid_left.size() > 1) ask += "--grid-point G (one of " + values_text(grid_left) + ")";
  if (replicates_left.size() > 1)
    ask += std::string(ask.empty() ? "" : " and ") + "--replicate R (one of " +
           values_text(replicates_left) + ")";
  if (ask.empty()) ask = "--sample N (the rows repeat a grid point and replicate)";
  throw std::runtime_error(what + " is ambiguous: " + std::to_string(matches.size()) + " rows of " +
                           source + " match (" + std::to_string(grid_left.size()) +
                           " grid point(s) x " + std::to_string(replicates_left.size()) +
                           " replicate(s)): add " + ask);
}

}  // namespace gwsweep::cli
