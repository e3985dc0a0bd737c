#include "parquet/thrift_compact.hpp"

#include <stdexcept>

namespace gwsweep::thrift {

std::uint32_t zigzag32(std::int32_t value) {
  // Unsigned arithmetic keeps the shift defined for negative values.
  const auto bits = static_cast<std::uint32_t>(value);
  return (bits << 1) ^ (value < 0 ? ~std::uint32_t{0} : 0u);
}

std::uint64_t zigzag64(std::int64_t value) {
  const auto bits = static_cast<std::uint64_t>(value);
  return (bits << 1) ^ (value < 0 ? ~std::uint64_t{0} : 0u);
}

void append_varint(std::string& out, std::uint64_t value) {
  while (value >= 0x80) {
    out.push_back(static_cast<char>((value & 0x7F) | 0x80));
    value >>= 7;
  }
  out.push_back(static_cast<char>(value));
}

void CompactEncoder::begin_struct() { last_field_ids_.push_back(0); }

void CompactEncoder::end_struct() {
  if (last_field_ids_.empty()) throw std::logic_error("thrift: end_struct() without a struct");
  out_.push_back('\0');
  last_field_ids_.pop_back();
}

void CompactEncoder::field_header(std::int16_t id, CompactType type) {
  if (last_field_ids_.empty()) throw std::logic_error("thrift: field written outside a struct");
  const int delta = id - last_field_ids_.back();
  const auto type_bits = static_cast<std::uint8_t>(type);
  if (delta >= 1 && delta <= 15) {
    out_.push_back(static_cast<char>((delta << 4) | type_bits));
  } else {
    out_.push_back(static_cast<char>(type_bits));
    append_varint(out_, zigzag32(id));
  }
  last_field_ids_.back() = id;
}

void CompactEncoder::i16_field(std::int16_t id, std::int16_t value) {
  field_header(id, CompactType::i16);
  append_varint(out_, zigzag32(value));  // an i16 travels as a zigzag varint, like an i32
}

void CompactEncoder::i32_field(std::int16_t id, std::int32_t value) {
  field_header(id, CompactType::i32);
  append_varint(out_, zigzag32(value));
}

void CompactEncoder::i64_field(std::int16_t id, std::int64_t value) {
  field_header(id, CompactType::i64);
  append_varint(out_, zigzag64(value));
}

void CompactEncoder::bool_field(std::int16_t id, bool value) {
  field_header(id, value ? CompactType::boolean_true : CompactType::boolean_false);
}

void CompactEncoder::binary_field(std::int16_t id, std::string_view bytes) {
  field_header(id, CompactType::binary);
  binary_element(bytes);
}

void CompactEncoder::begin_struct_field(std::int16_t id) {
  field_header(id, CompactType::struct_);
  begin_struct();
}

void CompactEncoder::begin_list_field(std::int16_t id, CompactType element_type, std::size_t size) {
  field_header(id, CompactType::list);
  const auto type_bits = static_cast<std::uint8_t>(element_type);
  if (size < 15) {
    out_.push_back(static_cast<char>((size << 4) | type_bits));
  } else {
    out_.push_back(static_cast<char>(0xF0 | type_bits));
    append_varint(out_, size);
  }
}

void CompactEncoder::i32_element(std::int32_t value) { append_varint(out_, zigzag32(value)); }

void CompactEncoder::binary_element(std::string_view bytes) {
  append_varint(out_, bytes.size());
  out_.append(bytes);
}

}  // namespace gwsweep::thrift
