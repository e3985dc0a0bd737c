// Checks that the three places a consumer learns gwsweep's version agree: the package CMake found
// (EXPECTED_VERSION, from the consumer's CMakeLists.txt), the installed gwsweep/version.hpp, and
// the version compiled into the library (the Parquet writer's created_by). Linking the writer also
// shows that the package brings the libraries it needs (zstd, zlib, snappy).
#include <cstdio>
#include <cstring>
#include <string>

#include "gwsweep/version.hpp"
#include "parquet/parquet_writer.hpp"

int main() {
  const std::string header = std::to_string(GWSWEEP_VERSION_MAJOR) + "." +
                             std::to_string(GWSWEEP_VERSION_MINOR) + "." +
                             std::to_string(GWSWEEP_VERSION_PATCH);
  const std::string library = gwsweep::parquet_created_by();
  std::printf("gwsweep %s (commit %s), library: %s\n", GWSWEEP_VERSION, GWSWEEP_SOURCE_COMMIT,
              library.c_str());
  bool ok = true;
  if (header != GWSWEEP_VERSION || std::strcmp(GWSWEEP_VERSION, EXPECTED_VERSION) != 0) {
    std::fprintf(stderr, "version_check: header %s (%s), package %s\n", GWSWEEP_VERSION,
                 header.c_str(), EXPECTED_VERSION);
    ok = false;
  }
  if (library != std::string("gwsweep version ") + GWSWEEP_VERSION) {
    std::fprintf(stderr, "version_check: the library says '%s'\n", library.c_str());
    ok = false;
  }
  return ok ? 0 : 1;
}
