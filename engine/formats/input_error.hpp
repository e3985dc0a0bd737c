#pragma once
// The one exception type for bad user input files. The input layer validates and throws it; the
// CLI catches it at the boundary and prints its message as one line (STYLE.md point 3).

#include <stdexcept>
#include <string>
#include <string_view>

namespace gwsweep {

/// Bad data in an input file. what() is exactly one line:
///   `FILE:LINE: field 'NAME': WHAT`  when a field of a line is wrong,
///   `FILE:LINE: WHAT`                when a whole line is wrong,
///   `FILE: WHAT`                     when no single line is to blame (empty file, cannot open).
/// Line numbers are 1-based; line() is 0 and field() empty where they do not apply.
/// Control bytes and invalid UTF-8 in any part are escaped (escaped_for_message), so the message
/// stays on one line and nothing in it reaches the terminal as a control sequence; the field is
/// quoted and cut like an echoed value (quoted_for_message), since it is often a name read from
/// the file.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string what);
  InputError(std::string file, int line, std::string what);
  InputError(std::string file, int line, std::string field, std::string what);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  int line_ = 0;
  std::string field_;
};

/// `text` quoted for an error message, the one way every reader echoes input back: in single
/// quotes, escaped as escaped_for_message does, and cut after 60 characters with "..." and the
/// full length in bytes (`'abcd...' (10485760 bytes)`), so one bad field cannot flood the terminal.
std::string quoted_for_message(std::string_view text);

/// `text` with every byte that could disturb a terminal or a one-line message shown as \xNN:
/// control characters (NUL, ESC, CR, LF, ...), DEL, C1 controls and bytes that are not valid
/// UTF-8. Printable UTF-8 passes unchanged; nothing is cut.
std::string escaped_for_message(std::string_view text);

}  // namespace gwsweep
