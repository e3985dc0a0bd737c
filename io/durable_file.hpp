#pragma once
// Writing output files so that nobody reads a half-written one, and so that nothing that is not
// a regular file is ever replaced (see output_target.hpp for how `--out` is classified).
//
// Two ways, one rule: the bytes go to a temporary name beside the final path and are renamed
// into place only when complete and on disk.
// - write_output / write_file_atomically: a whole file from memory (CSV tables, checkpoints).
// - PartialFile: a file that grows over a long run (Parquet results), kept under
//   "<final>.partial" so that a killed run can be resumed from it.
// Streams (character devices, FIFOs, standard output) have no name to rename over: they are
// written straight, and a PartialFile on a stream cannot be resumed.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "io/output_target.hpp"

namespace gwsweep {

/// Writes `contents` to `path` atomically: the bytes go to a new temporary file in the same
/// directory (`NAME.tmp.PID.N`, created exclusively, mode 0666 less the umask), are flushed to
/// disk, and the temporary is then renamed over `path`, replacing any file there. `path` must
/// name a regular file or nothing (resolve_output_target checks that for user-given names).
/// On failure the temporary is removed, whatever was at `path` is left untouched, and
/// std::runtime_error is thrown with a one-line message `PATH: cannot write: REASON`.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

/// Writes `contents` to `target`: atomically for a regular file, straight for a stream or
/// standard output. Throws std::runtime_error `NAMED: cannot write: REASON`.
void write_output(const OutputTarget& target, std::string_view contents);

class PartialFile {
 public:
  /// The temporary name used for `final_path`: "<final_path>.partial" (same directory, so the
  /// rename is atomic). Fixed, not random, so a later resume can find it.
  static std::string partial_path_for(const std::string& final_path);

  PartialFile() = default;
  /// A regular target: creates (or truncates a stale) "<path>.partial", mode 0666 less the umask,
  /// and locks it so two writers cannot share it. A stream or standard output: opens it for
  /// writing (no temporary, no lock). Throws std::runtime_error naming the path if it cannot be
  /// created or opened, or if another live writer (in this process or another) holds it.
  explicit PartialFile(const OutputTarget& target);
  /// Reopens an existing "<final_path>.partial" left by an earlier writer, locks it, and cuts it
  /// to its first `keep_bytes` bytes (what a checkpoint recorded; a torn tail after it goes), so
  /// writing continues there. Throws std::runtime_error naming the path if the file is missing,
  /// shorter than keep_bytes, locked by a live writer, or cannot be truncated.
  PartialFile(std::string final_path, std::uint64_t keep_bytes);
  /// Discards the partial file unless commit() or release() succeeded.
  ~PartialFile();
  PartialFile(PartialFile&& other) noexcept;
  PartialFile& operator=(PartialFile&& other) noexcept;
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;

  /// Appends `bytes`. Throws std::runtime_error naming the file on any write error.
  void write(std::string_view bytes);
  /// Flushes what was written to stable storage (fdatasync); nothing for a stream.
  void sync();
  /// Syncs, closes and renames the partial file to the final path (replacing any file there),
  /// then syncs the directory so the rename survives a crash; for a stream, closes it. Throws
  /// std::runtime_error on error, after which the destructor still removes the partial file.
  void commit();
  /// Closes the partial file and keeps it on disk (for a later resume). Never throws.
  void release() noexcept;
  /// Closes and removes the partial file now (a stream is only closed). Never throws.
  void discard() noexcept;

  bool is_open() const { return fd_ >= 0; }
  /// True when writing straight to a stream: there is no partial file to resume from.
  bool is_stream() const { return stream_; }
  /// Bytes written so far: the offset the next write lands at.
  std::uint64_t size() const { return size_; }
  const std::string& final_path() const { return final_path_; }
  /// "<final>.partial", or the stream's path.
  const std::string& partial_path() const { return partial_path_; }

 private:
  [[noreturn]] void fail(std::string_view what) const;
  void open_and_lock(int flags);
  void close_descriptor() noexcept;

  std::string final_path_;
  std::string partial_path_;
  int fd_ = -1;
  bool stream_ = false;
  std::uint64_t size_ = 0;
};

}  // namespace gwsweep
