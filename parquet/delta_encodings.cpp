#include "parquet/delta_encodings.hpp"

#include <stdexcept>

namespace gwsweep::parquet_format {
namespace {

// Reads ULEB128 varints and bit-packed fields from a page, refusing to read past it.
class Bytes {
 public:
  explicit Bytes(std::string_view data) : data_(data) {}

  std::uint64_t varint() {
    std::uint64_t value = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const auto byte = static_cast<unsigned char>(take(1)[0]);
      value |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
      if ((byte & 0x80) == 0) return value;
    }
    throw std::runtime_error("delta encoding: varint longer than 10 bytes");
  }
  std::int64_t zigzag() {
    const std::uint64_t v = varint();
    return static_cast<std::int64_t>((v >> 1) ^ (~(v & 1) + 1));
  }
  std::string_view take(std::size_t n) {
    if (data_.size() - pos_ < n) throw std::runtime_error("delta encoding: data cut short");
    const std::string_view part = data_.substr(pos_, n);
    pos_ += n;
    return part;
  }
  std::size_t position() const { return pos_; }

 private:
  std::string_view data_;
  std::size_t pos_ = 0;
};

// Value `i` (bit_width bits, least significant bit first) of a bit-packed miniblock.
std::uint64_t unpack(std::string_view packed, std::size_t i, int bit_width) {
  std::uint64_t value = 0;
  const std::uint64_t first = static_cast<std::uint64_t>(i) * static_cast<std::uint64_t>(bit_width);
  for (int b = 0; b < bit_width; ++b) {
    const std::uint64_t bit = first + static_cast<std::uint64_t>(b);
    const auto byte = static_cast<unsigned char>(packed[static_cast<std::size_t>(bit / 8)]);
    value |= static_cast<std::uint64_t>((byte >> (bit % 8)) & 1) << b;
  }
  return value;
}

}  // namespace

std::size_t decode_delta_binary_packed(std::string_view data, std::size_t count,
                                       std::vector<std::int64_t>& out) {
  Bytes in(data);
  const std::uint64_t block_size = in.varint();
  const std::uint64_t miniblocks = in.varint();
  const std::uint64_t total = in.varint();
  // Wrapping arithmetic in unsigned: the format's deltas may overflow int64 on purpose.
  auto value = static_cast<std::uint64_t>(in.zigzag());
  if (block_size == 0 || block_size % 128 != 0 || miniblocks == 0 || block_size % miniblocks != 0 ||
      (block_size / miniblocks) % 32 != 0) {
    throw std::runtime_error("delta encoding: block of " + std::to_string(block_size) +
                             " values in " + std::to_string(miniblocks) +
                             " miniblocks is malformed");
  }
  if (total != count) {
    throw std::runtime_error("delta encoding holds " + std::to_string(total) +
                             " values, the page " + std::to_string(count));
  }
  if (count == 0) return in.position();
  out.push_back(static_cast<std::int64_t>(value));
  const std::uint64_t per_miniblock = block_size / miniblocks;
  std::size_t left = count - 1;
  while (left > 0) {
    const auto min_delta = static_cast<std::uint64_t>(in.zigzag());
    const std::string_view widths = in.take(static_cast<std::size_t>(miniblocks));
    for (std::uint64_t m = 0; m < miniblocks && left > 0; ++m) {
      const int bit_width = static_cast<unsigned char>(widths[static_cast<std::size_t>(m)]);
      if (bit_width > 64) {
        throw std::runtime_error("delta encoding: bit width " + std::to_string(bit_width));
      }
      // A miniblock in use is stored whole (padded); unused ones at the end are not stored.
      const std::string_view packed = in.take(
          static_cast<std::size_t>(per_miniblock / 8 * static_cast<std::uint64_t>(bit_width)));
      const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(per_miniblock, left));
      for (std::size_t i = 0; i < n; ++i) {
        value += min_delta + unpack(packed, i, bit_width);
        out.push_back(static_cast<std::int64_t>(value));
      }
      left -= n;
    }
  }
  return in.position();
}

void decode_delta_length_byte_array(std::string_view data, std::size_t count,
                                    std::vector<std::string>& out) {
  std::vector<std::int64_t> lengths;
  std::size_t pos = decode_delta_binary_packed(data, count, lengths);
  for (const std::int64_t length : lengths) {
    if (length < 0 || static_cast<std::uint64_t>(length) > data.size() - pos) {
      throw std::runtime_error("delta length byte array: a string of " + std::to_string(length) +
                               " bytes runs past the page");
    }
    out.emplace_back(data.substr(pos, static_cast<std::size_t>(length)));
    pos += static_cast<std::size_t>(length);
  }
  if (pos != data.size()) throw std::runtime_error("bytes left over after the strings");
}

}  // namespace gwsweep::parquet_format
