#pragma once
// The one way input readers open their files. Whatever is at the path (a directory, a FIFO, a
// device, a symbolic link loop, an unreadable file, a UTF-16 text) gets one clear InputError that
// names the path and says what is there, before any parsing: a reader never blocks on a FIFO,
// never reports a directory as an "empty file", and never lets a raw filesystem_error out.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace gwsweep {

/// The largest text input file read whole (object, study and analysis TOML files): far above any
/// real one, low enough that a wrong path to a huge file fails at once instead of filling memory.
inline constexpr std::uintmax_t kMaxTextInputBytes = std::uintmax_t{64} << 20;

/// Throws InputError `PATH: cannot open KIND: REASON` unless `path` names (possibly through
/// symbolic links) a regular file this process may read. `kind` is what the file is to the user,
/// e.g. "marker file". The reasons: no such file, a directory, a FIFO, a device, a socket, a
/// symbolic link loop, permission denied, a parent that is not a directory, a name too long.
void require_readable_file(const std::filesystem::path& path, std::string_view kind);

/// Why `path` cannot be read as an input file ("no such file", "the file name is too long", "it is
/// a directory, not a file", "the path holds a NUL byte", ...), or "" when require_readable_file
/// would accept it. For a reader that reports a file named inside another (a study's `object = `)
/// at the line that names it. Never throws for what is at the path (std::filesystem::exists
/// throws filesystem_error for a name too long or a permission problem: never use it on a path
/// from an input).
std::string unreadable_file_reason(const std::filesystem::path& path);

/// An input stream on `path` after require_readable_file: for readers that go line by line.
std::ifstream open_input_file(const std::filesystem::path& path, std::string_view kind);

/// The whole of `path` (after require_readable_file), refused when larger than `max_bytes`, and
/// checked by reject_unsupported_encoding.
std::string read_input_text(const std::filesystem::path& path, std::string_view kind,
                            std::uintmax_t max_bytes = kMaxTextInputBytes);

/// Refuses a text that is UTF-16 or UTF-32 (by its byte-order mark): `PATH: KIND is UTF-16
/// (byte-order mark FF FE): not supported, save it as UTF-8`. `start` is the file's first bytes
/// (at least 4 when the file has them). A UTF-8 byte-order mark is accepted; the readers skip it.
void reject_unsupported_encoding(std::string_view start, const std::filesystem::path& path,
                                 std::string_view kind);

/// `start` without a leading UTF-8 byte-order mark (EF BB BF), which the readers accept and skip.
std::string_view without_utf8_bom(std::string_view start);

}  // namespace gwsweep

namespace gwsweep {

/// Refuses a line of a text file that holds a NUL byte: `PATH:LINE: ... NUL byte at column C`,
/// which is what a UTF-16 file without a byte-order mark, or a binary file, looks like.
void reject_nul_bytes(std::string_view line, const std::filesystem::path& path, long line_no);

}  // namespace gwsweep
