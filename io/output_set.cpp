#include "io/output_set.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace gwsweep {
namespace {

// fsync of the directory holding `path`, so that a rename into it survives a crash.
void sync_directory_of(const std::string& path) {
  std::filesystem::path directory = std::filesystem::path(path).parent_path();
  if (directory.empty()) directory = ".";
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // nothing more can be done; the rename itself has happened
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

OutputSet::~OutputSet() {
  if (committed_) return;
  for (const Entry& entry : entries_) std::remove(entry.staged_path.c_str());
}

OutputTarget OutputSet::stage(const OutputTarget& final_target) {
  if (!final_target.is_regular())
    throw std::invalid_argument("OutputSet::stage: '" + final_target.named +
                                "' is not a regular file; a stream cannot be staged");
  Entry entry{final_target, final_target.path + ".staged." + std::to_string(::getpid())};
  OutputTarget staged = regular_file_target(entry.staged_path);
  staged.named = final_target.named;  // messages name what the user named
  entries_.push_back(std::move(entry));
  return staged;
}

void OutputSet::commit() {
  for (const Entry& entry : entries_)
    if (::access(entry.staged_path.c_str(), F_OK) != 0)
      throw std::runtime_error(entry.final_target.named +
                               ": cannot write: its table was never written (internal error)");
  for (const Entry& entry : entries_) {
    if (std::rename(entry.staged_path.c_str(), entry.final_target.path.c_str()) != 0)
      throw std::runtime_error(entry.final_target.named +
                               ": cannot write: " + std::strerror(errno));
  }
  committed_ = true;
  for (const Entry& entry : entries_) sync_directory_of(entry.final_target.path);
}

}  // namespace gwsweep
