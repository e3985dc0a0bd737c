#include "parquet/thrift_compact_decoder.hpp"

#include <limits>
#include <stdexcept>

namespace gwsweep::thrift {
namespace {

// Nesting deeper than this is not Parquet metadata; refusing it bounds the recursion in skip.
constexpr int kMaxDepth = 64;

std::int64_t unzigzag(std::uint64_t n) {
  return static_cast<std::int64_t>(n >> 1) ^ -static_cast<std::int64_t>(n & 1);
}

}  // namespace

void CompactDecoder::fail(const std::string& what) const {
  throw std::runtime_error("thrift: " + what + " at byte " + std::to_string(pos_));
}

std::uint8_t CompactDecoder::read_byte() {
  if (pos_ >= in_.size()) fail("unexpected end of data");
  return static_cast<std::uint8_t>(in_[pos_++]);
}

std::uint64_t CompactDecoder::read_varint() {
  std::uint64_t value = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    const std::uint8_t byte = read_byte();
    // The tenth byte holds bit 63 only: anything more would be silently shifted out.
    if (shift == 63 && (byte & 0x7E) != 0) fail("varint does not fit 64 bits");
    value |= static_cast<std::uint64_t>(byte & 0x7F) << shift;
    if ((byte & 0x80) == 0) return value;
  }
  fail("varint longer than 10 bytes");
}

std::string_view CompactDecoder::read_bytes(std::size_t n) {
  if (n > in_.size() - pos_) fail("length " + std::to_string(n) + " runs past the end");
  const std::string_view bytes = in_.substr(pos_, n);
  pos_ += n;
  return bytes;
}

void CompactDecoder::begin_struct() {
  if (last_field_ids_.size() >= kMaxDepth) fail("structs nested too deeply");
  last_field_ids_.push_back(0);
}

bool CompactDecoder::next_field(ThriftField& field) {
  if (last_field_ids_.empty()) fail("field read outside a struct");
  const std::uint8_t header = read_byte();
  if (header == 0) {
    last_field_ids_.pop_back();
    return false;
  }
  const std::uint8_t type = header & 0x0F;
  const std::uint8_t delta = header >> 4;
  if (type == 0 || type > 13) fail("unknown field type " + std::to_string(type));
  std::int64_t id = 0;
  if (delta != 0) {
    id = last_field_ids_.back() + delta;
  } else {
    id = unzigzag(read_varint());
  }
  if (id < std::numeric_limits<std::int16_t>::min() ||
      id > std::numeric_limits<std::int16_t>::max()) {
    fail("field id out of range");
  }
  field.id = static_cast<std::int16_t>(id);
  field.type = static_cast<CompactType>(type);
  field.bool_value = field.type == CompactType::boolean_true;
  last_field_ids_.back() = field.id;
  return true;
}

void CompactDecoder::expect_type(const ThriftField& field, CompactType type) const {
  const bool is_bool =
      field.type == CompactType::boolean_true || field.type == CompactType::boolean_false;
  const bool ok = type == CompactType::boolean_true ? is_bool : field.type == type;
  if (!ok) {
    fail("field " + std::to_string(field.id) + " has type " +
         std::to_string(static_cast<int>(field.type)) + ", expected " +
         std::to_string(static_cast<int>(type)));
  }
}

std::int32_t CompactDecoder::read_i32(const ThriftField& field) {
  expect_type(field, CompactType::i32);
  return read_i32_element();
}

std::int64_t CompactDecoder::read_i64(const ThriftField& field) {
  expect_type(field, CompactType::i64);
  return unzigzag(read_varint());
}

std::int16_t CompactDecoder::read_i16(const ThriftField& field) {
  expect_type(field, CompactType::i16);
  const std::int64_t value = unzigzag(read_varint());
  if (value < std::numeric_limits<std::int16_t>::min() ||
      value > std::numeric_limits<std::int16_t>::max()) {
    fail("i16 out of range");
  }
  return static_cast<std::int16_t>(value);
}

bool CompactDecoder::read_bool(const ThriftField& field) const {
  expect_type(field, CompactType::boolean_true);
  return field.bool_value;
}

std::string CompactDecoder::read_binary(const ThriftField& field) {
  expect_type(field, CompactType::binary);
  return read_binary_element();
}

ThriftList CompactDecoder::read_list(const ThriftField& field) {
  if (field.type != CompactType::list && field.type != CompactType::set) {
    expect_type(field, CompactType::list);
  }
  return read_list_header();
}

ThriftList CompactDecoder::read_list_header() {
  const std::uint8_t header = read_byte();
  ThriftList list;
  list.element_type = static_cast<CompactType>(header & 0x0F);
  const std::uint64_t size = header >> 4 == 15 ? read_varint() : header >> 4;
  // Every element takes at least one byte (bools included), so a larger count is corrupt;
  // checking here keeps callers from reserving absurd amounts of memory.
  if (size > in_.size() - pos_) {
    fail("list of " + std::to_string(size) + " elements in " + std::to_string(in_.size() - pos_) +
         " bytes");
  }
  list.size = static_cast<std::size_t>(size);
  return list;
}

void CompactDecoder::begin_struct_field(const ThriftField& field) {
  expect_type(field, CompactType::struct_);
  begin_struct();
}

std::int32_t CompactDecoder::read_i32_element() {
  const std::int64_t value = unzigzag(read_varint());
  if (value < std::numeric_limits<std::int32_t>::min() ||
      value > std::numeric_limits<std::int32_t>::max()) {
    fail("i32 out of range");
  }
  return static_cast<std::int32_t>(value);
}

std::string CompactDecoder::read_binary_element() { return std::string(read_bytes(read_varint())); }

void CompactDecoder::skip(const ThriftField& field) { skip_value(field.type); }

void CompactDecoder::skip_element(CompactType type, int depth) {
  // Inside lists and maps a bool is a whole byte (a field's bool lives in its header).
  if (type == CompactType::boolean_true || type == CompactType::boolean_false) {
    read_byte();
  } else {
    skip_value(type, depth);
  }
}

void CompactDecoder::skip_value(CompactType type, int depth) {
  if (depth > kMaxDepth) fail("values nested too deeply");
  switch (type) {
    case CompactType::boolean_true:
    case CompactType::boolean_false:
      return;  // a bool field: nothing after the header
    case CompactType::i8:
      read_byte();
      return;
    case CompactType::i16:
    case CompactType::i32:
    case CompactType::i64:
      read_varint();
      return;
    case CompactType::double_:
      read_bytes(8);
      return;
    case CompactType::binary:
      read_bytes(read_varint());
      return;
    case CompactType::uuid:
      read_bytes(16);
      return;
    case CompactType::list:
    case CompactType::set: {
      const ThriftList list = read_list_header();
      for (std::size_t i = 0; i < list.size; ++i) skip_element(list.element_type, depth + 1);
      return;
    }
    case CompactType::map: {
      const std::uint64_t size = read_varint();
      if (size == 0) return;
      // A key and a value take at least a byte each.
      if (size > (in_.size() - pos_) / 2) fail("map of " + std::to_string(size) + " entries");
      const std::uint8_t types = read_byte();
      for (std::uint64_t i = 0; i < size; ++i) {
        skip_element(static_cast<CompactType>(types >> 4), depth + 1);
        skip_element(static_cast<CompactType>(types & 0x0F), depth + 1);
      }
      return;
    }
    case CompactType::struct_: {
      begin_struct();
      for (ThriftField f; next_field(f);) skip_value(f.type, depth + 1);
      return;
    }
  }
  fail("cannot skip type " + std::to_string(static_cast<int>(type)));
}

}  // namespace gwsweep::thrift
