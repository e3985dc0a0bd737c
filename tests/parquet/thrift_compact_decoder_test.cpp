// The Thrift compact decoder: reads what the encoder writes, skips fields it does not know
// (hand-written bytes for types the encoder never produces), and refuses malformed input.

#include "parquet/thrift_compact_decoder.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace gwsweep::thrift {
namespace {

std::string bytes(std::initializer_list<int> values) {
  std::string out;
  for (int v : values) out.push_back(static_cast<char>(v));
  return out;
}

TEST(ThriftCompactDecoder, ReadsWhatTheEncoderWrites) {
  std::string data;
  CompactEncoder e(data);
  e.begin_struct();
  e.i32_field(1, std::numeric_limits<std::int32_t>::min());
  e.i64_field(2, std::numeric_limits<std::int64_t>::max());
  e.bool_field(3, true);
  e.bool_field(4, false);
  e.binary_field(5, std::string("a\0b", 3));
  e.i16_field(40, -7);  // long-form header
  e.begin_list_field(41, CompactType::i32, 20);
  for (int i = 0; i < 20; ++i) e.i32_element(i - 10);
  e.begin_struct_field(42);
  e.binary_field(1, "inner");
  e.end_struct();
  e.end_struct();

  CompactDecoder d(data);
  d.begin_struct();
  ThriftField f;
  ASSERT_TRUE(d.next_field(f));
  EXPECT_EQ(f.id, 1);
  EXPECT_EQ(d.read_i32(f), std::numeric_limits<std::int32_t>::min());
  ASSERT_TRUE(d.next_field(f));
  EXPECT_EQ(d.read_i64(f), std::numeric_limits<std::int64_t>::max());
  ASSERT_TRUE(d.next_field(f));
  EXPECT_TRUE(d.read_bool(f));
  ASSERT_TRUE(d.next_field(f));
  EXPECT_FALSE(d.read_bool(f));
  ASSERT_TRUE(d.next_field(f));
  EXPECT_EQ(d.read_binary(f), std::string("a\0b", 3));
  ASSERT_TRUE(d.next_field(f));
  EXPECT_EQ(f.id, 40);
  EXPECT_EQ(d.read_i16(f), -7);
  ASSERT_TRUE(d.next_field(f));
  const ThriftList list = d.read_list(f);
  EXPECT_EQ(list.element_type, CompactType::i32);
  ASSERT_EQ(list.size, 20u);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(d.read_i32_element(), i - 10);
  ASSERT_TRUE(d.next_field(f));
  EXPECT_EQ(f.id, 42);
  d.begin_struct_field(f);
  ASSERT_TRUE(d.next_field(f));
  EXPECT_EQ(d.read_binary(f), "inner");
  EXPECT_FALSE(d.next_field(f));  // end of the nested struct
  EXPECT_FALSE(d.next_field(f));  // end of the outer struct
  EXPECT_EQ(d.position(), data.size());
}

// A struct with fields of every other type, all skipped, then field 15 = i32 1.
TEST(ThriftCompactDecoder, SkipsUnknownFields) {
  const std::string data = bytes({
      0x13, 0x7F,                                         // 1: i8
      0x17, 0,    0,    0,    0,    0,    0, 0xF0, 0x3F,  // 2: double 1.0
      0x1D, 0,    1,    2,    3,    4,    5, 6,    7,    8, 9, 10, 11, 12, 13, 14, 15,  // 3: uuid
      0x19, 0x31, 0x01, 0x00, 0x01,        // 4: list of 3 bools, a byte each
      0x1B, 0x02, 0x85, 0x01, 'k',  0x02,  // 5: map<binary,i32> of 2 entries: "k" -> 1,
      0x01, 'l',  0x04,                    //    "l" -> 2
      0x1B, 0x00,                          // 6: empty map
      0x1C, 0x1C, 0x15, 0x02, 0x00, 0x00,  // 7: struct { 1: struct { 1: i32 } }
      0x1A, 0x28, 0x01, 'x',  0x01, 'y',   // 8: set of 2 binaries
      0x75, 0x02,                          // 15: i32 1
      0x00,
  });
  CompactDecoder d(data);
  d.begin_struct();
  ThriftField f;
  while (d.next_field(f)) {
    if (f.id == 15) {
      EXPECT_EQ(d.read_i32(f), 1);
    } else {
      d.skip(f);
    }
  }
  EXPECT_EQ(d.position(), data.size());
}

TEST(ThriftCompactDecoder, RefusesMalformedInput) {
  const auto decode_all = [](const std::string& data) {
    CompactDecoder d(data);
    d.begin_struct();
    for (ThriftField f; d.next_field(f);) d.skip(f);
  };
  EXPECT_THROW(decode_all(""), std::runtime_error);                        // no stop byte
  EXPECT_THROW(decode_all(bytes({0x18, 0x05, 'a'})), std::runtime_error);  // binary cut short
  EXPECT_THROW(decode_all(bytes({0x15, 0x80})), std::runtime_error);       // varint cut short
  EXPECT_THROW(
      decode_all(bytes({0x15, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x01})),
      std::runtime_error);                                            // 11-byte varint
  EXPECT_THROW(decode_all(bytes({0x1E, 0x00})), std::runtime_error);  // type 14
  EXPECT_THROW(decode_all(bytes({0x10, 0x00})), std::runtime_error);  // type 0
  // 100 nested structs: deeper than any Parquet metadata.
  std::string deep(100, static_cast<char>(0x1C));
  deep += std::string(101, '\0');
  EXPECT_THROW(decode_all(deep), std::runtime_error);

  // A value of the wrong type for the field.
  const std::string binary_field = bytes({0x18, 0x01, 'a', 0x00});
  CompactDecoder d(binary_field);
  d.begin_struct();
  ThriftField f;
  ASSERT_TRUE(d.next_field(f));
  EXPECT_THROW(d.read_i32(f), std::runtime_error);

  // A list claiming more elements than there are bytes left.
  const std::string huge_list = bytes({0x19, 0xF5, 0xFF, 0xFF, 0xFF, 0x07});
  CompactDecoder big(huge_list);
  big.begin_struct();
  ASSERT_TRUE(big.next_field(f));
  EXPECT_THROW(big.read_list(f), std::runtime_error);
}

}  // namespace
}  // namespace gwsweep::thrift
