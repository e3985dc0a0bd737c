#include "io/durable_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <utility>

namespace gwsweep {
namespace {

// How many temporary names to try before giving up when others already exist (left over by a
// killed run, or a concurrent writer of the same file).
constexpr int kMaxTempNameAttempts = 100;
// Permissions of a new file before the umask, as for any file a program creates.
constexpr mode_t kNewFileMode = 0666;

[[noreturn]] void fail_write(const std::string& path, const std::string& reason) {
  throw std::runtime_error(path + ": cannot write: " + reason);
}

// write(2) may write less than asked (signals, pipes, quotas): loop until done.
bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t written = ::write(fd, bytes.data(), bytes.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

// Makes a rename in `final_path`'s directory durable. Best effort: the data is complete either way.
void sync_directory_of(const std::string& final_path) {
  std::filesystem::path directory = std::filesystem::path(final_path).parent_path();
  if (directory.empty()) directory = ".";
  const int dir_fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

// Owns the temporary file until it has been renamed: closes and removes it on any early exit.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& target) {
    const std::string stem = target + ".tmp." + std::to_string(::getpid()) + ".";
    for (int attempt = 0; attempt < kMaxTempNameAttempts; ++attempt) {
      name_ = stem + std::to_string(attempt);
      fd_ = ::open(name_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, kNewFileMode);
      if (fd_ >= 0) return;
      if (errno != EEXIST) {
        name_.clear();
        fail_write(target, std::strerror(errno));
      }
    }
    name_.clear();
    fail_write(target, "no free temporary name " + stem + "N");
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!name_.empty()) ::unlink(name_.c_str());
  }

  int fd() const { return fd_; }
  const std::string& name() const { return name_; }
  // Closes the descriptor; returns false (errno set) if the close reported a write error.
  bool close() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0;
  }
  // The file now lives under another name: nothing to clean up.
  void release() { name_.clear(); }

 private:
  int fd_ = -1;
  std::string name_;
};

// Opens a stream target for writing: a duplicate of descriptor 1 for standard output (so closing
// it leaves standard output open), else the device or FIFO itself, never created or truncated.
int open_stream(const OutputTarget& target) {
  if (target.kind == OutputKind::standard_output) {
    std::cout.flush();
    return ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 0);
  }
  return ::open(target.path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  TemporaryFile temp(path.string());
  // fsync before rename: otherwise a crash could leave the new name pointing at missing data.
  if (!write_all(temp.fd(), contents) || ::fsync(temp.fd()) != 0 || !temp.close())
    fail_write(path.string(), std::strerror(errno));
  if (std::rename(temp.name().c_str(), path.c_str()) != 0)
    fail_write(path.string(), std::strerror(errno));
  temp.release();
}

void write_output(const OutputTarget& target, std::string_view contents) {
  if (target.is_regular()) {
    try {
      write_file_atomically(target.path, contents);
    } catch (const std::runtime_error& e) {
      if (target.path == target.named) throw;
      // Name the symlink the user gave as well as the file it leads to.
      throw std::runtime_error(target.named + " -> " + e.what());
    }
    return;
  }
  const std::string shown =
      target.kind == OutputKind::standard_output ? "standard output" : target.named;
  const int fd = open_stream(target);
  if (fd < 0) fail_write(shown, std::strerror(errno));
  const bool written = write_all(fd, contents);
  const int error = errno;
  if (::close(fd) != 0 || !written) fail_write(shown, std::strerror(written ? errno : error));
}

std::string PartialFile::partial_path_for(const std::string& final_path) {
  return final_path + ".partial";
}

void PartialFile::open_and_lock(int flags) {
  // No O_TRUNC: a live writer's file must not be truncated before we know it is not locked.
  fd_ = ::open(partial_path_.c_str(), O_WRONLY | O_CLOEXEC | flags, kNewFileMode);
  if (fd_ < 0) fail(flags & O_CREAT ? "cannot create" : "cannot open");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) {
      throw std::runtime_error(partial_path_ + ": another writer holds this file");
    }
    errno = error;
    fail("cannot lock");
  }
}

