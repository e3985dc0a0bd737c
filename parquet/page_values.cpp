#include "parquet/page_values.hpp"

#include <bit>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "parquet/rle_hybrid_decoder.hpp"

namespace gwsweep::parquet_format {
namespace {

static_assert(std::endian::native == std::endian::little,
              "PLAIN values are copied as they are in memory");

std::uint32_t load_u32_le(const char* p) {
  std::uint32_t value = 0;
  std::memcpy(&value, p, 4);
  return value;
}

}  // namespace

void decode_plain(std::string_view page, std::size_t n, ColumnValues& values) {
  std::visit(
      [&](auto& v) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        if constexpr (std::is_same_v<T, bool>) {
          if (page.size() != (n + 7) / 8) throw std::runtime_error("boolean page size mismatch");
          for (std::size_t i = 0; i < n; ++i) {
            v.push_back(((static_cast<unsigned char>(page[i / 8]) >> (i % 8)) & 1) != 0);
          }
        } else if constexpr (std::is_same_v<T, std::string>) {
          std::size_t pos = 0;
          for (std::size_t i = 0; i < n; ++i) {
            if (page.size() - pos < 4) throw std::runtime_error("byte array length cut short");
            const std::uint32_t length = load_u32_le(page.data() + pos);
            pos += 4;
            if (page.size() - pos < length) throw std::runtime_error("byte array cut short");
            v.emplace_back(page.substr(pos, length));
            pos += length;
          }
          if (pos != page.size()) throw std::runtime_error("bytes left over after the values");
        } else {
          if (page.size() != n * sizeof(T)) {
            throw std::runtime_error("page of " + std::to_string(page.size()) + " bytes for " +
                                     std::to_string(n) + " values of " + std::to_string(sizeof(T)));
          }
          const std::size_t old_size = v.size();
          v.resize(old_size + n);
          std::memcpy(v.data() + old_size, page.data(), page.size());
        }
      },
      values);
}

void decode_dictionary_indices(std::string_view page, std::size_t count,
                               const ColumnValues& dictionary, ColumnValues& values) {
  if (count == 0) return;
  if (page.empty()) throw std::runtime_error("dictionary indices without a bit width");
  const int bit_width = static_cast<unsigned char>(page[0]);
  std::vector<std::uint32_t> indices;
  RleHybridDecoder(page.substr(1), bit_width).decode(count, indices);
  std::visit(
      [&](auto& v) {
        const auto& entries = std::get<std::decay_t<decltype(v)>>(dictionary);
        for (const std::uint32_t index : indices) {
          if (index >= entries.size()) {
            throw std::runtime_error("dictionary index " + std::to_string(index) +
                                     " outside the dictionary of " +
                                     std::to_string(entries.size()) + " values");
          }
          v.push_back(entries[index]);
        }
      },
      values);
}

void decode_byte_stream_split(std::string_view page, std::size_t count, ColumnValues& values) {
  std::visit(
      [&](auto& v) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>) {
          throw std::runtime_error("BYTE_STREAM_SPLIT on a column that is not fixed width");
        } else {
          if (page.size() != count * sizeof(T)) {
            throw std::runtime_error("BYTE_STREAM_SPLIT page of " + std::to_string(page.size()) +
                                     " bytes for " + std::to_string(count) + " values");
          }
          for (std::size_t i = 0; i < count; ++i) {
            char bytes[sizeof(T)];
            for (std::size_t k = 0; k < sizeof(T); ++k) bytes[k] = page[k * count + i];
            T value;
            std::memcpy(&value, bytes, sizeof(T));
            v.push_back(value);
          }
        }
      },
      values);
}

void decode_rle_booleans(std::string_view page, std::size_t count, std::vector<bool>& values) {
  if (page.size() < 4) throw std::runtime_error("RLE booleans without their length");
  const std::uint32_t length = load_u32_le(page.data());
  if (length > page.size() - 4) throw std::runtime_error("RLE booleans run past the page");
  std::vector<std::uint32_t> bits;
  RleHybridDecoder(page.substr(4, length), 1).decode(count, bits);
  for (const std::uint32_t bit : bits) values.push_back(bit != 0);
}

}  // namespace gwsweep::parquet_format
