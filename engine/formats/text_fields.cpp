#include "engine/formats/text_fields.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "engine/formats/input_error.hpp"
#include "engine/formats/input_limits.hpp"

namespace gwsweep {
namespace {

// std::from_chars rejects a leading '+', which people do write ("+1.5"). Drop exactly one, but
// not when another sign follows ("+-1" stays invalid).
std::string_view without_plus_sign(std::string_view text) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '+' && text[1] != '-') text.remove_prefix(1);
  return text;
}

// Trailing characters make a text "not a number" even when the number before them overflows
// (from_chars reports where a well-formed number ends in both cases).
NumberStatus status_of(std::errc ec, const char* end, const char* expected_end) {
  if (ec == std::errc::invalid_argument || end != expected_end) return NumberStatus::not_a_number;
  if (ec == std::errc::result_out_of_range) return NumberStatus::out_of_range;
  return NumberStatus::ok;
}

}  // namespace

ParsedNumber parse_number(std::string_view text) {
  text = without_plus_sign(text);
  ParsedNumber parsed;
  if (text.empty()) return parsed;
  // from_chars is locale-independent and, in general format, rejects hexadecimal.
  const char* end = text.data() + text.size();
  const auto [ptr, ec] =
      std::from_chars(text.data(), end, parsed.value, std::chars_format::general);
  parsed.status = status_of(ec, ptr, end);
  return parsed;
}

ParsedInt parse_int(std::string_view text) {
  text = without_plus_sign(text);
  ParsedInt parsed;
  if (text.empty()) return parsed;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, parsed.value);
  parsed.status = status_of(ec, ptr, end);
  return parsed;
}

std::string_view trim_blanks(std::string_view text) {
  constexpr std::string_view kBlanks = " \t";
  const std::size_t first = text.find_first_not_of(kBlanks);
  if (first == std::string_view::npos) return {};
  const std::size_t last = text.find_last_not_of(kBlanks);
  return text.substr(first, last - first + 1);
}

std::vector<std::string_view> split_commas(std::string_view text) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    if (comma == std::string_view::npos) {
      parts.push_back(trim_blanks(text.substr(start)));
      return parts;
    }
    parts.push_back(trim_blanks(text.substr(start, comma - start)));
    start = comma + 1;
  }
}

}  // namespace gwsweep

namespace gwsweep {

std::string coordinate_problem(std::string_view text, double* value) {
  if (text.empty()) return "empty value, expected a number";
  const ParsedNumber parsed = parse_number(text);
  if (parsed.status == NumberStatus::out_of_range)
    return quoted_for_message(text) + " is out of the range of a double";
  if (parsed.status != NumberStatus::ok) return quoted_for_message(text) + " is not a number";
  if (!std::isfinite(parsed.value)) return quoted_for_message(text) + " is not finite";
  const double limit = input_limits::kMaxCoordinateMm;
  if (const std::string range = input_limits::range_problem(parsed.value, -limit, limit);
      !range.empty())
    return "coordinate " + quoted_for_message(text) + " " + range;
  *value = parsed.value;
  return {};
}

}  // namespace gwsweep
