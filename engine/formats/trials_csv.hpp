#pragma once
// Recorded trials of a human-subject experiment (CSV): one row per finger per trial.
//
//   trial,finger,mx,my,mz,subject,condition,block,position_in_block,disturbance
//   S01_01,thumb,-43.1,0.0,-8.3,S01,blocked,1,1,D1
//
// - The required columns `trial,finger,mx,my,mz` (exact, case-sensitive names) may come in any
//   order; every other column is a *factor* of the experiment, kept as text (integers too) and
//   carried to the output as a column of the same name. Column names are non-empty, made of
//   [A-Za-z0-9_], and unique even ignoring case. A factor may not take a name the output already
//   uses (sample, grid_point, trial, force_closure, q_eps, q_eps_signed, n_facets, status,
//   q_w_applied, anything starting with q_w_, grid_, mu_, contact_, normal_ or marker_), nor
//   differ only in case from such a name or from a required column (output readers such as DuckDB
//   fold case).
// - mx,my,mz: the finger's marker, mm, object frame; finite numbers (parse_number,
//   engine/formats/text_fields.hpp). trial, finger and factor values: non-empty text.
// - The rows of one trial are contiguous, name each finger once, and repeat the same factor
//   values. The first trial fixes the fingers: every trial has exactly those, in any row order
//   (the reader puts them in the first trial's order).
// - As in the marker CSV: blank lines and lines starting with '#' are skipped anywhere; fields
//   are split at commas and trimmed of spaces and tabs; quoting is not supported; CRLF line
//   endings and a UTF-8 byte-order mark are accepted.
// - Limits (beyond them, an InputError): kMaxTrialRows data rows, kMaxTrialColumns columns,
//   kMaxTrialFingers fingers per trial, kMaxTrialFieldBytes bytes per field (after trimming),
//   kMaxTrialLineBytes bytes per non-comment line.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "kernels/wrench.hpp"

namespace gwsweep {

inline constexpr long kMaxTrialRows = 1'000'000;
inline constexpr std::size_t kMaxTrialColumns = 64;
inline constexpr std::size_t kMaxTrialFingers = 16;
inline constexpr std::size_t kMaxTrialFieldBytes = 256;
inline constexpr std::size_t kMaxTrialLineBytes = 64 * 1024;

struct TrialFinger {
  std::string finger;
  Vec3 marker = Vec3::Zero();  ///< mm
  long line = 0;               ///< 1-based line in the file
};

struct TrialRecord {
  std::string id;                    ///< the trial column
  std::vector<std::string> factors;  ///< one value per TrialsFile::factor_names, in that order
  std::vector<TrialFinger> fingers;  ///< in the order of TrialsFile::fingers (NOT file order)
  long first_line = 0;               ///< line of the trial's first row
};

struct TrialsFile {
  std::filesystem::path path;
  std::vector<std::string> factor_names;  ///< header order
  std::vector<std::string> fingers;  ///< the finger names of the first trial, in its file order
  std::vector<TrialRecord> trials;   ///< file order

  /// Index of a factor by name (exact), or -1.
  int factor_index(std::string_view name) const;
};

/// Reads and validates a trials file. Throws InputError (engine/formats/input_error.hpp), one line
/// `FILE:LINE: field 'NAME': problem`, when the file cannot be read or is empty; the header lacks
/// or repeats a column, has a badly formed or reserved column name, or too many columns; a row has
/// too few or too many fields; a trial id, finger or factor value is empty or too long; a
/// coordinate is not a number or not finite; a trial's rows are not contiguous; a finger appears
/// twice in a trial, a trial lacks a finger of the first trial or has one the first trial lacks,
/// or has too many; a factor changes within a trial; there are too many rows or none. Text echoed
/// from the file is cut to 40 characters with control bytes shown as '?'.
TrialsFile read_trials_csv(const std::filesystem::path& path);

/// Checks that `factor` is a factor column of `file` and that every trial's value of it is one of
/// `allowed` (e.g. the object's disturbance set names). Throws InputError naming the file, the
/// offending trial's first line and the column.
void require_factor_values(const TrialsFile& file, const std::string& factor,
                           const std::vector<std::string>& allowed);

}  // namespace gwsweep
