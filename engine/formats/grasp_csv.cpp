#include "engine/formats/grasp_csv.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

#include "engine/formats/input_error.hpp"
#include "engine/formats/text_fields.hpp"

namespace gwsweep {
namespace {

// The columns the format knows, in the canonical order used for messages.
enum Column : int { kGrasp, kX, kY, kZ, kNx, kNy, kNz, kMu, kColumnCount };
constexpr std::array<std::string_view, kColumnCount> kColumnNames = {"grasp", "x",  "y",  "z",
                                                                     "nx",    "ny", "nz", "mu"};
constexpr std::string_view kExpectedColumns = "grasp,x,y,z,nx,ny,nz and optionally mu";
// The name used in messages about the normal as a whole (its three columns).
constexpr std::string_view kNormalField = "nx,ny,nz";
// Spreadsheet programs often start a UTF-8 CSV with a byte-order mark; it is not part of a name.
constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

// Reads a stream line by line, dropping the '\r' of CRLF endings and counting 1-based lines.
class LineReader {
 public:
  explicit LineReader(std::istream& in) : in_(in) {}

  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++line_number_;
    return true;
  }
  int line_number() const { return line_number_; }

 private:
  std::istream& in_;
  int line_number_ = 0;
};

bool is_blank(std::string_view line) { return trim_blanks(line).empty(); }

// Where each known column sits in a row (-1 when absent, which only `mu` may be), and the header's
// column count, which every row must match.
struct ColumnLayout {
  std::array<int, kColumnCount> index{};
  std::size_t count = 0;
  std::string last_name;
};

// Validates the header (line 1) and maps column names to positions.
ColumnLayout parse_header(std::string_view header, const std::string& file) {
  constexpr int kHeaderLine = 1;
  if (header.substr(0, kUtf8ByteOrderMark.size()) == kUtf8ByteOrderMark)
    header.remove_prefix(kUtf8ByteOrderMark.size());
  ColumnLayout layout;
  layout.index.fill(-1);
  const std::vector<std::string_view> names = split_commas(header);
  layout.count = names.size();
  layout.last_name = std::string(names.back());
  for (std::size_t position = 0; position < names.size(); ++position) {
    const std::string_view name = names[position];
    if (name.empty())
      throw InputError(file, kHeaderLine,
                       "header column " + std::to_string(position + 1) + " has no name (expected " +
                           std::string(kExpectedColumns) + ")");
    int column = 0;
    while (column < kColumnCount && kColumnNames[column] != name) ++column;
    if (column == kColumnCount)
      throw InputError(file, kHeaderLine, std::string(name),
                       "unknown column (expected " + std::string(kExpectedColumns) + ")");
    if (layout.index[column] >= 0)
      throw InputError(file, kHeaderLine, std::string(name), "duplicate column");
    layout.index[column] = static_cast<int>(position);
  }
  for (int column = 0; column < kColumnCount; ++column)
    if (column != kMu && layout.index[column] < 0)
      throw InputError(file, kHeaderLine, std::string(kColumnNames[column]),
                       "required column missing from the header (expected " +
                           std::string(kExpectedColumns) + ")");
  return layout;
}

// One data row, with the context needed to name the file, line and field in an error.
class RowParser {
 public:
  RowParser(const ColumnLayout& layout, const std::string& file, int line, std::string_view text)
      : layout_(layout), file_(file), line_(line), fields_(split_commas(text)) {
    if (fields_.size() < layout.count) {
      // Name the first column the row does not reach.
      int missing = 0;
      while (layout.index[missing] != static_cast<int>(fields_.size())) ++missing;
      fail(std::string(kColumnNames[missing]),
           "missing: the row has " + std::to_string(fields_.size()) + " fields, the header " +
               std::to_string(layout.count));
    }
    if (fields_.size() > layout.count)
      fail(layout.last_name, "followed by " + std::to_string(fields_.size() - layout.count) +
                                 " extra field(s): the row has " + std::to_string(fields_.size()) +
                                 " fields, the header " + std::to_string(layout.count));
  }

  bool has(Column column) const { return layout_.index[column] >= 0; }

  std::string_view text(Column column) const { return fields_[layout_.index[column]]; }

  std::string grasp_id() const {
    const std::string_view id = text(kGrasp);
    if (id.empty()) fail(kGrasp, "empty grasp id");
    if (id.find('"') != std::string_view::npos)
      fail(kGrasp, quoted_for_message(id) + ": quoted fields are not supported");
    return std::string(id);
  }

  double finite_number(Column column) const {
    const std::string_view field = text(column);
    if (field.empty()) fail(column, "empty value, expected a number");
    const ParsedNumber parsed = parse_number(field);
    if (parsed.status == NumberStatus::out_of_range)
      fail(column, quoted_for_message(field) + " is out of the range of a double");
    if (parsed.status != NumberStatus::ok)
      fail(column, quoted_for_message(field) + " is not a number");
    if (!std::isfinite(parsed.value)) fail(column, quoted_for_message(field) + " is not finite");
    return parsed.value;
  }

