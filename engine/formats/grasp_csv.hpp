#pragma once
// Reading the grasps CSV that `gwsweep eval` takes: one row per contact, rows of a grasp together.
//
//   grasp,x,y,z,nx,ny,nz[,mu]
//   tripod,40,0,0,-1,0,0
//
// - Columns in any order; the names are exact (case-sensitive); `mu` is optional; any other column
//   is an error. Fields are plain text split at commas (no quoting); spaces and tabs around a
//   field are ignored; CRLF line endings and a UTF-8 byte-order mark are accepted.
// - `grasp` is a non-empty string id; all rows of one grasp must be contiguous.
// - x,y,z: the contact point (mm, object frame, |x|,|y|,|z| <= 1e6: docs/input-limits.md);
//   nx,ny,nz: the INWARD normal (into the object), any finite nonzero length, normalised on
//   reading; mu: friction coefficient in [0, 1000]. At most 64 contacts per grasp.
// - UTF-16/32 files and lines holding a NUL byte are refused (input_file.hpp).
// - Blank lines are allowed only at the end of the file. A file without contact rows is an error.
// - A line may be at most kMaxGraspCsvLineBytes long (a header or row longer than that is an error,
//   not an allocation of whatever size the file claims).
//
// The file is read as a stream (GraspCsvReader): memory does not grow with its length except for
// 8-16 bytes per grasp that remember which grasp ids are finished (GraspIdRegistry).

#include <limits>
#include <filesystem>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "kernels/contact_models.hpp"

namespace gwsweep {

/// One grasp of the file: its id, its contacts in file order, and the line of its first row.
struct GraspRecord {
  std::string id;
  std::vector<Contact> contacts;
  int first_line = 0;
};

/// A normal shorter than this (before normalisation) has no direction: the row is rejected.
inline constexpr double kMinNormalLength = 1e-12;

/// A normal whose computed length is within this of 1 is unit to rounding and is kept as given
/// (4 ulp of 1; a normalised double vector's length is within about 2 ulp).
inline constexpr double kUnitLengthTolerance = 4 * std::numeric_limits<double>::epsilon();

/// The unit inward normal the reader makes of a row's nx,ny,nz: n / |n| (an overflow-safe length,
/// computed alike wherever n lives), n itself when already unit to rounding, or nullopt when |n| < kMinNormalLength (or n is not finite).
/// Every other source of contacts (the Python module) normalises with it, so the same numbers
/// give the same contact, bit for bit.
std::optional<Vec3> unit_inward_normal(const Vec3& n);

/// Longest line the reader accepts (header or row), in bytes without the line break.
inline constexpr std::size_t kMaxGraspCsvLineBytes = 1 << 20;

/// Reads a grasps CSV as a stream of grasps, a block at a time, checking it as it goes: the
/// first bad line in file order throws, with the file, line and field, however the file is cut
/// into blocks. A grasp id that reappears after another grasp is found without keeping the ids:
/// the reader keeps their hashes, and on a match it rereads its input from the start to find the
/// earlier row (so the message names the line it started at). An input that cannot be read again
/// (a pipe) trusts the 64-bit hash: two different ids are taken for one with a probability below
/// n^2 / 2^65 for n grasps (3e-8 for a million).
class GraspCsvReader {
 public:
  /// Reads and checks the header. `in` must outlive the reader; `source_name` is the file name
  /// used in messages. Throws InputError for a bad header (or an empty file), and
  /// std::invalid_argument if `default_mu` is not a finite number >= 0 (a caller bug).
  GraspCsvReader(std::istream& in, std::string source_name, double default_mu);
  ~GraspCsvReader();
  GraspCsvReader(const GraspCsvReader&) = delete;
  GraspCsvReader& operator=(const GraspCsvReader&) = delete;

  /// Fills block[0, n) with the next n complete grasps in file order (n <= block.size()), reusing
  /// the elements' storage, and returns n; 0 means the file is finished. Throws InputError on
  /// bad input, and for a file whose header is followed by no contact rows at all.
  std::size_t read(std::span<GraspRecord> block);

  /// Grasps returned so far.
  std::uint64_t grasps_read() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Reads the grasps CSV at `path`. Contacts without a `mu` column get `default_mu`.
/// Returns the grasps in file order (at least one, each with at least one contact).
/// Throws InputError (engine/formats/input_error.hpp) naming the file, line and field on any bad input,
/// including a file that cannot be opened. Throws std::invalid_argument if `default_mu` is not a
/// finite number >= 0 (a caller bug: options are validated before files are read).
std::vector<GraspRecord> read_grasps_csv(const std::filesystem::path& path, double default_mu);

/// As read_grasps_csv, from an open stream; `source_name` is the file name used in messages.
std::vector<GraspRecord> parse_grasps_csv(std::istream& in, const std::string& source_name,
                                          double default_mu);

}  // namespace gwsweep
