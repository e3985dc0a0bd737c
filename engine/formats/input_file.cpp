#include "engine/formats/input_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <iterator>

#include "engine/formats/input_error.hpp"

namespace gwsweep {
namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

std::string cannot_open(std::string_view kind, std::string_view reason) {
  std::string message = "cannot open ";
  message += kind;
  message += ": ";
  message += reason;
  return message;
}

// What stat's errno means to someone who typed the path.
std::string reason_for_errno(int error) {
  switch (error) {
    case ENOENT:
      return "no such file";
    case ELOOP:
      return "too many levels of symbolic links (a symbolic link loop?)";
    case EACCES:
      return "permission denied";
    case ENOTDIR:
      return "a component of the path is not a directory";
    case ENAMETOOLONG:
      return "the file name is too long";
    default:
      return std::strerror(error);
  }
}

// Why a file of this type cannot be read as an input file, or "" for a regular file.
std::string reason_for_type(mode_t mode) {
  if (S_ISREG(mode)) return {};
  if (S_ISDIR(mode)) return "it is a directory, not a file";
  // A FIFO or a terminal would block the reader, a device could be endless: refused outright.
  if (S_ISFIFO(mode)) return "it is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "it is a device, not a regular file";
  if (S_ISSOCK(mode)) return "it is a socket, not a regular file";
  return "it is not a regular file";
}

}  // namespace

std::string unreadable_file_reason(const std::filesystem::path& path) {
  // A NUL byte (a TOML string may hold \u0000) would cut the name short for the system calls
  // below, which would then look at another file than the one named.
  if (path.native().find('\0') != std::string::npos) return "the path holds a NUL byte";
  // stat (not lstat): a symbolic link is followed, and a loop reports ELOOP.
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return reason_for_errno(errno);
  if (std::string reason = reason_for_type(info.st_mode); !reason.empty()) return reason;
  if (::access(path.c_str(), R_OK) != 0) return reason_for_errno(errno);
  return {};
}

void require_readable_file(const std::filesystem::path& path, std::string_view kind) {
  if (const std::string reason = unreadable_file_reason(path); !reason.empty())
    throw InputError(path.string(), cannot_open(kind, reason));
}

std::ifstream open_input_file(const std::filesystem::path& path, std::string_view kind) {
  require_readable_file(path, kind);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), cannot_open(kind, reason_for_errno(errno)));
  return in;
}

std::string read_input_text(const std::filesystem::path& path, std::string_view kind,
                            std::uintmax_t max_bytes) {
  std::ifstream in = open_input_file(path, kind);
  std::string text;
  // Read at most one byte more than allowed: enough to know the file is too large.
  std::istreambuf_iterator<char> it(in), end;
  for (; it != end && text.size() <= max_bytes; ++it) text.push_back(*it);
  if (in.bad()) throw InputError(path.string(), std::string("read error in ") + std::string(kind));
  if (text.size() > max_bytes)
    throw InputError(path.string(), std::string(kind) + " is larger than " +
                                        std::to_string(max_bytes >> 20) + " MiB");
  reject_unsupported_encoding(text, path, kind);
  return text;
}

void reject_unsupported_encoding(std::string_view start, const std::filesystem::path& path,
                                 std::string_view kind) {
  const auto starts_with = [&](std::string_view prefix) {
    return start.substr(0, prefix.size()) == prefix;
  };
  const char* encoding = nullptr;
  const char* mark = nullptr;
  // UTF-32 first: its little-endian mark begins with UTF-16's.
  if (starts_with(std::string_view("\xFF\xFE\0\0", 4))) {
    encoding = "UTF-32";
    mark = "FF FE 00 00";
  } else if (starts_with(std::string_view("\0\0\xFE\xFF", 4))) {
    encoding = "UTF-32";
    mark = "00 00 FE FF";
  } else if (starts_with("\xFF\xFE")) {
    encoding = "UTF-16";
    mark = "FF FE";
  } else if (starts_with("\xFE\xFF")) {
    encoding = "UTF-16";
    mark = "FE FF";
  }
  if (encoding == nullptr) return;
  throw InputError(path.string(), std::string(kind) + " is " + encoding + " (byte-order mark " +
                                      mark + "): " + encoding +
                                      " is not supported, save it as UTF-8");
}

std::string_view without_utf8_bom(std::string_view start) {
  if (start.substr(0, kUtf8Bom.size()) == kUtf8Bom) start.remove_prefix(kUtf8Bom.size());
  return start;
}

}  // namespace gwsweep

namespace gwsweep {

void reject_nul_bytes(std::string_view line, const std::filesystem::path& path, long line_no) {
  const std::size_t nul = line.find('\0');
  if (nul == std::string_view::npos) return;
  throw InputError(path.string(), line_no > INT_MAX ? INT_MAX : static_cast<int>(line_no),
                   "NUL byte at column " + std::to_string(nul + 1) +
                       ": the file is binary or UTF-16 (save it as UTF-8 text)");
}

}  // namespace gwsweep