PartialFile::PartialFile(const OutputTarget& target) : final_path_(target.path) {
  if (!target.is_regular()) {
    stream_ = true;
    partial_path_ =
        target.kind == OutputKind::standard_output ? std::string("standard output") : target.path;
    fd_ = open_stream(target);
    if (fd_ < 0) fail("cannot open");
    return;
  }
  partial_path_ = partial_path_for(final_path_);
  open_and_lock(O_CREAT);
  // A stale partial file from a dead writer is started over (resuming is the other constructor).
  if (::ftruncate(fd_, 0) != 0) fail("cannot truncate");
}

PartialFile::PartialFile(std::string final_path, std::uint64_t keep_bytes)
    : final_path_(std::move(final_path)), partial_path_(partial_path_for(final_path_)) {
  open_and_lock(0);
  // On any failure the file is closed but kept: it is still the user's resumable run.
  try {
    struct stat info {};
    if (::fstat(fd_, &info) != 0) fail("cannot stat");
    if (static_cast<std::uint64_t>(info.st_size) < keep_bytes) {
      throw std::runtime_error(partial_path_ + ": shorter (" + std::to_string(info.st_size) +
                               " bytes) than its last checkpoint (" + std::to_string(keep_bytes) +
                               " bytes)");
    }
    if (::ftruncate(fd_, static_cast<off_t>(keep_bytes)) != 0) fail("cannot truncate");
    if (::lseek(fd_, static_cast<off_t>(keep_bytes), SEEK_SET) < 0) fail("cannot seek");
  } catch (...) {
    release();
    throw;
  }
  size_ = keep_bytes;
}

PartialFile::~PartialFile() { discard(); }

PartialFile::PartialFile(PartialFile&& other) noexcept
    : final_path_(std::move(other.final_path_)),
      partial_path_(std::move(other.partial_path_)),
      fd_(std::exchange(other.fd_, -1)),
      stream_(std::exchange(other.stream_, false)),
      size_(std::exchange(other.size_, 0)) {}

PartialFile& PartialFile::operator=(PartialFile&& other) noexcept {
  if (this != &other) {
    discard();
    final_path_ = std::move(other.final_path_);
    partial_path_ = std::move(other.partial_path_);
    fd_ = std::exchange(other.fd_, -1);
    stream_ = std::exchange(other.stream_, false);
    size_ = std::exchange(other.size_, 0);
  }
  return *this;
}

void PartialFile::fail(std::string_view what) const {
  throw std::runtime_error(partial_path_ + ": " + std::string(what) + ": " + std::strerror(errno));
}

void PartialFile::write(std::string_view bytes) {
  if (fd_ < 0) throw std::logic_error(partial_path_ + ": write after close");
  while (!bytes.empty()) {
    const ssize_t written = ::write(fd_, bytes.data(), bytes.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    bytes.remove_prefix(static_cast<std::size_t>(written));
    size_ += static_cast<std::uint64_t>(written);
  }
}

void PartialFile::sync() {
  if (fd_ < 0) throw std::logic_error(partial_path_ + ": sync after close");
  if (stream_) return;  // pipes and devices have no stable storage to flush to
  if (::fdatasync(fd_) != 0) fail("fdatasync failed");
}

void PartialFile::close_descriptor() noexcept {
  ::close(fd_);
  fd_ = -1;
}

void PartialFile::commit() {
  if (fd_ < 0) throw std::logic_error(partial_path_ + ": commit after close");
  if (stream_) {
    const int fd = std::exchange(fd_, -1);
    if (::close(fd) != 0) fail("close failed");
    return;
  }
  if (::fsync(fd_) != 0) fail("fsync failed");
  if (::rename(partial_path_.c_str(), final_path_.c_str()) != 0) {
    fail("cannot rename to " + final_path_);
  }
  // The lock goes with the descriptor; the file now lives under its final name.
  close_descriptor();
  sync_directory_of(final_path_);
}

void PartialFile::release() noexcept {
  if (fd_ < 0) return;
  close_descriptor();
}

void PartialFile::discard() noexcept {
  if (fd_ < 0) return;
  // Unlink while still holding the lock, so no other writer can have taken the name over.
  if (!stream_) ::unlink(partial_path_.c_str());
  close_descriptor();
}

}  // namespace gwsweep
