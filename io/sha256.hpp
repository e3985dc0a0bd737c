#pragma once
// SHA-256 of bytes, as lowercase hex: the fingerprint result files record for the inputs they
// were computed from (compare with `sha256sum FILE`). OpenSSL's libcrypto does the hashing.

#include <filesystem>
#include <string>
#include <string_view>

namespace gwsweep {

/// The SHA-256 digest of `bytes`: 64 lowercase hex digits.
std::string sha256_hex(std::string_view bytes);

/// The SHA-256 digest of the file's bytes; throws std::runtime_error naming the file when it
/// cannot be read.
std::string sha256_hex_of_file(const std::filesystem::path& path);

}  // namespace gwsweep
