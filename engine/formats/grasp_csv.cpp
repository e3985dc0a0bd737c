#include "engine/formats/grasp_csv.hpp"

#include <array>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "engine/formats/grasp_id_registry.hpp"
#include "engine/formats/input_error.hpp"
#include "engine/formats/input_file.hpp"
#include "engine/formats/input_limits.hpp"
#include "engine/formats/text_fields.hpp"

namespace gwsweep {
namespace {

// |n| without overflow for huge finite components, computed the same way wherever n lives.
// (Eigen's stableNorm splits the vector at its first 16-byte-aligned element, so its rounding
// depended on the stack address of n: the streaming and the serial reader, or a sanitizer build,
// normalised the same row to normals one ulp apart.)
double overflow_safe_length(const Vec3& n) {
  const double m = n.cwiseAbs().maxCoeff();
  if (!(m > 0.0)) return 0.0;
  const Vec3 s = n / m;
  return m * std::sqrt(s.x() * s.x() + s.y() * s.y() + s.z() * s.z());
}

// The columns the format knows, in the canonical order used for messages.
enum Column : int { kGrasp, kX, kY, kZ, kNx, kNy, kNz, kMu, kColumnCount };
constexpr std::array<std::string_view, kColumnCount> kColumnNames = {"grasp", "x",  "y",  "z",
                                                                     "nx",    "ny", "nz", "mu"};
constexpr std::string_view kExpectedColumns = "grasp,x,y,z,nx,ny,nz and optionally mu";
// The name used in messages about the normal as a whole (its three columns).
constexpr std::string_view kNormalField = "nx,ny,nz";
// Spreadsheet programs often start a UTF-8 CSV with a byte-order mark; it is not part of a name.
constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";
// How much of the input is read at a time.
constexpr std::size_t kReadBytes = 1 << 20;

// Reads a stream in large pieces and hands out its lines as views into its buffer (valid until
// the next call), without the line break and without the '\r' of a CRLF ending; counts 1-based
// lines. A line longer than kMaxGraspCsvLineBytes is an error rather than a buffer of any size.
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& file) : in_(in), file_(file) {}

  bool next(std::string_view& line) {
    while (true) {
      const char* begin = buffer_.data() + start_;
      const std::size_t available = filled_ - start_;
      // (memchr must not see the null data() of the empty buffer, even for a length of 0.)
      const void* newline = available > 0 ? std::memchr(begin, '\n', available) : nullptr;
      if (newline != nullptr) {
        const auto length = static_cast<std::size_t>(static_cast<const char*>(newline) - begin);
        emit(line, begin, length);
        start_ += length + 1;
        return true;
      }
      if (available > kMaxGraspCsvLineBytes) too_long();
      if (eof_) {
        if (available == 0) return false;
        emit(line, begin, available);  // the last line, without a line break
        start_ = filled_;
        return true;
      }
      refill();
    }
  }

  std::int64_t line_number() const { return line_number_; }
  bool read_failed() const { return in_.bad(); }

 private:
  void emit(std::string_view& line, const char* begin, std::size_t length) {
    if (length > kMaxGraspCsvLineBytes) too_long();
    if (length > 0 && begin[length - 1] == '\r') --length;
    line = std::string_view(begin, length);
    ++line_number_;
  }

  // Moves the unread tail to the front and appends the next piece of the stream.
  void refill() {
    const std::size_t tail = filled_ - start_;
    if (start_ > 0 && tail > 0) std::memmove(buffer_.data(), buffer_.data() + start_, tail);
    start_ = 0;
    filled_ = tail;
    if (buffer_.size() < tail + kReadBytes) buffer_.resize(tail + kReadBytes);
    in_.read(buffer_.data() + filled_, static_cast<std::streamsize>(kReadBytes));
    const auto got = static_cast<std::size_t>(in_.gcount());
    filled_ += got;
    if (got == 0 || in_.eof() || in_.fail()) eof_ = true;
  }

  [[noreturn]] void too_long() const {
    throw InputError(file_, static_cast<int>(std::min<std::int64_t>(line_number_ + 1, INT_MAX)),
                     "the line is longer than " + std::to_string(kMaxGraspCsvLineBytes) +
                         " bytes (a grasps CSV line is one contact)");
  }

  std::istream& in_;
  const std::string& file_;
  std::vector<char> buffer_;
  std::size_t start_ = 0, filled_ = 0;
  bool eof_ = false;
  std::int64_t line_number_ = 0;
};

