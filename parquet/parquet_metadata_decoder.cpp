#include "parquet/parquet_metadata_decoder.hpp"

#include <stdexcept>

#include "parquet/thrift_compact_decoder.hpp"

namespace gwsweep::parquet_format {
namespace {

using thrift::CompactDecoder;
using thrift::CompactType;
using thrift::ThriftField;
using thrift::ThriftList;

[[noreturn]] void unsupported(const std::string& what) {
  throw std::runtime_error("parquet: unsupported " + what);
}

ThriftList read_list_of(CompactDecoder& d, const ThriftField& f, CompactType element) {
  const ThriftList list = d.read_list(f);
  if (list.size > 0 && list.element_type != element) {
    throw std::runtime_error("parquet: field " + std::to_string(f.id) +
                             " is a list of the wrong type");
  }
  return list;
}

PhysicalType physical_type(std::int32_t type) {
  switch (type) {
    case 0:
      return PhysicalType::boolean;
    case 1:
      return PhysicalType::int32;
    case 2:
      return PhysicalType::int64;
    case 5:
      return PhysicalType::float64;
    case 6:
      return PhysicalType::byte_array;
    default:
      unsupported("physical type " + std::to_string(type));
  }
}

Codec codec(std::int32_t value) {
  if (value == static_cast<std::int32_t>(Codec::uncompressed)) return Codec::uncompressed;
  if (value == static_cast<std::int32_t>(Codec::zstd)) return Codec::zstd;
  if (value == static_cast<std::int32_t>(Codec::snappy)) return Codec::snappy;
  if (value == static_cast<std::int32_t>(Codec::gzip)) return Codec::gzip;
  unsupported("compression codec " + std::to_string(value));
}

// IntType: 1 bitWidth, 2 isSigned. Only the sign matters to us: a narrower width is still stored
// in the (signed) physical INT32 / INT64, so it reads the same.
void decode_int_type(CompactDecoder& d, SchemaElementInfo& e) {
  bool is_signed = false;
  for (ThriftField f; d.next_field(f);) {
    if (f.id == 2) {
      is_signed = d.read_bool(f);
    } else {
      d.skip(f);
    }
  }
  (is_signed ? e.signed_int_logical_type : e.other_logical_type) = true;
}

// LogicalType union: 1 STRING, 10 INTEGER; any other member is a type we do not read.
void decode_logical_type(CompactDecoder& d, SchemaElementInfo& e) {
  for (ThriftField f; d.next_field(f);) {
    if (f.id == 10) {
      d.begin_struct_field(f);
      decode_int_type(d, e);
      continue;
    }
    (f.id == 1 ? e.string_logical_type : e.other_logical_type) = true;
    d.skip(f);
  }
}

SchemaElementInfo decode_schema_element(CompactDecoder& d) {
  SchemaElementInfo e;
  d.begin_struct();
  for (ThriftField f; d.next_field(f);) {
    switch (f.id) {
      case 1:
        e.type = d.read_i32(f);
        break;
      case 3:
        e.repetition_type = d.read_i32(f);
        break;
      case 4:
        e.name = d.read_binary(f);
        break;
      case 5:
        e.num_children = d.read_i32(f);
        break;
      case 6:
        e.converted_type = d.read_i32(f);
        break;
      case 10:
        d.begin_struct_field(f);
        decode_logical_type(d, e);
        break;
      default:
        d.skip(f);
    }
  }
  return e;
}

Statistics decode_statistics(CompactDecoder& d) {
  Statistics s;
  for (ThriftField f; d.next_field(f);) {
    switch (f.id) {
      case 3:
        s.null_count = d.read_i64(f);
        break;
      case 5:
        s.max_value = d.read_binary(f);
        break;
      case 6:
        s.min_value = d.read_binary(f);
        break;
      case 9:
        s.nan_count = d.read_i64(f);
        break;
      default:
        d.skip(f);  // deprecated min/max, exactness flags, ...
    }
  }
  return s;
}

void decode_column_metadata(CompactDecoder& d, ColumnChunkMetaData& c) {
  for (ThriftField f; d.next_field(f);) {
    switch (f.id) {
      case 1:
        c.type = physical_type(d.read_i32(f));
        break;
      case 3: {
        const ThriftList path = read_list_of(d, f, CompactType::binary);
        if (path.size != 1) {
          unsupported("nested column (path of " + std::to_string(path.size) + " names)");
        }
        c.path = d.read_binary_element();
        break;
      }
      case 4:
        c.codec = codec(d.read_i32(f));
        break;
      case 5:
        c.num_values = d.read_i64(f);
        break;
      case 6:
        c.total_uncompressed_size = d.read_i64(f);
        break;
      case 7:
        c.total_compressed_size = d.read_i64(f);
        break;
      case 9:
        c.data_page_offset = d.read_i64(f);
        break;
      case 11:
        c.dictionary_page_offset = d.read_i64(f);
        break;
      case 12:
        d.begin_struct_field(f);
        c.statistics = decode_statistics(d);
        break;
      default:
        d.skip(f);  // encodings are checked page by page
    }
  }
}

ColumnChunkMetaData decode_column_chunk(CompactDecoder& d) {
  ColumnChunkMetaData c;
  bool has_metadata = false;
  d.begin_struct();
  for (ThriftField f; d.next_field(f);) {
    if (f.id == 1) unsupported("column chunk in another file");
    if (f.id == 3) {
      d.begin_struct_field(f);
      decode_column_metadata(d, c);
      has_metadata = true;
    } else {
      d.skip(f);
    }
  }
  if (!has_metadata) throw std::runtime_error("parquet: column chunk without meta_data");
  return c;
}

RowGroupMetaData decode_row_group_struct(CompactDecoder& d) {
  RowGroupMetaData g;
  d.begin_struct();
  for (ThriftField f; d.next_field(f);) {
    switch (f.id) {
      case 1: {
        const ThriftList columns = read_list_of(d, f, CompactType::struct_);
        for (std::size_t i = 0; i < columns.size; ++i) g.columns.push_back(decode_column_chunk(d));
        break;
      }
      case 2:
        g.total_byte_size = d.read_i64(f);
        break;
      case 3:
        g.num_rows = d.read_i64(f);
        break;
      case 5:
        g.file_offset = d.read_i64(f);
        break;
      case 6:
        g.total_compressed_size = d.read_i64(f);
        break;
      case 7:
        g.ordinal = d.read_i16(f);
        break;
      default:
        d.skip(f);
    }
  }
  return g;
}

KeyValue decode_key_value(CompactDecoder& d) {
  KeyValue kv;
  d.begin_struct();
  for (ThriftField f; d.next_field(f);) {
    switch (f.id) {
      case 1:
        kv.key = d.read_binary(f);
        break;
      case 2:
        kv.value = d.read_binary(f);
        break;
      default:
        d.skip(f);
    }
  }
  return kv;
}

}  // namespace

DecodedFileMetaData decode_file_metadata(std::string_view bytes) {
  DecodedFileMetaData m;
  CompactDecoder d(bytes);
  d.begin_struct();
  for (ThriftField f; d.next_field(f);) {
    switch (f.id) {
      case 1:
        m.version = d.read_i32(f);
        break;
      case 2: {
        const ThriftList schema = read_list_of(d, f, CompactType::struct_);
        for (std::size_t i = 0; i < schema.size; ++i) m.schema.push_back(decode_schema_element(d));
        break;
      }
      case 3:
        m.num_rows = d.read_i64(f);
        break;
      case 4: {
        const ThriftList groups = read_list_of(d, f, CompactType::struct_);
        for (std::size_t i = 0; i < groups.size; ++i)
          m.row_groups.push_back(decode_row_group_struct(d));
        break;
      }
      case 5: {
        const ThriftList kvs = read_list_of(d, f, CompactType::struct_);
        for (std::size_t i = 0; i < kvs.size; ++i) {
          m.key_value_metadata.push_back(decode_key_value(d));
        }
        break;
      }
      case 6:
        m.created_by = d.read_binary(f);
        break;
      case 8:
        unsupported("encrypted file");
      default:
        d.skip(f);  // column_orders: ours are always TYPE_ORDER
    }
  }
  return m;
}

RowGroupMetaData decode_row_group(std::string_view bytes) {
  CompactDecoder d(bytes);
  RowGroupMetaData group = decode_row_group_struct(d);
  if (d.position() != bytes.size()) {
    throw std::runtime_error("parquet: " + std::to_string(bytes.size() - d.position()) +
                             " bytes after the row group");
  }
  return group;
}

DecodedPageHeader decode_page_header(std::string_view bytes) {
  DecodedPageHeader h;
  CompactDecoder d(bytes);
  d.begin_struct();
  for (ThriftField f; d.next_field(f);) {
    switch (f.id) {
      case 1:
        h.type = d.read_i32(f);
        break;
      case 2:
        h.uncompressed_page_size = d.read_i32(f);
        break;
      case 3:
        h.compressed_page_size = d.read_i32(f);
        break;
      case 4:
        h.crc = static_cast<std::uint32_t>(d.read_i32(f));  // an i32 holding the CRC's bits
        break;
      case 5:  // DataPageHeader
        d.begin_struct_field(f);
        for (ThriftField g; d.next_field(g);) {
          switch (g.id) {
            case 1:
              h.num_values = d.read_i32(g);
              break;
            case 2:
              h.encoding = d.read_i32(g);
              break;
            case 3:
              h.definition_level_encoding = d.read_i32(g);
              break;
            default:
              d.skip(g);  // repetition levels: flat columns have none
          }
        }
        break;
      case 7:  // DictionaryPageHeader
        d.begin_struct_field(f);
        for (ThriftField g; d.next_field(g);) {
          if (g.id == 1) {
            h.num_values = d.read_i32(g);
          } else if (g.id == 2) {
            h.encoding = d.read_i32(g);
          } else {
            d.skip(g);  // is_sorted
          }
        }
        break;
      case 8:  // DataPageHeaderV2
        d.begin_struct_field(f);
        for (ThriftField g; d.next_field(g);) {
          switch (g.id) {
            case 1:
              h.num_values = d.read_i32(g);
              break;
            case 2:
              h.num_nulls = d.read_i32(g);
              break;
            case 4:
              h.encoding = d.read_i32(g);
              break;
            case 5:
              h.definition_levels_byte_length = d.read_i32(g);
              break;
            case 6:
              h.repetition_levels_byte_length = d.read_i32(g);
              break;
            case 7:
              h.is_compressed = d.read_bool(g);
              break;
            default:
              d.skip(g);  // num_rows (flat: num_values), statistics
          }
        }
        break;
      default:
        d.skip(f);
    }
  }
  h.header_size = d.position();
  return h;
}

}  // namespace gwsweep::parquet_format