  Vec3 unit_normal() const {
    const Vec3 n(finite_number(kNx), finite_number(kNy), finite_number(kNz));
    // stableNorm: no overflow for huge finite components.
    const double length = n.stableNorm();
    if (!(length >= kMinNormalLength)) {
      char description[128];
      std::snprintf(description, sizeof description,
                    "the normal (%g, %g, %g) has zero length; it must point into the object", n.x(),
                    n.y(), n.z());
      fail(std::string(kNormalField), description);
    }
    return n / length;
  }

  double friction(double default_mu) const {
    if (!has(kMu)) return default_mu;
    const double mu = finite_number(kMu);
    if (mu < 0.0)
      fail(kMu,
           quoted_for_message(text(kMu)) + " is negative; a friction coefficient must be >= 0");
    return mu;
  }

  [[noreturn]] void fail(Column column, const std::string& what) const {
    fail(std::string(kColumnNames[column]), what);
  }
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(file_, line_, field, what);
  }

 private:
  const ColumnLayout& layout_;
  const std::string& file_;
  int line_;
  std::vector<std::string_view> fields_;
};

// Enforces that the rows of one grasp are contiguous: remembers where each finished grasp was.
class GraspOrder {
 public:
  explicit GraspOrder(const std::string& file) : file_(file) {}

  // True when the row starts a new grasp. Throws if `id` belongs to a grasp already finished.
  bool starts_new_grasp(const std::string& id, int line, const std::vector<GraspRecord>& grasps) {
    if (!grasps.empty() && grasps.back().id == id) return false;
    if (!grasps.empty()) finished_.emplace(grasps.back().id, grasps.back().first_line);
    const auto earlier = finished_.find(id);
    if (earlier != finished_.end())
      throw InputError(file_, line, std::string(kColumnNames[kGrasp]),
                       "grasp " + quoted_for_message(id) + " reappears after grasp " +
                           quoted_for_message(grasps.back().id) + " (it started at line " +
                           std::to_string(earlier->second) +
                           "); the rows of one grasp must be contiguous");
    return true;
  }

 private:
  const std::string& file_;
  std::unordered_map<std::string, int> finished_;
};

}  // namespace

std::vector<GraspRecord> parse_grasps_csv(std::istream& in, const std::string& source_name,
                                          double default_mu) {
  if (!(std::isfinite(default_mu) && default_mu >= 0.0))
    throw std::invalid_argument("parse_grasps_csv: default_mu must be finite and >= 0");
  const std::string& file = source_name;
  LineReader reader(in);
  std::string line;

  // Header: line 1. A file with nothing but blank lines counts as empty.
  if (!reader.next(line))
    throw InputError(
        file, "empty file: expected a header line with columns " + std::string(kExpectedColumns));
  if (is_blank(line)) {
    while (reader.next(line))
      if (!is_blank(line))
        throw InputError(
            file, 1,
            "the header line is blank (expected columns " + std::string(kExpectedColumns) + ")");
    throw InputError(
        file, "empty file: expected a header line with columns " + std::string(kExpectedColumns));
  }
  const ColumnLayout layout = parse_header(line, file);

  // Data rows. A blank line is remembered and only becomes an error if data follows it.
  std::vector<GraspRecord> grasps;
  GraspOrder order(file);
  int first_blank_line = 0;
  while (reader.next(line)) {
    if (is_blank(line)) {
      if (first_blank_line == 0) first_blank_line = reader.line_number();
      continue;
    }
    if (first_blank_line != 0)
      throw InputError(file, first_blank_line,
                       "blank line followed by more data (only trailing blank lines are allowed)");
    const RowParser row(layout, file, reader.line_number(), line);
    std::string id = row.grasp_id();
    Contact contact;
    contact.point = Vec3(row.finite_number(kX), row.finite_number(kY), row.finite_number(kZ));
    contact.normal = row.unit_normal();
    contact.mu = row.friction(default_mu);
    if (order.starts_new_grasp(id, reader.line_number(), grasps))
      grasps.push_back(GraspRecord{std::move(id), {}, reader.line_number()});
    grasps.back().contacts.push_back(contact);
  }
  if (in.bad())
    throw InputError(file, "read error after line " + std::to_string(reader.line_number()));
  if (grasps.empty())
    throw InputError(file, "no grasps: the file has a header but no contact rows");
  return grasps;
}

std::vector<GraspRecord> read_grasps_csv(const std::filesystem::path& path, double default_mu) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), std::string("cannot open: ") + std::strerror(errno));
  return parse_grasps_csv(in, path.string(), default_mu);
}

}  // namespace gwsweep
