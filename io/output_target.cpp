#include "io/output_target.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace gwsweep {
namespace {

// The kernel's own limit on symlinks followed in one lookup (Linux: 40); past it is a loop.
constexpr int kMaxSymlinkHops = 40;

[[noreturn]] void fail(const std::string& named, const std::string& reason) {
  throw std::runtime_error(named + ": cannot write: " + reason);
}

// Follows a chain of symlinks to the path it finally names (which may not exist yet). Each
// relative link is resolved against the directory of the link that holds it.
std::string follow_symlinks(const std::string& named) {
  std::filesystem::path current = named;
  for (int hop = 0; hop <= kMaxSymlinkHops; ++hop) {
    struct stat info {};
    if (::lstat(current.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return current.string();
    std::error_code error;
    const std::filesystem::path target = std::filesystem::read_symlink(current, error);
    if (error) fail(named, "cannot read the symlink " + current.string() + ": " + error.message());
    current = target.is_absolute() ? target : current.parent_path() / target;
  }
  fail(named, "too many levels of symbolic links (a symlink loop?)");
}

// Creates and removes an empty file beside `path`: the only check that also covers read-only
// file systems, full inode tables and root's permission bypass, short of writing the output.
void probe_directory(const std::string& named, const std::string& path) {
  std::filesystem::path directory = std::filesystem::path(path).parent_path();
  if (directory.empty()) directory = ".";
  struct stat info {};
  if (::stat(directory.c_str(), &info) != 0) {
    fail(named, "its directory " + directory.string() + " does not exist");
  }
  if (!S_ISDIR(info.st_mode)) fail(named, directory.string() + " is not a directory");
  const std::string probe = path + ".probe." + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    if (errno == EEXIST) return;  // a leftover of ours; the directory accepts files
    fail(named, std::string("cannot create a file in ") + directory.string() + ": " +
                    std::strerror(errno));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

OutputTarget resolve_output_target(const std::string& named) {
  if (named.empty()) fail("(empty name)", "no output path given");
  if (named == "-") return {OutputKind::standard_output, named, named};

  OutputTarget target{OutputKind::regular_file, named, follow_symlinks(named)};
  struct stat info {};
  if (::stat(target.path.c_str(), &info) != 0) {
    if (errno != ENOENT) fail(named, std::strerror(errno));
    probe_directory(named, target.path);  // a new file
    return target;
  }
  if (S_ISREG(info.st_mode)) {
    probe_directory(named, target.path);
    return target;
  }
  if (S_ISCHR(info.st_mode) || S_ISFIFO(info.st_mode)) {
    target.kind = OutputKind::stream;
    // A FIFO's open would block until a reader comes; a device's open is cheap and tells.
    if (S_ISCHR(info.st_mode) && ::access(target.path.c_str(), W_OK) != 0) {
      fail(named, std::strerror(errno));
    }
    return target;
  }
  if (S_ISDIR(info.st_mode)) fail(named, "it is a directory");
  if (S_ISBLK(info.st_mode)) fail(named, "it is a block device (refused: it would be overwritten)");
  fail(named, "it is not a regular file, character device or FIFO");
}

}  // namespace gwsweep
