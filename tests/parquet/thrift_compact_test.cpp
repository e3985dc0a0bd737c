// The Thrift compact encoder against bytes computed by hand from the protocol spec
// (apache/thrift doc/specs/thrift-compact-protocol.md); each expectation says how it was derived.

#include "parquet/thrift_compact.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace gwsweep::thrift {
namespace {

// Bytes as a string, so expectations read as hex lists.
std::string bytes(std::initializer_list<int> values) {
  std::string out;
  for (int v : values) out.push_back(static_cast<char>(v));
  return out;
}

std::string varint(std::uint64_t value) {
  std::string out;
  append_varint(out, value);
  return out;
}

TEST(ThriftCompact, Varint) {
  EXPECT_EQ(varint(0), bytes({0x00}));
  EXPECT_EQ(varint(1), bytes({0x01}));
  EXPECT_EQ(varint(127), bytes({0x7F}));                        // largest one-byte value
  EXPECT_EQ(varint(128), bytes({0x80, 0x01}));                  // 1 0000000: low group 0 + continue
  EXPECT_EQ(varint(300), bytes({0xAC, 0x02}));                  // 300 = 10 0101100
  EXPECT_EQ(varint(50399), bytes({0xDF, 0x89, 0x03}));          // the spec's worked example
  EXPECT_EQ(varint(std::numeric_limits<std::uint64_t>::max()),  // 64 bits = 9 x 7 + 1
            bytes({0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x01}));
}

TEST(ThriftCompact, Zigzag) {
  EXPECT_EQ(zigzag32(0), 0u);
  EXPECT_EQ(zigzag32(-1), 1u);
  EXPECT_EQ(zigzag32(1), 2u);
  EXPECT_EQ(zigzag32(-2), 3u);
  EXPECT_EQ(zigzag32(std::numeric_limits<std::int32_t>::max()), 0xFFFFFFFEu);
  EXPECT_EQ(zigzag32(std::numeric_limits<std::int32_t>::min()), 0xFFFFFFFFu);
  EXPECT_EQ(zigzag64(-3), 5u);
  EXPECT_EQ(zigzag64(std::numeric_limits<std::int64_t>::max()), 0xFFFFFFFFFFFFFFFEull);
  EXPECT_EQ(zigzag64(std::numeric_limits<std::int64_t>::min()), 0xFFFFFFFFFFFFFFFFull);
}

// Short-form headers are (delta << 4) | type; types: bool true 1, false 2, i16 4, i32 5, i64 6,
// binary 8, list 9, struct 12.
TEST(ThriftCompact, ScalarFieldsUseShortHeaders) {
  std::string out;
  CompactEncoder e(out);
  e.begin_struct();
  e.i32_field(1, 5);        // 0x15, zigzag(5) = 10
  e.i64_field(2, -1);       // 0x16, zigzag(-1) = 1
  e.binary_field(4, "ab");  // delta 2: 0x28, length 2, 'a' 'b'
  e.bool_field(5, true);    // 0x11: the value is the type
  e.bool_field(6, false);   // 0x12
  e.i16_field(7, -300);     // 0x14, zigzag(-300) = 599 = 0xD7 0x04
  e.end_struct();           // stop
  EXPECT_TRUE(e.balanced());
  EXPECT_EQ(out, bytes({0x15, 0x0A, 0x16, 0x01, 0x28, 0x02, 'a', 'b', 0x11, 0x12, 0x14, 0xD7, 0x04,
                        0x00}));
}

TEST(ThriftCompact, LargeOrBackwardDeltasUseLongHeaders) {
  std::string out;
  CompactEncoder e(out);
  e.begin_struct();
  e.i32_field(1, 1);   // 0x15 0x02
  e.i32_field(17, 1);  // delta 16 > 15: type byte 0x05, zigzag(17) = 34 = 0x22, value 0x02
  e.i32_field(3, 1);   // delta -14: 0x05, zigzag(3) = 6, value 0x02
  e.end_struct();
  EXPECT_EQ(out, bytes({0x15, 0x02, 0x05, 0x22, 0x02, 0x05, 0x06, 0x02, 0x00}));
}

// A nested struct restarts field ids at 0, and the outer struct resumes its own.
TEST(ThriftCompact, NestedStructs) {
  std::string out;
  CompactEncoder e(out);
  e.begin_struct();
  e.begin_struct_field(1);  // 0x1C
  e.i32_field(1, 0);        // 0x15 0x00: delta from the nested struct's own 0
  e.begin_struct_field(3);  // delta 2: 0x2C, an empty struct: just its stop byte
  e.end_struct();           // 0x00
  e.end_struct();           // 0x00
  e.i32_field(2, 3);        // 0x15 0x06: delta 1 from the outer struct's field 1
  e.end_struct();           // 0x00
  EXPECT_EQ(out, bytes({0x1C, 0x15, 0x00, 0x2C, 0x00, 0x00, 0x15, 0x06, 0x00}));
}

// List header: (size << 4) | element type for sizes 0..14, else 0xF0 | type, then a varint size.
TEST(ThriftCompact, Lists) {
  std::string out;
  CompactEncoder e(out);
  e.begin_struct();
  e.begin_list_field(1, CompactType::i32, 3);          // 0x19, 0x35
  e.i32_element(1);                                    // 0x02
  e.i32_element(-1);                                   // 0x01
  e.i32_element(64);                                   // zigzag 128: 0x80 0x01
  e.begin_list_field(2, CompactType::struct_, 0);      // 0x19, 0x0C: empty list
  e.begin_list_field(3, CompactType::binary, 15);      // 0x19, 0xF8, 0x0F
  for (int i = 0; i < 15; ++i) e.binary_element("x");  // 0x01 'x' each
  e.begin_list_field(4, CompactType::struct_, 1);      // 0x19, 0x1C
  e.begin_struct();
  e.i32_field(2, 1);  // 0x25 0x02
  e.end_struct();     // 0x00
  e.end_struct();     // 0x00
  std::string expected = bytes({0x19, 0x35, 0x02, 0x01, 0x80, 0x01, 0x19, 0x0C, 0x19, 0xF8, 0x0F});
  for (int i = 0; i < 15; ++i) expected += bytes({0x01, 'x'});
  expected += bytes({0x19, 0x1C, 0x25, 0x02, 0x00, 0x00});
  EXPECT_EQ(out, expected);
}

TEST(ThriftCompact, AppendsToExistingBytes) {
  std::string out = "PAR1";
  CompactEncoder e(out);
  e.begin_struct();
  e.end_struct();
  EXPECT_EQ(out, std::string("PAR1") + bytes({0x00}));
}

TEST(ThriftCompact, MisuseThrows) {
  std::string out;
  CompactEncoder e(out);
  EXPECT_THROW(e.end_struct(), std::logic_error);
  EXPECT_THROW(e.i32_field(1, 1), std::logic_error);
  e.begin_struct();
  EXPECT_FALSE(e.balanced());
}

}  // namespace
}  // namespace gwsweep::thrift
