#include "engine/formats/marker_csv.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <string_view>

#include "engine/formats/input_error.hpp"
#include "engine/formats/input_file.hpp"
#include "engine/formats/input_limits.hpp"
#include "engine/formats/text_fields.hpp"

namespace gwsweep {

namespace {

constexpr std::array<std::string_view, 5> kColumns = {"grasp", "finger", "mx", "my", "mz"};
enum Column { kGrasp = 0, kFinger = 1, kMx = 2, kMy = 3, kMz = 4 };

bool skipped(std::string_view line) {
  const std::string_view t = trim_blanks(line);
  return t.empty() || t.front() == '#';
}

class MarkerParser {
 public:
  explicit MarkerParser(std::filesystem::path path) : path_(std::move(path)) {}

  [[noreturn]] void fail(long line, std::string_view field, const std::string& problem) const {
    throw InputError(path_.string(), static_cast<int>(line), std::string(field), problem);
  }

  // Maps each required column to its position in the header.
  void read_header(std::string_view line, long line_no) {
    if (line.find('"') != std::string_view::npos)
      fail(line_no, "", "quoted fields are not supported");
    const auto names = split_commas(line);
    column_of_.fill(-1);
    for (std::size_t i = 0; i < names.size(); ++i) {
      int which = -1;
      for (std::size_t c = 0; c < kColumns.size(); ++c)
        if (names[i] == kColumns[c]) which = static_cast<int>(c);
      if (which < 0) fail(line_no, names[i], "unknown column (expected grasp,finger,mx,my,mz)");
      if (column_of_[which] >= 0) fail(line_no, names[i], "duplicate column");
      column_of_[which] = static_cast<int>(i);
    }
    for (std::size_t c = 0; c < kColumns.size(); ++c)
      if (column_of_[c] < 0)
        fail(line_no, kColumns[c],
             "required column missing from the header (expected grasp,finger,mx,my,mz)");
    n_columns_ = names.size();
  }

  double coordinate(std::string_view text, long line_no, Column c) const {
    double value = 0.0;
    if (const std::string problem = coordinate_problem(text, &value); !problem.empty())
      fail(line_no, kColumns[c], problem);
    return value;
  }

  void read_row(std::string_view line, long line_no, MarkerFile& out) {
    if (line.find('"') != std::string_view::npos)
      fail(line_no, "", "quoted fields are not supported");
    const auto fields = split_commas(line);
    if (fields.size() < n_columns_)
      fail(line_no, kColumns[column_missing(fields.size())],
           "missing (row has " + std::to_string(fields.size()) + " fields, header has " +
               std::to_string(n_columns_) + ")");
    if (fields.size() > n_columns_)
      fail(line_no, "",
           "row has " + std::to_string(fields.size()) + " fields, header has " +
               std::to_string(n_columns_));

    const std::string grasp(fields[column_of_[kGrasp]]);
    const std::string finger(fields[column_of_[kFinger]]);
    if (grasp.empty()) fail(line_no, "grasp", "empty");
    if (finger.empty()) fail(line_no, "finger", "empty");
    MarkerRecord record{finger,
                        Vec3(coordinate(fields[column_of_[kMx]], line_no, kMx),
                             coordinate(fields[column_of_[kMy]], line_no, kMy),
                             coordinate(fields[column_of_[kMz]], line_no, kMz)),
                        line_no};

    // A new grasp starts when the name changes; a name seen before means split rows.
    if (out.grasps.empty() || out.grasps.back().grasp != grasp) {
      if (const auto seen = first_line_of_.find(grasp); seen != first_line_of_.end())
        fail(line_no, "grasp",
             "rows of grasp " + quoted_for_message(grasp) +
                 " are not contiguous (it started at line " + std::to_string(seen->second) + ")");
      first_line_of_.emplace(grasp, line_no);
      out.grasps.push_back({grasp, {}});
    }
    for (const MarkerRecord& m : out.grasps.back().markers)
      if (m.finger == finger)
        fail(line_no, "finger",
             "finger " + quoted_for_message(finger) + " appears twice in grasp " +
                 quoted_for_message(grasp) + " (first at line " + std::to_string(m.line) + ")");
    if (out.grasps.back().markers.size() >= input_limits::kMaxContactsPerGrasp)
      fail(line_no, "finger",
           "grasp " + quoted_for_message(grasp) + " has more than " +
               std::to_string(input_limits::kMaxContactsPerGrasp) +
               " markers (the most contacts a grasp may have)");
    out.grasps.back().markers.push_back(std::move(record));
  }

 private:
  // The first required column whose position is beyond a short row.
  int column_missing(std::size_t n_fields) const {
    for (std::size_t c = 0; c < kColumns.size(); ++c)
      if (static_cast<std::size_t>(column_of_[c]) >= n_fields) return static_cast<int>(c);
    return 0;
  }

  std::filesystem::path path_;
  std::array<int, 5> column_of_{};
  std::size_t n_columns_ = 0;
  std::map<std::string, long> first_line_of_;
};

}  // namespace

MarkerFile read_marker_csv(const std::filesystem::path& path) {
  std::ifstream in = open_input_file(path, "marker file");
  MarkerParser parser(path);
  MarkerFile out;
  out.path = path;

  std::string line;
  long line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no == 1) {
      reject_unsupported_encoding(line, path, "marker file");
      line.erase(0, line.size() - without_utf8_bom(line).size());  // a UTF-8 byte-order mark
    }
    reject_nul_bytes(line, path, line_no);
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF line endings
    if (skipped(line)) continue;
    if (!have_header) {
      parser.read_header(line, line_no);
      have_header = true;
    } else {
      parser.read_row(line, line_no, out);
    }
  }
  if (in.bad()) throw InputError(path.string(), static_cast<int>(line_no), "read error");
  if (!have_header) throw InputError(path.string(), "empty file: no header");
  if (out.grasps.empty())
    throw InputError(path.string(), static_cast<int>(line_no), "no marker rows after the header");
  return out;
}

}  // namespace gwsweep
