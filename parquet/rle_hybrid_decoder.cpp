#include "parquet/rle_hybrid_decoder.hpp"

#include <stdexcept>
#include <string>

namespace gwsweep::parquet_format {

RleHybridDecoder::RleHybridDecoder(std::string_view data, int bit_width)
    : data_(data), bit_width_(bit_width) {
  if (bit_width < 0 || bit_width > 32) {
    throw std::runtime_error("RLE bit width " + std::to_string(bit_width) + " is not in 0..32");
  }
}

std::uint64_t RleHybridDecoder::read_varint() {
  std::uint64_t value = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    if (pos_ >= data_.size()) throw std::runtime_error("RLE run header cut short");
    const auto byte = static_cast<unsigned char>(data_[pos_++]);
    value |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
    if ((byte & 0x80) == 0) return value;
  }
  throw std::runtime_error("RLE run header longer than 10 bytes");
}

bool RleHybridDecoder::next_run() {
  if (pos_ >= data_.size()) return false;
  const std::uint64_t header = read_varint();
  if (header & 1) {
    // Bit-packed: header >> 1 groups of 8 values, each group bit_width bytes.
    const std::uint64_t groups = header >> 1;
    const std::uint64_t bytes_left = data_.size() - pos_;
    if (bit_width_ > 0 && groups > bytes_left / static_cast<std::uint64_t>(bit_width_)) {
      throw std::runtime_error("bit-packed run of " + std::to_string(groups) +
                               " groups runs past the data");
    }
    packed_left_ = groups * 8;
    packed_bit_ = pos_ * 8;
    pos_ += static_cast<std::size_t>(groups * static_cast<std::uint64_t>(bit_width_));
  } else {
    // A run: header >> 1 copies of one value stored in ceil(bit_width / 8) bytes.
    repeat_left_ = header >> 1;
    const std::size_t width = static_cast<std::size_t>((bit_width_ + 7) / 8);
    if (data_.size() - pos_ < width) throw std::runtime_error("RLE run value cut short");
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < width; ++i) {
      value |= static_cast<std::uint64_t>(static_cast<unsigned char>(data_[pos_ + i])) << (8 * i);
    }
    pos_ += width;
    if (bit_width_ < 32 && value >> bit_width_ != 0) {
      throw std::runtime_error("RLE run value " + std::to_string(value) + " exceeds " +
                               std::to_string(bit_width_) + " bits");
    }
    value_ = static_cast<std::uint32_t>(value);
  }
  return true;
}

void RleHybridDecoder::decode(std::size_t count, std::vector<std::uint32_t>& out) {
  while (count > 0) {
    if (repeat_left_ > 0) {
      const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(repeat_left_, count));
      out.insert(out.end(), n, value_);
      repeat_left_ -= n;
      count -= n;
    } else if (packed_left_ > 0) {
      const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(packed_left_, count));
      for (std::size_t i = 0; i < n; ++i) {
        // Values are packed from the least significant bit of each byte up.
        std::uint64_t value = 0;
        for (int b = 0; b < bit_width_; ++b) {
          const std::uint64_t bit = packed_bit_ + static_cast<std::uint64_t>(b);
          const auto byte = static_cast<unsigned char>(data_[static_cast<std::size_t>(bit / 8)]);
          value |= static_cast<std::uint64_t>((byte >> (bit % 8)) & 1) << b;
        }
        packed_bit_ += static_cast<std::uint64_t>(bit_width_);
        out.push_back(static_cast<std::uint32_t>(value));
      }
      packed_left_ -= n;
      count -= n;
    } else if (!next_run()) {
      throw std::runtime_error("RLE data ends " + std::to_string(count) +
                               " values before the page's count");
    }
  }
}

}  // namespace gwsweep::parquet_format
