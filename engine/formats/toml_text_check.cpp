#include "engine/formats/toml_text_check.hpp"

#include <climits>
#include <cstdio>
#include <string>

#include "engine/formats/input_error.hpp"
#include "engine/formats/input_file.hpp"
#include "table/utf8.hpp"

namespace gwsweep {
namespace {

bool is_ascii(char c) { return static_cast<unsigned char>(c) < 0x80; }
bool is_toml_whitespace_or_newline(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

// Walks the text as TOML's lexer does at the level that matters here: strings, comments and
// everything else. Positions are counted in lines and characters for the messages.
class TomlTextScanner {
 public:
  TomlTextScanner(std::string_view text, const std::filesystem::path& source)
      : text_(text), source_(source) {}

  void run() {
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '#') {
        skip_comment();
      } else if ((c == '"' || c == '\'') && can_start_string()) {
        if (!skip_string(c)) return;  // toml++ reports that one itself
      } else if (!is_ascii(c)) {
        fail("character " + code_point_name() +
             " outside a quoted string or comment (TOML allows non-ASCII characters only "
             "inside quotes and comments)");
      } else {
        advance();
      }
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_.string(), line_ > INT_MAX ? INT_MAX : static_cast<int>(line_),
                     "column " + std::to_string(column_) + ": " + what);
  }

  // U+XXXX of the (valid UTF-8) character at i_.
  std::string code_point_name() const {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text_[i_ + k]); };
    const unsigned char lead = byte(0);
    char32_t cp = 0;
    if (lead < 0xE0)
      cp = (lead & 0x1Fu) << 6 | (byte(1) & 0x3Fu);
    else if (lead < 0xF0)
      cp = (lead & 0x0Fu) << 12 | (byte(1) & 0x3Fu) << 6 | (byte(2) & 0x3Fu);
    else
      cp = (lead & 0x07u) << 18 | (byte(1) & 0x3Fu) << 12 | (byte(2) & 0x3Fu) << 6 |
           (byte(3) & 0x3Fu);
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "U+%04X", static_cast<unsigned>(cp));
    return buffer;
  }

  // Whether a quote here starts a string for toml++ too: after a blank, a line start, or one of
  // = [ { , . (a value, an array or table item, a dotted key). A quote right after anything else
  // (`x =0"...`) is part of a malformed value, which toml++ 3.3.0 scans on past the quote while
  // classifying each character, some of them with functions that reach TOML_UNREACHABLE inside
  // noexcept code (std::terminate; found by the study fuzzer): such text is then checked as
  // outside a string.
  bool can_start_string() const {
    if (i_ == 0) return true;
    const char before = text_[i_ - 1];
    return before == ' ' || before == '\t' || before == '\n' || before == '\r' || before == '=' ||
           before == '[' || before == '{' || before == ',' || before == '.';
  }

  bool at(std::string_view token) const { return text_.substr(i_, token.size()) == token; }

  // Moves past one character (all bytes of a UTF-8 sequence), keeping line and column.
  void advance() {
    if (text_[i_] == '\n') {
      ++line_;
      column_ = 1;
      ++i_;
      return;
    }
    ++i_;
    while (i_ < text_.size() && (static_cast<unsigned char>(text_[i_]) & 0xC0) == 0x80) ++i_;
    ++column_;
  }

  void skip_comment() {
    while (i_ < text_.size() && text_[i_] != '\n') advance();
  }

  // Skips a string starting at its opening quote; false where the string runs into a line break
  // that toml++ reports as an error itself.
  bool skip_string(char quote) {
    const std::string triple(3, quote);
    const bool multi_line = at(triple);
    const bool basic = quote == '"';
    for (int k = 0; k < (multi_line ? 3 : 1); ++k) advance();
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (multi_line && at(triple)) {
        // Up to two more quotes belong to the string's content ("""a"""""): all are its end.
        for (int k = 0; k < 3; ++k) advance();
        for (int k = 0; k < 2 && i_ < text_.size() && text_[i_] == quote; ++k) advance();
        return true;
      }
      if (!multi_line && c == quote) {
        advance();
        return true;
      }
      if (!multi_line && c == '\n') return false;
      if (basic && c == '\\') {
        advance();
        if (multi_line) check_after_backslash();
        if (i_ < text_.size()) advance();
        continue;
      }
      advance();
    }
    return false;  // unterminated at the end of the text: toml++ says so
  }

  // In a multi-line basic string toml++ 3.3.0 asks whether the character after a backslash, and
  // after the whitespace of a line-ending backslash, is whitespace: undefined for many non-ASCII
  // characters.
  void check_after_backslash() {
    if (i_ < text_.size() && is_toml_whitespace_or_newline(text_[i_])) {
      while (i_ + 1 < text_.size() && is_toml_whitespace_or_newline(text_[i_ + 1])) advance();
      if (i_ + 1 < text_.size() && !is_ascii(text_[i_ + 1])) {
        advance();
        fail("character " + code_point_name() +
             " right after a line-ending backslash in a multi-line string: not supported by the "
             "TOML parser, start the continued text with an ASCII character");
      }
      return;
    }
    if (i_ < text_.size() && !is_ascii(text_[i_]))
      fail("character " + code_point_name() +
           " after a backslash is not a valid escape in a multi-line string");
  }

  std::string_view text_;
  const std::filesystem::path& source_;
  std::size_t i_ = 0;
  long line_ = 1;
  long column_ = 1;
};

// Line and column (in characters) of byte `offset`.
std::pair<long, long> position_of(std::string_view text, std::size_t offset) {
  long line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++column;
    }
  }
  return {line, column};
}

}  // namespace

void check_toml_text(std::string_view text, const std::filesystem::path& source) {
  reject_unsupported_encoding(text, source, "TOML file");
  const std::size_t bad = find_invalid_utf8(text);
  if (bad != text.size()) {
    const auto [line, column] = position_of(text, bad);
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[bad]));
    throw InputError(source.string(), line > INT_MAX ? INT_MAX : static_cast<int>(line),
                     "column " + std::to_string(column) + ": byte " + byte +
                         " is not valid UTF-8 (TOML files must be UTF-8)");
  }
  // TOML 1.0 allows no control character but tab, LF and CR anywhere (not in strings nor
  // comments either). Refused here because toml++ 3.3.0 can reach a check inside a noexcept
  // function on them (found by the object_toml fuzzer: NUL and 0x03 after a number).
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
      const auto [line, column] = position_of(text, i);
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02X", c);
      throw InputError(source.string(), line > INT_MAX ? INT_MAX : static_cast<int>(line),
                       "column " + std::to_string(column) + ": control character " + byte +
                           " (TOML allows only tab, LF and CR)");
    }
  }
  TomlTextScanner(without_utf8_bom(text), source).run();
}

}  // namespace gwsweep
