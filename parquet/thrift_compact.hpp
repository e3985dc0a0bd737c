#pragma once
// A minimal Thrift compact-protocol encoder: just what Parquet's footer and page headers need
// (structs, i32/i64/bool/binary fields, lists of i32, binary and structs). Parquet stores its
// metadata as Thrift compact structs; writing them by hand avoids a Thrift dependency.
//
// Wire format (Apache Thrift, doc/specs/thrift-compact-protocol.md):
//   i16/i32/i64  zigzag, then unsigned LEB128 varint
//   binary       varint length, then the bytes
//   field header 1 byte (id delta << 4 | type) when the delta to the previous id is 1..15,
//                else the type byte followed by the zigzag varint id
//   bool field   the value lives in the header's type: 1 = true, 2 = false
//   list header  1 byte (size << 4 | element type) for sizes 0..14, else 0xF0 | type + varint
//   struct end   a 0x00 stop byte; field ids restart at 0 inside every nested struct

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gwsweep::thrift {

/// Compact-protocol type codes, as used in field headers and list headers.
enum class CompactType : std::uint8_t {
  boolean_true = 1,  ///< field header only; a list of bools would use 2 as its element type
  boolean_false = 2,
  i8 = 3,
  i16 = 4,
  i32 = 5,
  i64 = 6,
  double_ = 7,
  binary = 8,
  list = 9,
  set = 10,
  map = 11,
  struct_ = 12,
  uuid = 13,  ///< 16 raw bytes
};

/// Zigzag maps signed to unsigned so small magnitudes get short varints: 0,-1,1,-2 -> 0,1,2,3.
std::uint32_t zigzag32(std::int32_t value);
std::uint64_t zigzag64(std::int64_t value);

/// Appends `value` as an unsigned LEB128 varint (7 bits a byte, low bits first).
void append_varint(std::string& out, std::uint64_t value);

/// Appends compact-protocol values to a byte string. Structs nest: begin_struct() or
/// begin_struct_field() starts one, end_struct() writes its stop byte. Any field order is valid
/// Thrift; writing ids in increasing order, as Parquet declares them, gives one-byte headers.
/// Misuse (end_struct() without a struct, a field outside a struct) throws std::logic_error.
class CompactEncoder {
 public:
  /// Encodes onto the end of `out`, which must outlive the encoder.
  explicit CompactEncoder(std::string& out) : out_(out) {}

  /// Starts a struct: top level, or an element of a list of structs.
  void begin_struct();
  /// Ends the innermost struct with a stop byte.
  void end_struct();
  /// True when every struct begun has been ended.
  bool balanced() const { return last_field_ids_.empty(); }

  // Fields of the innermost struct.
  void i16_field(std::int16_t id, std::int16_t value);
  void i32_field(std::int16_t id, std::int32_t value);
  void i64_field(std::int16_t id, std::int64_t value);
  void bool_field(std::int16_t id, bool value);
  void binary_field(std::int16_t id, std::string_view bytes);
  /// A struct-valued field: writes the header and begins the nested struct (end it yourself).
  void begin_struct_field(std::int16_t id);
  /// A list-valued field: writes the field and list headers; then write exactly `size`
  /// elements with the element functions below (or begin_struct() for struct elements).
  void begin_list_field(std::int16_t id, CompactType element_type, std::size_t size);

  // List elements (no field header).
  void i32_element(std::int32_t value);
  void binary_element(std::string_view bytes);

 private:
  void field_header(std::int16_t id, CompactType type);

  std::string& out_;
  std::vector<std::int16_t> last_field_ids_;  ///< one per open struct
};

}  // namespace gwsweep::thrift
