#pragma once
// UTF-8 validation for string columns: Parquet STRING must be valid UTF-8, and readers such as
// DuckDB refuse a file that breaks this, so the writer checks before anything is written.

#include <cstddef>
#include <string_view>

namespace gwsweep {

/// The byte offset of the first invalid UTF-8 sequence in `text` (overlong forms, surrogates,
/// code points above U+10FFFF and truncated sequences are invalid), or text.size() if valid.
std::size_t find_invalid_utf8(std::string_view text);

/// True when `text` is valid UTF-8.
inline bool is_valid_utf8(std::string_view text) { return find_invalid_utf8(text) == text.size(); }

}  // namespace gwsweep
