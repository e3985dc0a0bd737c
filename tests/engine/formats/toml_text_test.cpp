// TOML text before and inside toml++ (hardening item 6): malformed input that reaches toml++
// 3.3.0's assertions or unreachable branches, invalid UTF-8, non-ASCII characters outside strings
// and UTF-16 files all give one InputError naming the file and the line, never a crash. The
// sanitizer build of CI runs these same tests under UBSan.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/formats/input_error.hpp"
#include "engine/formats/toml_fields.hpp"

namespace gwsweep {
namespace {

const std::filesystem::path kSource = "in.toml";

// The message of parsing `text`; fails the test when it parses.
std::string parse_error(const std::string& text) {
  try {
    static_cast<void>(parse_toml_text(text, kSource));
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "parsed without an error";
  return "";
}

TEST(TomlText, ThreeBytesReachingAnUnreachableBranchAreRefusedWithTheirPosition) {
  // EF BB BE is U+FEFE, whose whitespace test in toml++ 3.3.0 falls into TOML_UNREACHABLE.
  EXPECT_EQ(parse_error("\xEF\xBB\xBE"),
            "in.toml:1: column 1: character U+FEFE outside a quoted string or comment (TOML "
            "allows non-ASCII characters only inside quotes and comments)");
}

// Found by the object_toml fuzzer (fuzz/findings/object_toml/): NUL and 0x03 after a number led
// toml++ into a check inside a noexcept function, i.e. std::terminate.
TEST(TomlText, ControlCharactersAreRefusedBeforeTheParser) {
  EXPECT_EQ(parse_error(std::string("mass_g = 100B\0\0\x03\"x\"\n", 19)),
            "in.toml:1: column 14: control character 0x00 (TOML allows only tab, LF and CR)");
  EXPECT_EQ(parse_error("a = \"x\x7fy\"\n"),
            "in.toml:1: column 7: control character 0x7F (TOML allows only tab, LF and CR)");
  EXPECT_NE(parse_error("# tab\there\r\nb = \x01\n").find("control character 0x01"),
            std::string::npos);
  // Found by the study_toml fuzzer: a quote glued to a number is not a string start for toml++,
  // which scans the non-ASCII character after it as part of the bad value.
  EXPECT_NE(parse_error("x =0\"ab\xD1\x90\"\n").find("character U+0450 outside a quoted string"),
            std::string::npos);
  // A NUL inside a string (it used to reach toml++ and be its "invalid TOML").
  EXPECT_EQ(parse_error(std::string("x = \"\0\"", 7)),
            "in.toml:1: column 6: control character 0x00 (TOML allows only tab, LF and CR)");
}

TEST(TomlText, TableHeaderWithoutKeyIsAClearErrorNotAnAssumption) {
  EXPECT_EQ(parse_error("[="),
            "in.toml:1: invalid TOML: malformed key, table header, array or inline table (a "
            "misplaced '=', ',', ']' or '}'?)");
}

TEST(TomlText, BraceInsideAnArrayIsAClearErrorNotAnAssumption) {
  EXPECT_EQ(parse_error("a = 1\nb = 2\nx = [},]\n"),
            "in.toml:3: invalid TOML: malformed key, table header, array or inline table (a "
            "misplaced '=', ',', ']' or '}'?)");
}

TEST(TomlText, TheLineOfAFailedCheckIsFoundInALongerFile) {
  std::string text;
  for (int i = 0; i < 40; ++i) text += "k" + std::to_string(i) + " = " + std::to_string(i) + "\n";
  text += "[t]\ny = \"\"\"a\nb\"\"\"\n[=\nz = 1\n";
  EXPECT_EQ(parse_error(text).substr(0, 12), "in.toml:44: ");
}

TEST(TomlText, OtherMalformedInputsGiveOneLineErrorsWithALine) {
  for (const std::string& text : std::vector<std::string>{
           "[[=", "[a.=]", "x = {=}", "x = [,]", "x = {a=1,}", "x = [1,,]", "x = ]", "x = }",
           "x = [[}]]", "a.=1", "x = \"\"\"\\", "x = '''", "x = \"abc\ny = 1", "=", "[a]\n[a]",
           "x = 1979-05-27T", "x = 0x", "x = +", "x = nan1"}) {
    SCOPED_TRACE(text);
    const std::string what = parse_error(text);
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(what.rfind("in.toml:", 0), 0u) << what;
    EXPECT_NE(what.find("invalid TOML"), std::string::npos) << what;
  }
}

TEST(TomlText, NonAsciiOutsideStringsIsRefusedAtItsLineAndColumn) {
  EXPECT_EQ(parse_error("a = 1\nx = 1 \xC3\xA9\n"),
            "in.toml:2: column 7: character U+00E9 outside a quoted string or comment (TOML "
            "allows non-ASCII characters only inside quotes and comments)");
  EXPECT_NE(parse_error("\xC3\xA9 = 1").find("in.toml:1: column 1: character U+00E9"),
            std::string::npos);
}

TEST(TomlText, NonAsciiInStringsAndCommentsIsAccepted) {
  const toml::table t = parse_toml_text(
      "# r\xC3\xA9sum\xC3\xA9 \xEF\xBB\xBE\n"
      "a = \"\xC3\xA9\\\"\xEF\xBB\xBE\"\n"
      "b = '\xEF\xBB\xBE'\n"
      "\"\xC3\xA9\" = 1\n"
      "c = \"\"\"\n\xC3\xA9\"\"\xEF\xBB\xBE\"\"\"\"\"\n"
      "d = '''\xEF\xBB\xBE'''\n",
      kSource);
  EXPECT_EQ(t["a"].value<std::string>(), "\xC3\xA9\"\xEF\xBB\xBE");
  EXPECT_EQ(t["b"].value<std::string>(), "\xEF\xBB\xBE");
  EXPECT_EQ(t["\xC3\xA9"].value<int64_t>(), 1);
  EXPECT_EQ(t["c"].value<std::string>(), "\xC3\xA9\"\"\xEF\xBB\xBE\"\"");
  EXPECT_EQ(t["d"].value<std::string>(), "\xEF\xBB\xBE");
}

TEST(TomlText, NonAsciiAfterABackslashInAMultiLineStringIsRefused) {
  EXPECT_NE(parse_error("x = \"\"\"a\\\n  \xEF\xBB\xBE\"\"\"")
                .find("in.toml:2: column 3: character "
                      "U+FEFE right after a line-ending "
                      "backslash"),
            std::string::npos);
  EXPECT_NE(parse_error("x = \"\"\"\\\xC3\xA9\"\"\"")
                .find("in.toml:1: column 9: character U+00E9 "
                      "after a backslash"),
            std::string::npos);
  // An ASCII character first is fine.
  EXPECT_EQ(
      parse_toml_text("x = \"\"\"a\\\n  b\xEF\xBB\xBE\"\"\"", kSource)["x"].value<std::string>(),
      "ab\xEF\xBB\xBE");
}

TEST(TomlText, InvalidUtf8IsRefusedWithLineAndColumn) {
  EXPECT_EQ(parse_error("a = 1\nb = \"x\xFFy\"\n"),
            "in.toml:2: column 7: byte 0xFF is not valid UTF-8 (TOML files must be UTF-8)");
  EXPECT_NE(parse_error("a = \"\xED\xA0\x80\"").find("byte 0xED is not valid UTF-8"),
            std::string::npos);  // a surrogate
}

TEST(TomlText, Utf16IsRefusedByItsByteOrderMark) {
  EXPECT_EQ(parse_error(std::string("\xFF\xFE"
                                    "a\0=\0"
                                    "1\0",
                                    8)),
            "in.toml: TOML file is UTF-16 (byte-order mark FF FE): UTF-16 is not supported, save "
            "it as UTF-8");
  EXPECT_NE(parse_error(std::string("\xFE\xFF\0a", 4)).find("UTF-16 (byte-order mark FE FF)"),
            std::string::npos);
}

TEST(TomlText, Utf8ByteOrderMarkIsAccepted) {
  EXPECT_EQ(parse_toml_text("\xEF\xBB\xBFx = 1\n", kSource)["x"].value<int64_t>(), 1);
}

}  // namespace
}  // namespace gwsweep
