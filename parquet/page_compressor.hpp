#pragma once
// Compresses Parquet page bodies with the file's codec. Holds one zstd context, reused for every
// page, so compressing does not allocate a context per page.

#include <memory>
#include <string>
#include <string_view>

#include "parquet/parquet_metadata.hpp"

namespace gwsweep {

class PageCompressor {
 public:
  /// `zstd_level` is used only for Codec::zstd; any level zstd accepts (1..22, negative = fast).
  PageCompressor(parquet_format::Codec codec, int zstd_level);
  ~PageCompressor();
  PageCompressor(PageCompressor&&) noexcept;
  PageCompressor& operator=(PageCompressor&&) noexcept;

  /// The page body as stored: `page` itself when uncompressed, else a view of an internal buffer
  /// that stays valid until the next call. Throws std::runtime_error if zstd fails.
  std::string_view compress(std::string_view page);

  parquet_format::Codec codec() const { return codec_; }

 private:
  struct ZstdContext;
  parquet_format::Codec codec_;
  int zstd_level_;
  std::unique_ptr<ZstdContext> zstd_;
  std::string buffer_;
};

}  // namespace gwsweep
