// The RLE / bit-packing hybrid and the delta decoders against bytes worked out by hand from the
// Parquet encodings specification, and on cut or malformed data (a clean error, never a read
// past the bytes).

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "parquet/delta_encodings.hpp"
#include "parquet/rle_hybrid_decoder.hpp"

namespace gwsweep::parquet_format {
namespace {

std::string bytes(std::initializer_list<int> values) {
  std::string out;
  for (const int v : values) out += static_cast<char>(v);
  return out;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RleHybridDecoder, BitPackedGroupThenRun) {
  // The specification's example: 0..7 bit-packed at width 3 (one group: header 1 << 1 | 1),
  // then a run of five 6s (header 5 << 1, the value in one byte).
  const std::string data = bytes({0x03, 0x88, 0xC6, 0xFA, 0x0A, 0x06});
  std::vector<std::uint32_t> out;
  RleHybridDecoder decoder(data, 3);
  decoder.decode(10, out);
  decoder.decode(3, out);
  EXPECT_EQ(out, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7, 6, 6, 6, 6, 6}));
}

TEST(RleHybridDecoder, RefusesCutAndMalformedData) {
  std::vector<std::uint32_t> out;
  EXPECT_NE(error_of([&] {
              RleHybridDecoder(bytes({0x03, 0x88, 0xC6}), 3).decode(8, out);
            }).find("runs past the data"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              RleHybridDecoder(bytes({0x0A, 0x06}), 3).decode(6, out);
            }).find("RLE data ends 1 values before"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              RleHybridDecoder(bytes({0x0A, 0x09}), 3).decode(1, out);
            }).find("exceeds 3 bits"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              RleHybridDecoder(bytes({0x0A}), 1).decode(1, out);
            }).find("RLE run value cut short"),
            std::string::npos);
  EXPECT_NE(error_of([&] { RleHybridDecoder(bytes({0x0A}), 33); }).find("not in 0..32"),
            std::string::npos);
}

// 7, 5, 3, 1, 2, 3, 4, 5: deltas -2 x 3 and 1 x 4; min delta -2 (zigzag 3), so the packed
// deltas are 0, 0, 0, 3, 3, 3, 3 at bit width 2 in the first of four 32-value miniblocks.
const std::string kDelta = bytes({0x80, 0x01, 0x04, 0x08, 0x0E,  // block 128, 4 miniblocks, 8, 7
                                  0x03, 0x02, 0x00, 0x00, 0x00,  // min delta, widths
                                  0xC0, 0x3F, 0, 0, 0, 0, 0, 0});

TEST(DeltaEncodings, BinaryPackedByHand) {
  std::vector<std::int64_t> out;
  EXPECT_EQ(decode_delta_binary_packed(kDelta, 8, out), kDelta.size());
  EXPECT_EQ(out, (std::vector<std::int64_t>{7, 5, 3, 1, 2, 3, 4, 5}));
}

TEST(DeltaEncodings, LengthByteArrayByHand) {
  // Lengths 1 and 3 (first value 1, one delta of 2 at width 0), then the bytes.
  const std::string data =
      bytes({0x80, 0x01, 0x04, 0x02, 0x02, 0x04, 0x00, 0x00, 0x00, 0x00}) + "abcd";
  std::vector<std::string> out;
  decode_delta_length_byte_array(data, 2, out);
  EXPECT_EQ(out, (std::vector<std::string>{"a", "bcd"}));
  out.clear();
  EXPECT_NE(error_of([&] {
              decode_delta_length_byte_array(data.substr(0, 12), 2, out);
            }).find("runs past the page"),
            std::string::npos);
}

TEST(DeltaEncodings, RefusesCutAndMalformedData) {
  std::vector<std::int64_t> out;
  EXPECT_NE(
      error_of([&] { decode_delta_binary_packed(kDelta.substr(0, 14), 8, out); }).find("cut short"),
      std::string::npos);
  EXPECT_NE(error_of([&] {
              decode_delta_binary_packed(kDelta, 9, out);
            }).find("holds 8 values, the page 9"),
            std::string::npos);
  // A block size that is not a multiple of 128.
  EXPECT_NE(error_of([&] {
              decode_delta_binary_packed(bytes({0x40, 0x04, 0x01, 0x00}), 1, out);
            }).find("malformed"),
            std::string::npos);
}

}  // namespace
}  // namespace gwsweep::parquet_format
