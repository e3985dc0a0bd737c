#include "engine/formats/input_error.hpp"

#include <cstdio>
#include <utility>

#include "table/utf8.hpp"

namespace gwsweep {
namespace {

// Longest piece of an input echoed back in a message, in characters; longer pieces are cut and
// marked with "..." and their full length, so that one bad field cannot flood the terminal.
constexpr std::size_t kMaxQuotedChars = 60;

// The length of the valid UTF-8 sequence that starts text[i], or 0 when the bytes there are not
// one (a stray continuation byte, an overlong form, a truncated sequence...).
std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto lead = static_cast<unsigned char>(text[i]);
  std::size_t n = 0;
  if (lead < 0x80)
    n = 1;
  else if (lead >= 0xC2 && lead <= 0xDF)
    n = 2;
  else if (lead >= 0xE0 && lead <= 0xEF)
    n = 3;
  else if (lead >= 0xF0 && lead <= 0xF4)
    n = 4;
  if (n == 0 || i + n > text.size()) return 0;
  return is_valid_utf8(text.substr(i, n)) ? n : 0;
}

void append_hex_escape(std::string& out, unsigned char byte) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "\\x%02X", byte);
  out += buffer;
}

// Appends `text` with every byte that could disturb a terminal or a one-line log escaped as \xNN:
// C0 controls (NUL, ESC, line breaks...), DEL, C1 controls (U+0080 to U+009F, which some
// terminals obey too) and bytes that are not valid UTF-8. Stops after `max_chars` characters;
// returns whether the text was cut.
bool append_escaped(std::string& out, std::string_view text, std::size_t max_chars) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size(); ++chars) {
    if (chars == max_chars) return true;
    const std::size_t n = utf8_sequence_length(text, i);
    const auto byte = static_cast<unsigned char>(text[i]);
    const bool c1_control =
        n == 2 && byte == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0;
    if (n == 0 || byte < 0x20 || byte == 0x7F || c1_control) {
      // One escape per byte of a bad or control sequence keeps every byte visible.
      const std::size_t bytes = n == 0 ? 1 : n;
      for (std::size_t k = 0; k < bytes; ++k)
        append_hex_escape(out, static_cast<unsigned char>(text[i + k]));
      i += bytes;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  return false;
}

std::string compose(const std::string& file, int line, const std::string& field,
                    const std::string& what) {
  // Appended piece by piece: GCC 12 gives a false -Wrestrict for `"literal" + std::string`.
  std::string message = escaped_for_message(file);
  if (line > 0) {
    message += ':';
    message += std::to_string(line);
  }
  message += ": ";
  if (!field.empty()) {
    // A field is often a name read from the file (a CSV header): escaped and cut like a value.
    message += "field ";
    message += quoted_for_message(field);
    message += ": ";
  }
  message += escaped_for_message(what);
  return message;
}

}  // namespace

InputError::InputError(std::string file, std::string what)
    : InputError(std::move(file), 0, std::string(), std::move(what)) {}

InputError::InputError(std::string file, int line, std::string what)
    : InputError(std::move(file), line, std::string(), std::move(what)) {}

InputError::InputError(std::string file, int line, std::string field, std::string what)
    : std::runtime_error(compose(file, line, field, what)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)) {}

std::string escaped_for_message(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  append_escaped(out, text, text.size());
  return out;
}

std::string quoted_for_message(std::string_view text) {
  std::string out = "'";
  const bool cut = append_escaped(out, text, kMaxQuotedChars);
  out += '\'';
  if (cut) {
    // The quote closes before the marker so the cut is not mistaken for the value's own dots.
    out.insert(out.size() - 1, "...");
    out += " (";
    out += std::to_string(text.size());
    out += " bytes)";
  }
  return out;
}

}  // namespace gwsweep
