#pragma once
// Counter-based random numbers for Monte Carlo samples (docs/semantics.md section 8): every number a
// sample uses is a pure function of (study seed, sample index, stream name, draw position), so
// results do not depend on thread count, scheduling or resume.
//
// Construction: Random123's Philox4x64-10 block cipher, key = {seed, fnv1a64(stream name)},
// counter = {sample index, block number, 0, 0}. Each block yields four 64-bit words, used in
// order. A uniform is the top 53 bits of a word, offset by half a step: (k + 0.5) * 2^-53, which
// lies strictly inside (0, 1). A standard normal pair comes from two uniforms by Box-Muller,
// z0 = sqrt(-2 ln u1) cos(2 pi u2), z1 = sqrt(-2 ln u1) sin(2 pi u2); normal() returns z0, then z1
// on the next call. (The values rely on the C library's log, cos and sin, so they are identical on
// one platform, and may differ in the last bits across C libraries.)

#include <array>
#include <cstdint>
#include <string_view>

namespace gwsweep {

/// 64-bit FNV-1a hash of a stream name: the second half of the Philox key. `h` continues a hash,
/// so stream_name_hash("b", stream_name_hash("a")) == stream_name_hash("ab").
constexpr std::uint64_t stream_name_hash(std::string_view name,
                                         std::uint64_t h = 0xcbf29ce484222325ull) {
  for (char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

/// The hash of the stream name "<prefix>/<name>", without building the string.
constexpr std::uint64_t stream_name_hash(std::string_view prefix, std::string_view name) {
  return stream_name_hash(name, stream_name_hash("/", stream_name_hash(prefix)));
}

/// The random numbers of one (seed, sample, stream). Cheap to construct (no allocation, no
/// state beyond a block of four words); make one per stream where it is needed.
class SampleStream {
 public:
  SampleStream(std::uint64_t seed, std::uint64_t sample, std::string_view stream);
  /// The same, from the stream name's hash (stream_name_hash).
  SampleStream(std::uint64_t seed, std::uint64_t sample, std::uint64_t stream_hash);

  /// The next raw 64-bit word.
  std::uint64_t next_u64();
  /// Uniform in the open interval (0, 1).
  double uniform();
  /// Standard normal N(0, 1).
  double normal();

 private:
  std::uint64_t seed_;
  std::uint64_t stream_hash_;
  std::uint64_t sample_;
  std::uint64_t block_ = 0;
  std::array<std::uint64_t, 4> words_{};
  int used_ = 4;  // words of the current block already handed out
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

}  // namespace gwsweep
