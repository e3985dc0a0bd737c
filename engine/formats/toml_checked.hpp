#pragma once
// toml++ with its internal assertions as checks, not assumptions. Every gwsweep file includes
// toml++ through this header (never <toml++/toml.h> directly), so that every translation unit
// sees the same definitions of toml++'s inline functions.
//
// Why: toml++ 3.3.0 (Debian 12) turns its assertions into optimiser assumptions in release builds
// (TOML_ASSERT_ASSUME) and marks "impossible" branches with __builtin_unreachable
// (TOML_UNREACHABLE). Malformed input reaches some of them (`[=`, `x = [},]`, a character such as
// U+FEFE outside a string), which is undefined behaviour. Here a failed assertion or an
// unreachable branch throws TomlParserCheckFailed instead: parse_toml_text
// (engine/formats/toml_fields.hpp) turns it into an InputError. Inside a noexcept function the
// throw ends the program with std::terminate: loud and defined, never silently wrong. The
// inputs known to reach the unreachable branch are refused before parsing (toml_text_check.hpp).
// (With TOML_HEADER_ONLY the inline functions would be compiled in every file that parses; here
// they are compiled once, in toml_checked.cpp, and only the small inline accessors of toml++'s
// headers are compiled in each file, all with the same definitions.)
//
// preprocessor.h is `#pragma once` and defines these macros without `#ifndef`, and it undefines
// TOML_ASSERT under NDEBUG, so they are replaced after it and before the rest of toml++.

#include <stdexcept>

// toml++'s code is compiled once, in toml_checked.cpp (TOML_IMPLEMENTATION), not taken from
// Debian's libtomlplusplus.so, whose parser was built with the assumptions.
#if defined(TOML_SHARED_LIB) && TOML_SHARED_LIB
#error "link toml++ through gwsweep_engine, not tomlplusplus::tomlplusplus (see toml_checked.hpp)"
#endif
#ifndef TOML_HEADER_ONLY
#define TOML_HEADER_ONLY 0
#endif

#include <toml++/impl/preprocessor.h>

namespace gwsweep {

/// An internal check of toml++ failed while parsing: the input is malformed in a way toml++ 3.3.0
/// does not report by itself.
class TomlParserCheckFailed : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Throws TomlParserCheckFailed naming the failed check.
[[noreturn]] void toml_parser_check_failed(const char* check);

}  // namespace gwsweep

#undef TOML_ASSERT
#define TOML_ASSERT(expr) \
  ((expr) ? static_cast<void>(0) : ::gwsweep::toml_parser_check_failed(#expr))
#undef TOML_ASSERT_ASSUME
#define TOML_ASSERT_ASSUME(expr) TOML_ASSERT(expr)
#undef TOML_UNREACHABLE
#define TOML_UNREACHABLE ::gwsweep::toml_parser_check_failed("unreachable code reached")

#include <toml++/toml.h>
