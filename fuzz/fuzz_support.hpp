#pragma once
// What every harness in fuzz/ shares: a scratch folder for the readers that take a path, and the
// checks that turn a wrong kind of failure into a crash libFuzzer reports.
//
// A harness feeds the fuzzer's bytes to the same public function the CLI calls. The only
// acceptable failure for bad input is the documented exception (InputError for the text formats,
// std::runtime_error for Parquet) with a one-line message; anything else escaping the harness
// (std::out_of_range, std::bad_alloc, a toml++ exception, a sanitizer report) aborts the run.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

namespace gwsweep::fuzz {

/// The source tree (examples/ and the seed corpora): set by fuzz/CMakeLists.txt.
inline std::filesystem::path source_dir() { return GWSWEEP_SOURCE_DIR; }

/// A folder of this process's own, created on first use and removed at exit, so that parallel
/// fuzzing jobs never share a file.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::filesystem::path d = std::filesystem::path(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") /
                              ("gwsweep-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(scratch_dir(), ignored);
    });
    return d;
  }();
  return dir;
}

/// Writes `size` bytes at `data` to scratch_dir()/name (replacing it) and returns the path.
inline std::filesystem::path write_scratch_file(const std::string& name, const std::uint8_t* data,
                                                std::size_t size) {
  const std::filesystem::path path = scratch_dir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

/// Stops the run with `what` when `condition` is false: a broken promise of the parser (a NaN
/// accepted, an error message on two lines) is a finding like a crash.
inline void require(bool condition, std::string_view what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz harness: %.*s\n", static_cast<int>(what.size()), what.data());
    std::abort();
  }
}

/// An input the reader refused: the refusal keeps the promise every error message makes, one
/// non-empty line (the CLI prints it as is). GWSWEEP_FUZZ_VERBOSE=1 prints it, to see why a seed
/// or a finding is refused.
inline void rejected(const std::exception& e) {
  const std::string_view message = e.what();
  require(!message.empty(), "empty error message");
  require(message.find('\n') == std::string_view::npos,
          "error message on more than one line: " + std::string(message));
  static const bool verbose = std::getenv("GWSWEEP_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "rejected: %s\n", e.what());
}

}  // namespace gwsweep::fuzz
