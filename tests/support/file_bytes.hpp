#pragma once
// The one "read a whole file" helper of the tests.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace gwsweep::testing_support {

/// Every byte of the file at `path` ("" if it cannot be opened).
inline std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace gwsweep::testing_support
