#pragma once
// Decodes Parquet's RLE / bit-packing hybrid encoding: the form of definition levels, of
// dictionary indices and of RLE booleans in files from other writers (gwsweep's own files use
// none of them). Every length comes from the file, so each is checked against the bytes left
// before it is used; nothing is allocated from a count in the data.

#include <cstdint>
#include <string_view>
#include <vector>

namespace gwsweep::parquet_format {

class RleHybridDecoder {
 public:
  /// `bit_width` in 0..32: the width of each value (0: every value is 0).
  RleHybridDecoder(std::string_view data, int bit_width);

  /// Appends the next `count` values to `out`. Throws std::runtime_error when the data ends
  /// first or is malformed.
  void decode(std::size_t count, std::vector<std::uint32_t>& out);

 private:
  std::uint64_t read_varint();
  bool next_run();

  std::string_view data_;
  std::size_t pos_ = 0;
  int bit_width_;
  // The current run: either `repeated` copies of `value`, or bit-packed values at bit offset
  // `packed_bit` of data_ (of which `packed_left` remain).
  std::uint64_t repeat_left_ = 0;
  std::uint32_t value_ = 0;
  std::uint64_t packed_left_ = 0;
  std::uint64_t packed_bit_ = 0;
};

}  // namespace gwsweep::parquet_format
