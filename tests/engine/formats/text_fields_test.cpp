// Strict number parsing and comma splitting, shared by the CSV reader and the CLI options.

#include "engine/formats/text_fields.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace gwsweep {
namespace {

double ok_number(std::string_view text) {
  const ParsedNumber parsed = parse_number(text);
  EXPECT_EQ(parsed.status, NumberStatus::ok) << text;
  return parsed.value;
}

TEST(ParseNumber, AcceptsDecimalForms) {
  EXPECT_EQ(ok_number("1"), 1.0);
  EXPECT_EQ(ok_number("-1.5"), -1.5);
  EXPECT_EQ(ok_number("+1.5"), 1.5);
  EXPECT_EQ(ok_number(".5"), 0.5);
  EXPECT_EQ(ok_number("5."), 5.0);
  EXPECT_EQ(ok_number("1.25e-3"), 1.25e-3);
  EXPECT_EQ(ok_number("1E3"), 1000.0);
  EXPECT_EQ(ok_number("0.10000000000000001"), 0.1);
}

TEST(ParseNumber, ReportsNonFiniteValuesAsNumbers) {
  EXPECT_TRUE(std::isinf(ok_number("inf")));
  EXPECT_TRUE(std::isinf(ok_number("-Infinity")));
  EXPECT_TRUE(std::isnan(ok_number("nan")));
  EXPECT_TRUE(std::isnan(ok_number("NaN")));
}

TEST(ParseNumber, RejectsAnythingElse) {
  for (std::string_view text : {"", " ", " 1", "1 ", "1,5", "abc", "1.5x", "0x10", "--1", "+-1",
                                "++1", "+", "-", "e5", "1e", "1..2"})
    EXPECT_EQ(parse_number(text).status, NumberStatus::not_a_number) << "'" << text << "'";
}

TEST(ParseNumber, ReportsOverflow) {
  EXPECT_EQ(parse_number("1e400").status, NumberStatus::out_of_range);
  EXPECT_EQ(parse_number("-1e400").status, NumberStatus::out_of_range);
  EXPECT_EQ(parse_number("1e400x").status, NumberStatus::not_a_number);
}

TEST(ParseInt, AcceptsIntegersOnly) {
  EXPECT_EQ(parse_int("8").value, 8);
  EXPECT_EQ(parse_int("+8").value, 8);
  EXPECT_EQ(parse_int("-3").value, -3);
  for (std::string_view text : {"", "8.0", "1e3", "0x8", " 8", "eight"})
    EXPECT_EQ(parse_int(text).status, NumberStatus::not_a_number) << "'" << text << "'";
  EXPECT_EQ(parse_int("99999999999").status, NumberStatus::out_of_range);
}

TEST(TextFields, TrimsSpacesAndTabsOnly) {
  EXPECT_EQ(trim_blanks(" \t a b \t"), "a b");
  EXPECT_EQ(trim_blanks("   "), "");
  EXPECT_EQ(trim_blanks(""), "");
}

TEST(TextFields, SplitsAtEveryComma) {
  EXPECT_EQ(split_commas("a, b ,c"), (std::vector<std::string_view>{"a", "b", "c"}));
  EXPECT_EQ(split_commas(""), (std::vector<std::string_view>{""}));
  EXPECT_EQ(split_commas("a,,"), (std::vector<std::string_view>{"a", "", ""}));
}

}  // namespace
}  // namespace gwsweep
