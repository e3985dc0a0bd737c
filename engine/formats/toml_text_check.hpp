#pragma once
// The checks a TOML text passes before toml++ sees it (see toml_checked.hpp for why).

#include <filesystem>
#include <string_view>

namespace gwsweep {

/// Throws InputError `SOURCE:LINE: column C: ...` for the first of:
///  - a byte that is not part of valid UTF-8 (TOML files are UTF-8);
///  - a non-ASCII character outside quoted strings and comments: TOML 1.0 allows them nowhere
///    else, and toml++ 3.3.0 has undefined behaviour on many of them there (U+00E9, U+FEFE...);
///  - a non-ASCII character right after a backslash in a multi-line basic string ("""...""",
///    including a line-ending backslash), where toml++ 3.3.0 has the same defect.
/// Stops looking where toml++ itself reports an error first (a line break inside a one-line
/// string). A UTF-16 or UTF-32 text is refused by its byte-order mark (input_file.hpp).
void check_toml_text(std::string_view text, const std::filesystem::path& source);

}  // namespace gwsweep