bool is_blank(std::string_view line) { return trim_blanks(line).empty(); }

// trim_blanks, with the common case (no blank at either end) first: it is called for every
// field of every row.
std::string_view trimmed(std::string_view field) {
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  if (!field.empty() && !blank(field.front()) && !blank(field.back())) return field;
  return trim_blanks(field);
}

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
  for (std::size_t position = 0; position < names.size(); ++position) {
    const std::string_view name = names[position];
    const std::string column_field = "column " + std::to_string(position + 1);
    if (name.empty())
      throw InputError(file, kHeaderLine,
                       "header column " + std::to_string(position + 1) + " has no name (expected " +
                           std::string(kExpectedColumns) + ")");
    int column = 0;
    while (column < kColumnCount && kColumnNames[column] != name) ++column;
    // An unknown name is echoed quoted and cut short: it may be anything (a whole binary file).
    if (column == kColumnCount)
      throw InputError(file, kHeaderLine, column_field,
                       quoted_for_message(name) + " is an unknown column (expected " +
                           std::string(kExpectedColumns) + ")");
    if (layout.index[column] >= 0)
      throw InputError(file, kHeaderLine, std::string(name), "duplicate column");
    layout.index[column] = static_cast<int>(position);
  }
  layout.last_name = std::string(names.back());
  for (int column = 0; column < kColumnCount; ++column)
    if (column != kMu && layout.index[column] < 0)
      throw InputError(file, kHeaderLine, std::string(kColumnNames[column]),
                       "required column missing from the header (expected " +
                           std::string(kExpectedColumns) + ")");
  return layout;
}

// One data row split at its commas into at most kColumnCount fields (a known header has no
// more), with the context needed to name the file, line and field in an error.
class RowParser {
 public:
  RowParser(const ColumnLayout& layout, const std::string& file, int line, std::string_view text)
      : layout_(layout), file_(file), line_(line) {
    std::size_t count = 0;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = text.find(',', start);
      const std::string_view field = text.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
      if (count < layout.count) fields_[count] = trimmed(field);
      ++count;
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (count < layout.count) {
      // Name the first column the row does not reach.
      int missing = 0;
      while (layout.index[missing] != static_cast<int>(count)) ++missing;
      fail(std::string(kColumnNames[missing]), "missing: the row has " + std::to_string(count) +
                                                   " fields, the header " +
                                                   std::to_string(layout.count));
    }
    if (count > layout.count)
      fail(layout.last_name, "followed by " + std::to_string(count - layout.count) +
                                 " extra field(s): the row has " + std::to_string(count) +
                                 " fields, the header " + std::to_string(layout.count));
  }

  bool has(Column column) const { return layout_.index[column] >= 0; }

  std::string_view text(Column column) const { return fields_[layout_.index[column]]; }

  std::string_view grasp_id() const {
    const std::string_view id = text(kGrasp);
    if (id.empty()) fail(kGrasp, "empty grasp id");
    if (id.find('"') != std::string_view::npos)
      fail(kGrasp, quoted_for_message(id) + ": quoted fields are not supported");
    return id;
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

  // A point coordinate: finite and within +-input_limits::kMaxCoordinateMm.
  double coordinate(Column column) const {
    // The common case without building any message; coordinate_problem says what is wrong.
    const ParsedNumber parsed = parse_number(text(column));
    if (parsed.status == NumberStatus::ok &&
        std::abs(parsed.value) <= input_limits::kMaxCoordinateMm)
      return parsed.value;
    double value = 0.0;
    fail(column, coordinate_problem(text(column), &value));
  }

  Vec3 unit_normal() const {
    const Vec3 n(finite_number(kNx), finite_number(kNy), finite_number(kNz));
    const std::optional<Vec3> unit = unit_inward_normal(n);
    if (!unit) {
      // Components near the largest double overflow the length (n / inf would be a zero
      // normal): refused too, and told apart from a zero normal. A normal with a component of
      // magnitude 1 or more is never too short, so that is the overflow.
      const char* problem = n.cwiseAbs().maxCoeff() >= 1.0
                                ? "is too long to normalise (its length overflows a double)"
                                : "has zero length; it must point into the object";
      char description[160];
      std::snprintf(description, sizeof description, "the normal (%g, %g, %g) %s", n.x(), n.y(),
                    n.z(), problem);
      fail(std::string(kNormalField), description);
    }
    return *unit;
  }

  double friction(double default_mu) const {
    if (!has(kMu)) return default_mu;
    const double mu = finite_number(kMu);
    if (mu < 0.0)
      fail(kMu,
           quoted_for_message(text(kMu)) + " is negative; a friction coefficient must be >= 0");
    const std::string problem = input_limits::range_problem(mu, 0.0, input_limits::kMaxMu);
    if (!problem.empty()) fail(kMu, "mu " + problem);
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
  std::array<std::string_view, kColumnCount> fields_{};
};

int checked_line(std::int64_t line, const std::string& file) {
  if (line > INT_MAX)
    throw InputError(file, "more than " + std::to_string(INT_MAX) + " lines: split the file");
  return static_cast<int>(line);
}

}  // namespace

struct GraspCsvReader::State {
  State(std::istream& stream, std::string name, double mu)
      : in(stream), file(std::move(name)), default_mu(mu), lines(in, file) {}

