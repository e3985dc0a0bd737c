#include "table/utf8.hpp"

#include <cstdint>

namespace gwsweep {

std::size_t find_invalid_utf8(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(text[i]); };
  const auto is_continuation = [&](std::size_t i) {
    return i < text.size() && (byte(i) & 0xC0) == 0x80;
  };
  std::size_t i = 0;
  while (i < text.size()) {
    const std::uint8_t lead = byte(i);
    if (lead < 0x80) {  // ASCII: the common case, one byte
      ++i;
      continue;
    }
    // Sequence length and the allowed range of the second byte (RFC 3629 table), which rules
    // out overlong encodings (E0, F0), surrogates (ED) and values above U+10FFFF (F4).
    std::size_t length = 0;
    std::uint8_t second_min = 0x80;
    std::uint8_t second_max = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      if (lead == 0xE0) second_min = 0xA0;
      if (lead == 0xED) second_max = 0x9F;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      if (lead == 0xF0) second_min = 0x90;
      if (lead == 0xF4) second_max = 0x8F;
    } else {
      return i;  // a stray continuation byte, C0/C1 or F5..FF
    }
    if (i + 1 >= text.size() || byte(i + 1) < second_min || byte(i + 1) > second_max) return i;
    for (std::size_t k = 2; k < length; ++k) {
      if (!is_continuation(i + k)) return i;
    }
    i += length;
  }
  return text.size();
}

}  // namespace gwsweep
