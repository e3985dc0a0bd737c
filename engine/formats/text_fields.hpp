#pragma once
// Strict, locale-independent parsing of the small text fields that input files and command-line
// options are made of: numbers, and comma-separated lists.

#include <string>
#include <string_view>
#include <vector>

namespace gwsweep {

enum class NumberStatus {
  ok,            ///< the whole text is one number (possibly inf or nan: callers check finiteness)
  not_a_number,  ///< empty, trailing characters, or not a number at all
  out_of_range,  ///< a number too large (or too small) for a double
};

struct ParsedNumber {
  NumberStatus status = NumberStatus::not_a_number;
  double value = 0.0;
};

/// Parses `text` as one decimal floating-point number that uses all of it: an optional sign,
/// digits with an optional point and exponent, or inf/infinity/nan (any case). No surrounding
/// spaces, no hexadecimal, independent of the C locale. Never throws.
ParsedNumber parse_number(std::string_view text);

/// Parses `text` as one decimal integer (optional sign) that uses all of it. Values outside int
/// give NumberStatus::out_of_range. Never throws.
struct ParsedInt {
  NumberStatus status = NumberStatus::not_a_number;
  int value = 0;
};
ParsedInt parse_int(std::string_view text);

/// `text` without leading and trailing spaces and tabs.
std::string_view trim_blanks(std::string_view text);

/// The comma-separated parts of `text`, each trimmed of spaces and tabs. An empty text gives one
/// empty part; "a,,b" gives three parts. The views point into `text`.
std::vector<std::string_view> split_commas(std::string_view text);

}  // namespace gwsweep

namespace gwsweep {

/// What is wrong with `text` as a coordinate of a CSV file ("" when nothing; the value through
/// `value`): empty, not a number, out of the range of a double, not finite, or beyond
/// +-input_limits::kMaxCoordinateMm. The text is quoted with quoted_for_message.
std::string coordinate_problem(std::string_view text, double* value);

}  // namespace gwsweep
