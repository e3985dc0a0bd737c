#include "parquet/page_decompressor.hpp"

#include <snappy-c.h>
#include <zlib.h>
#include <zstd.h>

#include <stdexcept>

namespace gwsweep {
namespace {

std::string_view zstd_page(std::string_view body, std::size_t size, std::string& out) {
  // A frame that records its size must record the header's; one that does not (allowed by the
  // zstd format) is held to the header's size by the output buffer.
  const unsigned long long stated = ZSTD_getFrameContentSize(body.data(), body.size());
  if (stated == ZSTD_CONTENTSIZE_ERROR) throw std::runtime_error("not a zstd frame");
  if (stated != ZSTD_CONTENTSIZE_UNKNOWN && stated != size) {
    throw std::runtime_error("zstd frame size differs from the page header");
  }
  out.resize(size);
  const std::size_t got = ZSTD_decompress(out.data(), out.size(), body.data(), body.size());
  if (ZSTD_isError(got) || got != size) {
    throw std::runtime_error("zstd page does not decompress to its stated size");
  }
  return out;
}

std::string_view snappy_page(std::string_view body, std::size_t size, std::string& out) {
  std::size_t stated = 0;
  if (snappy_uncompressed_length(body.data(), body.size(), &stated) != SNAPPY_OK) {
    throw std::runtime_error("snappy page has no valid length");
  }
  if (stated != size) {
    throw std::runtime_error("snappy page of " + std::to_string(stated) +
                             " bytes, the page header says " + std::to_string(size));
  }
  out.resize(size);
  std::size_t got = out.size();
  if (snappy_uncompress(body.data(), body.size(), out.data(), &got) != SNAPPY_OK || got != size) {
    throw std::runtime_error("snappy page is corrupt");
  }
  return out;
}

std::string_view gzip_page(std::string_view body, std::size_t size, std::string& out) {
  out.resize(size);
  z_stream stream{};
  // 15 + 32: a window of 2^15 bytes, and a gzip or zlib header detected automatically.
  if (inflateInit2(&stream, 15 + 32) != Z_OK) throw std::runtime_error("zlib: cannot start");
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(body.data()));
  stream.avail_in = static_cast<uInt>(body.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  const int status = inflate(&stream, Z_FINISH);
  const std::size_t got = stream.total_out;
  inflateEnd(&stream);
  if (status != Z_STREAM_END || got != size) {
    throw std::runtime_error("gzip page does not decompress to its stated size of " +
                             std::to_string(size) + " bytes");
  }
  return out;
}

}  // namespace

std::string_view decompress_page(parquet_format::Codec codec, std::string_view body,
                                 std::size_t uncompressed_size, std::string& out) {
  switch (codec) {
    case parquet_format::Codec::uncompressed:
      if (body.size() != uncompressed_size) {
        throw std::runtime_error("uncompressed page sizes disagree");
      }
      return body;
    case parquet_format::Codec::zstd:
      return zstd_page(body, uncompressed_size, out);
    case parquet_format::Codec::snappy:
      return snappy_page(body, uncompressed_size, out);
    case parquet_format::Codec::gzip:
      return gzip_page(body, uncompressed_size, out);
  }
  throw std::runtime_error("unknown codec");
}

}  // namespace gwsweep
