#pragma once
// The files embedded at build time (viz/tools/embed_files.cpp writes their definition). Internal
// to gwsweep_viz: read them through viz/web_assets.hpp.

#include <cstddef>

namespace gwsweep::viz::generated {

struct EmbeddedFile {
  const char* name;
  const char* data;
  std::size_t size;
};

extern const EmbeddedFile kEmbeddedFiles[];
extern const std::size_t kEmbeddedFileCount;

}  // namespace gwsweep::viz::generated
