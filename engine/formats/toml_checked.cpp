// The one translation unit that compiles toml++'s implementation (the parser included), with the
// checks of toml_checked.hpp.
#define TOML_IMPLEMENTATION
#include "engine/formats/toml_checked.hpp"

#include <string>

namespace gwsweep {

void toml_parser_check_failed(const char* check) {
  throw TomlParserCheckFailed(std::string("toml++ check failed: ") + check);
}

}  // namespace gwsweep
