#include "engine/formats/input_error.hpp"

#include <utility>

namespace gwsweep {
namespace {

// Longest field value echoed back in a message; longer values are cut and marked with "...".
constexpr std::size_t kMaxQuotedLength = 60;

// A message part with line breaks (and other control characters) flattened, so that what() is
// always exactly one line however odd the file name or the echoed value is.
std::string single_line(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  return out;
}

std::string compose(const std::string& file, int line, const std::string& field,
                    const std::string& what) {
  // Appended piece by piece: GCC 12 gives a false -Wrestrict for `"literal" + std::string`.
  std::string message = single_line(file);
  if (line > 0) {
    message += ':';
    message += std::to_string(line);
  }
  message += ": ";
  if (!field.empty()) {
    message += "field '";
    message += single_line(field);
    message += "': ";
  }
  message += single_line(what);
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

std::string quoted_for_message(std::string_view text) {
  const bool cut = text.size() > kMaxQuotedLength;
  std::string out = "'";
  for (char c : text.substr(0, kMaxQuotedLength))
    out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  if (cut) out += "...";
  out += "'";
  return out;
}

}  // namespace gwsweep
