#pragma once
// Recorded fingertip markers (CSV): header `grasp,finger,mx,my,mz` (columns in any order, no
// others), one marker (mm, object frame) per row, the rows of one grasp contiguous.
// Unlike the grasps CSV, blank lines and lines starting with '#' are skipped anywhere (so example
// files can say where their numbers come from). Otherwise as there: fields are split at commas
// and trimmed of spaces and tabs, quoting is not supported, numbers are parsed by parse_number
// (engine/formats/text_fields.hpp) and must be finite, CRLF endings and a UTF-8 byte-order mark are
// accepted.

#include <filesystem>
#include <string>
#include <vector>

#include "kernels/wrench.hpp"

namespace gwsweep {

struct MarkerRecord {
  std::string finger;
  Vec3 marker = Vec3::Zero();  ///< mm
  long line = 0;               ///< 1-based line in the file
};

struct MarkerGraspRecord {
  std::string grasp;
  std::vector<MarkerRecord> markers;  ///< in file order
};

struct MarkerFile {
  std::filesystem::path path;
  std::vector<MarkerGraspRecord> grasps;  ///< in file order
};

/// Reads and validates a marker file. Throws InputError (engine/formats/input_error.hpp), one line
/// `FILE:LINE: field 'NAME': problem`, when the file cannot be read, the header lacks, repeats
/// or adds a column, a row has too few or too many fields, a grasp or finger name is empty, a
/// coordinate is not a number or not finite, a grasp's rows are not contiguous, a finger appears
/// twice in one grasp, or there is no row.
MarkerFile read_marker_csv(const std::filesystem::path& path);

}  // namespace gwsweep
