#include "engine/formats/trials_csv.hpp"

#include <array>
#include <climits>
#include <cmath>
#include <fstream>
#include <istream>
#include <unordered_map>
#include <utility>

#include "engine/formats/input_error.hpp"
#include "engine/formats/input_file.hpp"
#include "engine/formats/text_fields.hpp"

namespace gwsweep {

namespace {

constexpr std::array<std::string_view, 5> kRequired = {"trial", "finger", "mx", "my", "mz"};
enum Required { kTrial = 0, kFinger = 1, kMx = 2, kMy = 3, kMz = 4 };

// Columns the evaluation output already has, and the prefixes of its families of columns: a
// factor, which becomes an output column of its own name, may not take one.
constexpr std::array<std::string_view, 9> kReservedNames = {
    "sample",       "grid_point", "trial",  "force_closure", "q_eps",
    "q_eps_signed", "n_facets",   "status", "q_w_applied"};
constexpr std::array<std::string_view, 6> kReservedPrefixes = {"q_w_",     "grid_",   "mu_",
                                                               "contact_", "normal_", "marker_"};

std::string lowercase(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

bool is_name_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

// InputError takes an int line; a file of billions of comment lines must not wrap it.
int line_int(long line) { return line > INT_MAX ? INT_MAX : static_cast<int>(line); }

bool skipped(std::string_view line) {
  const std::string_view t = trim_blanks(line);
  return t.empty() || t.front() == '#';
}

// Reads one line (without its '\n' and a trailing '\r') into `line`, keeping at most `limit`
// bytes so that one huge line cannot take unbounded memory; `too_long` says whether it had more.
// Returns false at the end of the input.
bool read_line(std::istream& in, std::string& line, std::size_t limit, bool& too_long) {
  line.clear();
  bool dropped = false;
  std::streambuf* buf = in.rdbuf();
  using traits = std::istream::traits_type;
  traits::int_type c = buf->sbumpc();
  if (traits::eq_int_type(c, traits::eof())) return false;
  while (!traits::eq_int_type(c, traits::eof()) && traits::to_char_type(c) != '\n') {
    if (line.size() <= limit)  // one byte more than the limit, for a '\r' to drop
      line += traits::to_char_type(c);
    else
      dropped = true;
    c = buf->sbumpc();
  }
  if (!dropped && !line.empty() && line.back() == '\r') line.pop_back();  // CRLF line endings
  too_long = dropped || line.size() > limit;
  return true;
}

std::string joined(const std::vector<std::string>& names, std::size_t at_most) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < at_most; ++i) {
    if (i > 0) out += ", ";
    out += escaped_for_message(names[i]);  // at most kMaxTrialFieldBytes each
  }
  if (names.size() > at_most) out += ", ...";
  return out;
}

class TrialsParser {
 public:
  explicit TrialsParser(std::filesystem::path path) : path_(std::move(path)) {}

  // `field` is cut and cleaned like any echoed text: a header name may be long or odd.
  [[noreturn]] void fail(long line, std::string_view field, const std::string& problem) const {
    throw InputError(path_.string(), line_int(line), std::string(field), problem);
  }

  // Maps each required column to its position in the header; every other column is a factor.
  void read_header(std::string_view line, long line_no, TrialsFile& out) {
    if (line.find('"') != std::string_view::npos)
      fail(line_no, "", "quoted fields are not supported");
    const auto names = split_commas(line);
    if (names.size() > kMaxTrialColumns)
      fail(line_no, "",
           "header has " + std::to_string(names.size()) + " columns, at most " +
               std::to_string(kMaxTrialColumns) + " are allowed");
    column_of_.fill(-1);
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string_view name = names[i];
      check_name(name, i, line_no);
      for (std::size_t j = 0; j < i; ++j) {
        if (names[j] == name) fail(line_no, name, "duplicate column");
        if (lowercase(names[j]) == lowercase(name))
          fail(line_no, name,
               "duplicate column: differs only in case from " + quoted_for_message(names[j]));
      }
      int which = -1;
      for (std::size_t c = 0; c < kRequired.size(); ++c)
        if (name == kRequired[c]) which = static_cast<int>(c);
      if (which >= 0) {
        column_of_[which] = static_cast<int>(i);
      } else {
        check_factor_name(name, line_no);
        factor_columns_.push_back(static_cast<int>(i));
        out.factor_names.emplace_back(name);
      }
      names_.emplace_back(name);
    }
    for (std::size_t c = 0; c < kRequired.size(); ++c)
      if (column_of_[c] < 0)
        fail(line_no, kRequired[c],
             "required column missing from the header (expected trial,finger,mx,my,mz and any "
             "factor columns)");
  }

