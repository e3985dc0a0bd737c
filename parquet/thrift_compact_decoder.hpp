#pragma once
// A minimal Thrift compact-protocol decoder, the reading half of thrift_compact.hpp: walks the
// fields of a struct, reads the values Parquet metadata uses and skips everything else, so
// fields added by newer writers are ignored. Every read is bounds-checked: malformed input
// throws std::runtime_error, never reads out of range.
//
// Typical use, one loop per struct:
//   decoder.begin_struct();
//   for (ThriftField f; decoder.next_field(f);) {
//     switch (f.id) {
//       case 1: version = decoder.read_i32(f); break;
//       default: decoder.skip(f);
//     }
//   }  // next_field() returning false consumed the stop byte and left the struct

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "parquet/thrift_compact.hpp"

namespace gwsweep::thrift {

/// A field header: its id and type; for booleans, also the value carried in the type.
struct ThriftField {
  std::int16_t id = 0;
  CompactType type = CompactType::struct_;
  bool bool_value = false;
};

/// A list (or set) header.
struct ThriftList {
  CompactType element_type = CompactType::struct_;
  std::size_t size = 0;
};

class CompactDecoder {
 public:
  /// Decodes `bytes`, which must outlive the decoder.
  explicit CompactDecoder(std::string_view bytes) : in_(bytes) {}

  /// Bytes consumed so far.
  std::size_t position() const { return pos_; }

  /// Enters a struct: top level, or a list element whose element type is struct_.
  void begin_struct();
  /// Reads the next field header of the innermost struct into `field`. At the stop byte, leaves
  /// the struct and returns false.
  bool next_field(ThriftField& field);

  // Values of `field`; each checks that the field has the expected type.
  std::int32_t read_i32(const ThriftField& field);
  std::int64_t read_i64(const ThriftField& field);
  std::int16_t read_i16(const ThriftField& field);
  bool read_bool(const ThriftField& field) const;
  std::string read_binary(const ThriftField& field);
  /// Reads a list header; then read `size` elements (read_*_element, or begin_struct()).
  ThriftList read_list(const ThriftField& field);
  /// Enters a struct-valued field (then loop on next_field()).
  void begin_struct_field(const ThriftField& field);

  // List elements.
  std::int32_t read_i32_element();
  std::string read_binary_element();

  /// Skips the value of `field`, whatever its type (nested structs and lists included).
  void skip(const ThriftField& field);
  /// Skips one field value of `type`.
  void skip_value(CompactType type, int depth = 0);
  /// Skips one list or map element of `type` (where a bool takes a byte).
  void skip_element(CompactType type, int depth = 0);

 private:
  [[noreturn]] void fail(const std::string& what) const;
  void expect_type(const ThriftField& field, CompactType type) const;
  std::uint8_t read_byte();
  std::uint64_t read_varint();
  ThriftList read_list_header();
  std::string_view read_bytes(std::size_t n);

  std::string_view in_;
  std::size_t pos_ = 0;
  std::vector<std::int16_t> last_field_ids_;  ///< one per open struct
};

}  // namespace gwsweep::thrift
