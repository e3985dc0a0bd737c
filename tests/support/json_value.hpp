#pragma once
// A small JSON parser for tests: enough to read what tests/support/duckdb_reader/read_parquet.mjs
// prints. Numbers keep their text, so a double compares exactly after std::strtod.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gwsweep::test {

struct JsonValue {
  enum class Kind { null, boolean, number, string, array, object };
  Kind kind = Kind::null;
  bool boolean = false;
  std::string text;  ///< a string's value, or a number's digits as written
  std::vector<JsonValue> items;
  std::map<std::string, JsonValue> members;

  bool is_null() const { return kind == Kind::null; }

  /// Object member `key`; throws std::out_of_range naming it when absent.
  const JsonValue& operator[](const std::string& key) const {
    if (kind != Kind::object) throw std::out_of_range("JSON: not an object, looking for " + key);
    const auto it = members.find(key);
    if (it == members.end()) throw std::out_of_range("JSON: no member " + key);
    return it->second;
  }
  /// Array item `i`; throws std::out_of_range when absent.
  const JsonValue& operator[](std::size_t i) const { return items.at(i); }
  std::size_t size() const { return kind == Kind::object ? members.size() : items.size(); }

  /// A number, or a string DuckDB uses for a number ("Infinity", a BIGINT's digits).
  double as_double() const {
    if (text == "Infinity") return HUGE_VAL;
    if (text == "-Infinity") return -HUGE_VAL;
    return std::strtod(text.c_str(), nullptr);
  }
  std::int64_t as_int64() const { return std::strtoll(text.c_str(), nullptr, 10); }
  const std::string& as_string() const { return text; }
};

namespace detail {

class JsonParser {
 public:
  explicit JsonParser(std::string_view input) : in_(input) {}

  JsonValue parse_document() {
    JsonValue value = parse_value();
    skip_space();
    if (pos_ != in_.size()) fail("trailing characters");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(pos_));
  }
  void skip_space() {
    while (pos_ < in_.size() &&
           (in_[pos_] == ' ' || in_[pos_] == '\n' || in_[pos_] == '\r' || in_[pos_] == '\t')) {
      ++pos_;
    }
  }
  bool consume(std::string_view token) {
    if (in_.substr(pos_, token.size()) != token) return false;
    pos_ += token.size();
    return true;
  }
  void expect(char c) {
    skip_space();
    if (pos_ >= in_.size() || in_[pos_] != c) fail(std::string("expected '") + c + "'");
    ++pos_;
  }

  JsonValue parse_value() {
    skip_space();
    if (pos_ >= in_.size()) fail("unexpected end");
    JsonValue v;
    const char c = in_[pos_];
    if (c == '{') {
      v.kind = JsonValue::Kind::object;
      ++pos_;
      skip_space();
      if (consume("}")) return v;
      do {
        skip_space();
        std::string key = parse_string();
        expect(':');
        v.members[key] = parse_value();
        skip_space();
      } while (consume(","));
      expect('}');
    } else if (c == '[') {
      v.kind = JsonValue::Kind::array;
      ++pos_;
      skip_space();
      if (consume("]")) return v;
      do {
        v.items.push_back(parse_value());
        skip_space();
      } while (consume(","));
      expect(']');
    } else if (c == '"') {
      v.kind = JsonValue::Kind::string;
      v.text = parse_string();
    } else if (consume("true")) {
      v.kind = JsonValue::Kind::boolean;
      v.boolean = true;
    } else if (consume("false")) {
      v.kind = JsonValue::Kind::boolean;
    } else if (consume("null")) {
    } else {
      v.kind = JsonValue::Kind::number;
      const std::size_t start = pos_;
      while (pos_ < in_.size() &&
             std::string_view("+-0123456789.eE").find(in_[pos_]) != std::string_view::npos) {
        ++pos_;
      }
      if (pos_ == start) fail("unexpected character");
      v.text = std::string(in_.substr(start, pos_ - start));
    }
    return v;
  }

  std::string parse_string() {
    if (pos_ >= in_.size() || in_[pos_] != '"') fail("expected a string");
    ++pos_;
    std::string out;
    while (true) {
      if (pos_ >= in_.size()) fail("unterminated string");
      const char c = in_[pos_++];
      if (c == '"') return out;
      if (c != '\\') {
        out.push_back(c);
        continue;
      }
      if (pos_ >= in_.size()) fail("unterminated escape");
      const char e = in_[pos_++];
      switch (e) {
        case '"':
          out.push_back('"');
          break;
        case '\\':
          out.push_back('\\');
          break;
        case '/':
          out.push_back('/');
          break;
        case 'b':
          out.push_back('\b');
          break;
        case 'f':
          out.push_back('\f');
          break;
        case 'n':
          out.push_back('\n');
          break;
        case 'r':
          out.push_back('\r');
          break;
        case 't':
          out.push_back('\t');
          break;
        case 'u':
          append_utf8(out, parse_code_point());
          break;
        default:
          fail("bad escape");
      }
    }
  }

  std::uint32_t parse_hex4() {
    if (pos_ + 4 > in_.size()) fail("short \\u escape");
    const std::string hex(in_.substr(pos_, 4));
    pos_ += 4;
    return static_cast<std::uint32_t>(std::stoul(hex, nullptr, 16));
  }

  // \uXXXX, joining a UTF-16 surrogate pair into one code point.
  std::uint32_t parse_code_point() {
    const std::uint32_t first = parse_hex4();
    if (first < 0xD800 || first > 0xDBFF) return first;
    if (!consume("\\u")) fail("lone surrogate");
    const std::uint32_t second = parse_hex4();
    return 0x10000 + ((first - 0xD800) << 10) + (second - 0xDC00);
  }

  static void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
      out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
      out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
  }

  std::string_view in_;
  std::size_t pos_ = 0;
};

}  // namespace detail

/// Parses one JSON document; throws std::runtime_error with the offset on malformed input.
inline JsonValue parse_json(std::string_view input) {
  return detail::JsonParser(input).parse_document();
}

}  // namespace gwsweep::test
