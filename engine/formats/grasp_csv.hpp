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
// - x,y,z: the contact point (mm, object frame); nx,ny,nz: the INWARD normal (into the object),
//   any finite nonzero length, normalised on reading; mu: friction coefficient, finite and >= 0.
// - Blank lines are allowed only at the end of the file. A file without contact rows is an error.

#include <filesystem>
#include <iosfwd>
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
