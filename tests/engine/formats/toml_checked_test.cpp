// toml++ itself, compiled through engine/formats/toml_checked.hpp, without gwsweep's text
// pre-check in front: the generated Unicode whitespace classifier must answer "no" for the code
// points its generator left without a branch (in Debian's toml++ 3.3.0 they reached
// TOML_UNREACHABLE inside a noexcept function: undefined behaviour, or std::terminate with our
// checks), and the parser must then report such a character as a parse error.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string_view>

#include "engine/formats/toml_checked.hpp"

namespace gwsweep {
namespace {

// The non-ASCII horizontal whitespace toml++ 3.3.0 recognises (its generator's table):
// U+00A0, U+1680, U+180E, U+2000-U+200B, U+202F, U+205F-U+2060, U+3000, U+FEFF.
bool expected_non_ascii_whitespace(char32_t c) {
  constexpr std::array<char32_t, 6> singles{U'\u00A0', U'\u1680', U'\u180E',
                                            U'\u202F', U'\u3000', U'\uFEFF'};
  if (std::find(singles.begin(), singles.end(), c) != singles.end()) return true;
  return (c >= U'\u2000' && c <= U'\u200B') || (c >= U'\u205F' && c <= U'\u2060');
}

TEST(TomlChecked, NonAsciiWhitespaceClassifierAnswersForEveryCodePoint) {
  int wrong = 0;
  for (char32_t c = 0; c <= 0x10FFFF; ++c) {
    if (c >= 0xD800 && c <= 0xDFFF) continue;  // surrogates are not code points of UTF-8 text
    if (toml::impl::is_non_ascii_horizontal_whitespace(c) != expected_non_ascii_whitespace(c)) {
      if (++wrong <= 5) ADD_FAILURE() << "U+" << std::hex << static_cast<unsigned>(c);
    }
  }
  EXPECT_EQ(wrong, 0);
}

// "x = 1" followed by a character the classifier used to fall over on: a parse error with a line.
void expect_parse_error(std::string_view text) {
  try {
    static_cast<void>(toml::parse(text, std::string_view("in.toml")));
    ADD_FAILURE() << "parsed: " << text;
  } catch (const toml::parse_error& e) {
    EXPECT_EQ(e.source().begin.line, 1u) << e.description();
  }
}

TEST(TomlChecked, CharactersTheClassifierHadNoBranchForArePlainParseErrors) {
  expect_parse_error("x = 1 \xC3\xA9\n");      // U+00E9, in the table's first child
  expect_parse_error("x = 1 \xE3\x80\x81\n");  // U+3001, beside U+3000
  expect_parse_error("x = 1 \xEF\xBB\xBE\n");  // U+FEFE, the last child
  expect_parse_error("\xC3\xA9 = 1\n");        // at the start of a line
}

}  // namespace
}  // namespace gwsweep
