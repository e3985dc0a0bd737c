#include "parquet/page_compressor.hpp"

#include <zstd.h>

#include <stdexcept>

namespace gwsweep {

struct PageCompressor::ZstdContext {
  ZSTD_CCtx* context = ZSTD_createCCtx();
  ~ZstdContext() { ZSTD_freeCCtx(context); }
};

PageCompressor::PageCompressor(parquet_format::Codec codec, int zstd_level)
    : codec_(codec), zstd_level_(zstd_level) {
  if (codec_ == parquet_format::Codec::zstd) {
    zstd_ = std::make_unique<ZstdContext>();
    if (zstd_->context == nullptr) throw std::runtime_error("zstd: cannot create a context");
  }
}

PageCompressor::~PageCompressor() = default;
PageCompressor::PageCompressor(PageCompressor&&) noexcept = default;
PageCompressor& PageCompressor::operator=(PageCompressor&&) noexcept = default;

std::string_view PageCompressor::compress(std::string_view page) {
  if (codec_ == parquet_format::Codec::uncompressed) return page;
  buffer_.resize(ZSTD_compressBound(page.size()));
  // Parquet's ZSTD codec is a plain zstd frame per page.
  const std::size_t size = ZSTD_compressCCtx(zstd_->context, buffer_.data(), buffer_.size(),
                                             page.data(), page.size(), zstd_level_);
  if (ZSTD_isError(size)) {
    throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(size));
  }
  return std::string_view(buffer_.data(), size);
}

}  // namespace gwsweep