  void read_row(std::string_view line, long line_no, TrialsFile& out) {
    if (++rows_ > kMaxTrialRows)
      fail(line_no, "", "more than " + std::to_string(kMaxTrialRows) + " data rows");
    if (line.find('"') != std::string_view::npos)
      fail(line_no, "", "quoted fields are not supported");
    const auto fields = split_commas(line);
    if (fields.size() < names_.size())
      fail(line_no, names_[fields.size()],
           "missing (row has " + std::to_string(fields.size()) + " fields, header has " +
               std::to_string(names_.size()) + ")");
    if (fields.size() > names_.size())
      fail(line_no, "",
           "row has " + std::to_string(fields.size()) + " fields, header has " +
               std::to_string(names_.size()));
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (fields[i].size() > kMaxTrialFieldBytes)
        fail(line_no, names_[i],
             "longer than " + std::to_string(kMaxTrialFieldBytes) + " bytes (" +
                 std::to_string(fields[i].size()) + ")");

    const std::string_view trial = fields[column_of_[kTrial]];
    const std::string_view finger = fields[column_of_[kFinger]];
    if (trial.empty()) fail(line_no, "trial", "empty");
    if (finger.empty()) fail(line_no, "finger", "empty");
    for (std::size_t k = 0; k < factor_columns_.size(); ++k)
      if (fields[factor_columns_[k]].empty()) fail(line_no, out.factor_names[k], "empty");
    TrialFinger record{std::string(finger),
                       Vec3(coordinate(fields[column_of_[kMx]], line_no, kMx),
                            coordinate(fields[column_of_[kMy]], line_no, kMy),
                            coordinate(fields[column_of_[kMz]], line_no, kMz)),
                       line_no};

    // A new trial starts when the id changes; an id seen before means split rows.
    if (out.trials.empty() || out.trials.back().id != trial) {
      if (!out.trials.empty()) finish_trial(out.trials.back(), out);
      const std::string id(trial);
      if (const auto seen = first_line_of_.find(id); seen != first_line_of_.end())
        fail(line_no, "trial",
             "rows of trial " + quoted_for_message(id) +
                 " are not contiguous (it started at line " + std::to_string(seen->second) + ")");
      first_line_of_.emplace(id, line_no);
      TrialRecord next;
      next.id = id;
      next.first_line = line_no;
      for (int column : factor_columns_) next.factors.emplace_back(fields[column]);
      out.trials.push_back(std::move(next));
    } else {
      const TrialRecord& current = out.trials.back();
      for (std::size_t k = 0; k < factor_columns_.size(); ++k)
        if (fields[factor_columns_[k]] != current.factors[k])
          fail(line_no, out.factor_names[k],
               "changes within trial " + quoted_for_message(current.id) + ": " +
                   quoted_for_message(current.factors[k]) + " at line " +
                   std::to_string(current.first_line) + ", " +
                   quoted_for_message(fields[factor_columns_[k]]) + " here");
    }

    TrialRecord& current = out.trials.back();
    for (const TrialFinger& f : current.fingers)
      if (f.finger == finger)
        fail(line_no, "finger",
             "finger " + quoted_for_message(finger) + " appears twice in trial " +
                 quoted_for_message(current.id) + " (first at line " + std::to_string(f.line) +
                 ")");
    if (first_trial_done_) {
      bool known = false;
      for (const std::string& f : out.fingers) known = known || f == finger;
      if (!known)
        fail(line_no, "finger",
             "trial " + quoted_for_message(current.id) + " has finger " +
                 quoted_for_message(finger) + ", which the first trial " +
                 quoted_for_message(out.trials.front().id) + " (fingers " +
                 joined(out.fingers, kMaxTrialFingers) + ") lacks");
    } else if (current.fingers.size() >= kMaxTrialFingers) {
      fail(line_no, "finger",
           "trial " + quoted_for_message(current.id) + " has more than " +
               std::to_string(kMaxTrialFingers) + " fingers");
    }
    current.fingers.push_back(std::move(record));
  }

  // Called once a trial's last row has been read: the first trial fixes the fingers, every other
  // one must have all of them, and gets them in the first trial's order.
  void finish_trial(TrialRecord& trial, TrialsFile& out) {
    if (!first_trial_done_) {
      for (const TrialFinger& f : trial.fingers) out.fingers.push_back(f.finger);
      first_trial_done_ = true;
      return;
    }
    std::vector<TrialFinger> ordered;
    ordered.reserve(out.fingers.size());
    for (const std::string& name : out.fingers) {
      bool found = false;
      for (TrialFinger& f : trial.fingers)
        if (f.finger == name) {
          ordered.push_back(std::move(f));
          found = true;
          break;
        }
      if (!found)
        fail(trial.first_line, "finger",
             "trial " + quoted_for_message(trial.id) + " lacks finger " + quoted_for_message(name) +
                 ", which the first trial " + quoted_for_message(out.trials.front().id) + " has");
    }
    trial.fingers = std::move(ordered);
  }