  std::istream& in;
  std::string file;
  double default_mu;
  LineReader lines;
  ColumnLayout layout;
  // The grasp being read: its rows so far (it is finished by a row of another grasp or the end).
  std::optional<GraspRecord> current;
  std::uint64_t current_hash = 0;
  GraspIdRegistry finished;
  std::int64_t first_blank_line = 0;
  std::uint64_t grasps_read = 0;
  bool done = false;

  // The line an earlier grasp with id `id` started at, found by reading the input again from the
  // start up to (not including) `before_line`; nullopt when there is none (only a hash matched)
  // or the input cannot be read again (then `rereadable` is false).
  std::optional<int> earlier_start(std::string_view id, std::int64_t before_line,
                                   bool& rereadable) {
    rereadable = false;
    const std::istream::iostate saved_state = in.rdstate();
    in.clear();
    const std::streampos resume_at = in.tellg();
    if (resume_at == std::streampos(-1) || !in.seekg(0)) {
      in.clear(saved_state);
      return std::nullopt;
    }
    rereadable = true;
    std::optional<int> found;
    {
      LineReader again(in, file);
      std::string_view line;
      again.next(line);      // the header
      std::string previous;  // the previous row's id (the views die with the next line)
      while (again.next(line) && again.line_number() < before_line) {
        if (is_blank(line)) continue;
        const RowParser row(layout, file, checked_line(again.line_number(), file), line);
        const std::string_view row_id = row.grasp_id();
        if (row_id == id && row_id != previous) {
          found = checked_line(again.line_number(), file);
          break;
        }
        previous.assign(row_id);
      }
    }
    in.clear();
    in.seekg(resume_at);
    in.clear(saved_state);
    return found;
  }

