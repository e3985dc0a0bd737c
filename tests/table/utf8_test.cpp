// UTF-8 validation: the RFC 3629 boundaries, each kind of invalid sequence, and where it is found.

#include "table/utf8.hpp"

#include <gtest/gtest.h>

#include <string>

namespace gwsweep {
namespace {

TEST(Utf8, AcceptsValidText) {
  EXPECT_TRUE(is_valid_utf8(""));
  EXPECT_TRUE(is_valid_utf8("plain ascii"));
  EXPECT_TRUE(is_valid_utf8(std::string("nul \0 inside", 12)));  // U+0000 is valid
  EXPECT_TRUE(is_valid_utf8("\xC2\x80"));                        // U+0080, smallest 2-byte
  EXPECT_TRUE(is_valid_utf8("\xDF\xBF"));                        // U+07FF
  EXPECT_TRUE(is_valid_utf8("\xE0\xA0\x80"));                    // U+0800, smallest 3-byte
  EXPECT_TRUE(is_valid_utf8("\xED\x9F\xBF"));                    // U+D7FF, below surrogates
  EXPECT_TRUE(is_valid_utf8("\xEE\x80\x80"));                    // U+E000, above surrogates
  EXPECT_TRUE(is_valid_utf8("\xF0\x90\x80\x80"));                // U+10000, smallest 4-byte
  EXPECT_TRUE(is_valid_utf8("\xF4\x8F\xBF\xBF"));                // U+10FFFF, the last
  EXPECT_TRUE(is_valid_utf8("h\xC3\xA9llo \xE6\x97\xA5 \xF0\x9F\xA6\x86"));  // héllo 日 🦆
}

TEST(Utf8, FindsTheFirstInvalidByte) {
  EXPECT_EQ(find_invalid_utf8("ab\x80"), 2u);            // stray continuation byte
  EXPECT_EQ(find_invalid_utf8("\xC0\x80"), 0u);          // overlong U+0000
  EXPECT_EQ(find_invalid_utf8("\xC1\xBF"), 0u);          // overlong U+007F
  EXPECT_EQ(find_invalid_utf8("\xE0\x9F\xBF"), 0u);      // overlong U+07FF
  EXPECT_EQ(find_invalid_utf8("\xF0\x8F\xBF\xBF"), 0u);  // overlong U+FFFF
  EXPECT_EQ(find_invalid_utf8("x\xED\xA0\x80"), 1u);     // surrogate U+D800
  EXPECT_EQ(find_invalid_utf8("\xF4\x90\x80\x80"), 0u);  // U+110000, beyond Unicode
  EXPECT_EQ(find_invalid_utf8("\xF5\x80\x80\x80"), 0u);  // lead byte F5
  EXPECT_EQ(find_invalid_utf8("\xFF"), 0u);
  EXPECT_EQ(find_invalid_utf8("caf\xC3"), 3u);          // truncated at the end
  EXPECT_EQ(find_invalid_utf8("\xE6\x97z"), 0u);        // truncated before ASCII
  EXPECT_EQ(find_invalid_utf8("ok \xF0\x9F\xA6"), 3u);  // 4-byte sequence cut short
}

}  // namespace
}  // namespace gwsweep
