#pragma once
// A small JSON writer for the data blocks of gwsweep's HTML pages (viz/html_page.hpp).
//
// - Finite numbers are written in their shortest form that reads back to the same double
//   (std::to_chars), so a page shows exactly the values the program computed.
// - +inf and -inf are written as the strings "inf" and "-inf" (JSON has no infinity); the page
//   scripts turn them back into Infinity. NaN is refused (std::invalid_argument): no page may
//   show a NaN.
// - In strings, '<', '>' and '&' are written as \u escapes, so the text "</script>" can never
//   appear in the output and end the <script> element that holds it.

#include <string>
#include <string_view>
#include <vector>

namespace gwsweep::viz {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  /// The key of the next member (inside an object only).
  JsonWriter& key(std::string_view name);
  JsonWriter& value(double number);
  JsonWriter& value(int number) { return value(static_cast<long long>(number)); }
  JsonWriter& value(long long number);
  JsonWriter& value(std::size_t number) { return value(static_cast<long long>(number)); }
  JsonWriter& value(bool flag);
  JsonWriter& value(std::string_view text);
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  JsonWriter& null();
  /// `json`, a complete value written by another JsonWriter (so it keeps every rule above), as
  /// the next value: one page's data can hold another's (the report holds GWS scenes).
  JsonWriter& raw(std::string_view json);
  /// Shorthand for key(name).value(v).
  template <typename T>
  JsonWriter& member(std::string_view name, const T& v) {
    key(name);
    return value(v);
  }

  /// The text written so far (complete once every object and array is closed).
  const std::string& text() const { return out_; }

 private:
  void before_value();
  std::string out_;
  std::vector<bool> first_;  // per open container: no member written yet
  bool after_key_ = false;
};

/// `text` as a JSON string literal, quotes included, with the escapes described above.
std::string json_string(std::string_view text);

/// The shortest decimal text that reads back as `number` (finite only).
std::string shortest_number(double number);

}  // namespace gwsweep::viz