  // Starts a grasp with id `id` at `line` after the current one (if any) finished.
  void start_grasp(std::string_view id, std::uint64_t hash, int line) {
    if (current) finished.add(current_hash);
    if (finished.contains(hash)) {
      bool rereadable = false;
      const std::optional<int> earlier = earlier_start(id, line, rereadable);
      if (earlier || !rereadable) {
        const std::string started =
            earlier ? " (it started at line " + std::to_string(*earlier) + ")"
                    : " (an earlier grasp's id has the same 64-bit hash; this input cannot be "
                      "read again to show its line)";
        throw InputError(file, line, std::string(kColumnNames[kGrasp]),
                         "grasp " + quoted_for_message(id) + " reappears after grasp " +
                             quoted_for_message(current->id) + started +
                             "; the rows of one grasp must be contiguous");
      }
      // Only the hash matched: a different id. It is recorded again when it finishes (a no-op).
    }
  }
};

GraspCsvReader::GraspCsvReader(std::istream& in, std::string source_name, double default_mu) {
  if (!(std::isfinite(default_mu) && default_mu >= 0.0))
    throw std::invalid_argument("GraspCsvReader: default_mu must be finite and >= 0");
  state_ = std::make_unique<State>(in, std::move(source_name), default_mu);
  State& s = *state_;
  const std::string& file = s.file;
  std::string_view line;
  const std::string empty =
      "empty file: expected a header line with columns " + std::string(kExpectedColumns);
  // Header: line 1. A file with nothing but blank lines counts as empty.
  if (!s.lines.next(line)) throw InputError(file, empty);
  if (is_blank(line)) {
    while (s.lines.next(line))
      if (!is_blank(line))
        throw InputError(
            file, 1,
            "the header line is blank (expected columns " + std::string(kExpectedColumns) + ")");
    throw InputError(file, empty);
  }
  reject_unsupported_encoding(line, file, "grasps file");
  reject_nul_bytes(line, file, 1);
  s.layout = parse_header(line, file);
}

GraspCsvReader::~GraspCsvReader() = default;

std::uint64_t GraspCsvReader::grasps_read() const { return state_->grasps_read; }

std::size_t GraspCsvReader::read(std::span<GraspRecord> block) {
  State& s = *state_;
  const std::string& file = s.file;
  std::size_t n = 0;
  const auto finish_current = [&] {
    std::swap(block[n], *s.current);
    ++n;
    ++s.grasps_read;
  };
  std::string_view line;
  while (n < block.size() && !s.done) {
    if (!s.lines.next(line)) {
      s.done = true;
      if (s.lines.read_failed())
        throw InputError(file, "read error after line " + std::to_string(s.lines.line_number()));
      if (s.current) {
        finish_current();
        s.current.reset();
      } else if (s.grasps_read == 0) {
        throw InputError(file, "no grasps: the file has a header but no contact rows");
      }
      break;
    }
    const int line_number = checked_line(s.lines.line_number(), file);
    // (reject_nul_bytes builds a path from the name: called only when there is a NUL.)
    if (!line.empty() && std::memchr(line.data(), '\0', line.size()) != nullptr)
      reject_nul_bytes(line, file, line_number);
    // A blank line is remembered and only becomes an error if data follows it.
    if (is_blank(line)) {
      if (s.first_blank_line == 0) s.first_blank_line = line_number;
      continue;
    }
    if (s.first_blank_line != 0)
      throw InputError(file, static_cast<int>(s.first_blank_line),
                       "blank line followed by more data (only trailing blank lines are allowed)");
    const RowParser row(s.layout, file, line_number, line);
    const std::string_view id = row.grasp_id();
    Contact contact;
    contact.point = Vec3(row.coordinate(kX), row.coordinate(kY), row.coordinate(kZ));
    contact.normal = row.unit_normal();
    contact.mu = row.friction(s.default_mu);
    if (!s.current || s.current->id != id) {
      const std::uint64_t hash = GraspIdRegistry::hash_of(id);
      s.start_grasp(id, hash, line_number);
      // The finished grasp goes out in the block, and the new one takes over the storage of the
      // block element it was swapped with.
      if (s.current)
        finish_current();
      else
        s.current.emplace();
      s.current->id.assign(id);
      s.current->contacts.clear();
      s.current->first_line = line_number;
      s.current_hash = hash;
    }
    if (s.current->contacts.size() >= input_limits::kMaxContactsPerGrasp)
      throw InputError(file, line_number, std::string(kColumnNames[kGrasp]),
                       "grasp " + quoted_for_message(id) + " has more than " +
                           std::to_string(input_limits::kMaxContactsPerGrasp) +
                           " contacts (the most one grasp may have; it started at line " +
                           std::to_string(s.current->first_line) + ")");
    s.current->contacts.push_back(contact);
  }
  return n;
}

std::vector<GraspRecord> parse_grasps_csv(std::istream& in, const std::string& source_name,
                                          double default_mu) {
  GraspCsvReader reader(in, source_name, default_mu);
  std::vector<GraspRecord> grasps;
  std::vector<GraspRecord> block(256);
  while (const std::size_t n = reader.read(block))
    for (std::size_t i = 0; i < n; ++i) grasps.push_back(std::move(block[i]));
  return grasps;
}

std::optional<Vec3> unit_inward_normal(const Vec3& n) {
  const double length = overflow_safe_length(n);
  if (!(length >= kMinNormalLength) || !std::isfinite(length)) return std::nullopt;
  // A normal that is already unit to rounding (as a study's result file records it, or as
  // shortest-digit output prints it) is used as given: dividing by its computed length would
  // change it in the last bit about 40% of the time, and a row of a study would then not
  // evaluate to the numbers the study wrote for it.
  if (std::abs(length - 1.0) <= kUnitLengthTolerance) return n;
  return Vec3(n / length);
}

std::vector<GraspRecord> read_grasps_csv(const std::filesystem::path& path, double default_mu) {
  std::ifstream in = open_input_file(path, "grasps file");
  return parse_grasps_csv(in, path.string(), default_mu);
}

}  // namespace gwsweep