 private:
  void check_name(std::string_view name, std::size_t index, long line_no) const {
    if (name.empty())
      fail(line_no, "", "column " + std::to_string(index + 1) + " of the header has no name");
    if (name.size() > kMaxTrialFieldBytes)
      fail(line_no, name,
           "column name longer than " + std::to_string(kMaxTrialFieldBytes) + " bytes");
    for (char c : name)
      if (!is_name_char(c))
        fail(line_no, name, "bad column name: only letters, digits and '_' are allowed");
  }

  // A factor becomes an output column of its own name: refuse the names the output already uses,
  // ignoring case (DuckDB, for one, folds it).
  void check_factor_name(std::string_view name, long line_no) const {
    const std::string lower = lowercase(name);
    for (std::string_view r : kRequired)
      if (lower == r)
        fail(line_no, name,
             "differs only in case from the required column '" + std::string(r) +
                 "' (names are case-sensitive)");
    for (std::string_view r : kReservedNames)
      if (lower == r)
        fail(line_no, name,
             "reserved factor name: the output already has a column '" + std::string(r) +
                 "' (compared ignoring case)");
    for (std::string_view p : kReservedPrefixes)
      if (lower.rfind(p, 0) == 0)
        fail(line_no, name,
             "reserved factor name: output columns starting with '" + std::string(p) +
                 "' are taken (compared ignoring case)");
  }

  double coordinate(std::string_view text, long line_no, Required c) const {
    double value = 0.0;
    if (const std::string problem = coordinate_problem(text, &value); !problem.empty())
      fail(line_no, kRequired[c], problem);
    return value;
  }

  std::filesystem::path path_;
  std::array<int, 5> column_of_{};
  std::vector<std::string> names_;   ///< every column, header order
  std::vector<int> factor_columns_;  ///< position of each factor in the header
  long rows_ = 0;
  bool first_trial_done_ = false;
  std::unordered_map<std::string, long> first_line_of_;
};

}  // namespace

int TrialsFile::factor_index(std::string_view name) const {
  for (std::size_t i = 0; i < factor_names.size(); ++i)
    if (factor_names[i] == name) return static_cast<int>(i);
  return -1;
}

TrialsFile read_trials_csv(const std::filesystem::path& path) {
  std::ifstream in = open_input_file(path, "trials file");
  TrialsParser parser(path);
  TrialsFile out;
  out.path = path;

  std::string line;
  long line_no = 0;
  long header_line = 0;
  bool too_long = false;
  while (read_line(in, line, kMaxTrialLineBytes, too_long)) {
    ++line_no;
    if (line_no == 1) {
      reject_unsupported_encoding(line, path, "trials file");
      line.erase(0, line.size() - without_utf8_bom(line).size());  // a UTF-8 byte-order mark
    }
    reject_nul_bytes(line, path, line_no);
    if (skipped(line)) {
      // A long comment is harmless (only its start was kept); a long line of spaces may hide data.
      if (!too_long || !trim_blanks(line).empty()) continue;
    }
    if (too_long)
      parser.fail(line_no, "", "line longer than " + std::to_string(kMaxTrialLineBytes) + " bytes");
    if (header_line == 0) {
      parser.read_header(line, line_no, out);
      header_line = line_no;
    } else {
      parser.read_row(line, line_no, out);
    }
  }
  if (in.bad()) throw InputError(path.string(), line_int(line_no), "read error");
  if (header_line == 0) throw InputError(path.string(), "empty file: no header");
  if (out.trials.empty())
    throw InputError(path.string(), line_int(header_line), "no trial rows after the header");
  parser.finish_trial(out.trials.back(), out);
  return out;
}

void require_factor_values(const TrialsFile& file, const std::string& factor,
                           const std::vector<std::string>& allowed) {
  const int k = file.factor_index(factor);
  if (k < 0)
    throw InputError(file.path.string(), 0, factor,
                     file.factor_names.empty()
                         ? std::string("no such factor column (the file has no factor columns)")
                         : "no such factor column (the factors are " +
                               joined(file.factor_names, kMaxTrialColumns) + ")");
  for (const TrialRecord& trial : file.trials) {
    const std::string& value = trial.factors[static_cast<std::size_t>(k)];
    bool ok = false;
    for (const std::string& a : allowed) ok = ok || a == value;
    if (!ok)
      throw InputError(file.path.string(), line_int(trial.first_line), factor,
                       quoted_for_message(value) + " of trial " + quoted_for_message(trial.id) +
                           (allowed.empty() ? std::string(" is not allowed (no value is)")
                                            : " is not one of " + joined(allowed, 20)));
  }
}

}  // namespace gwsweep
