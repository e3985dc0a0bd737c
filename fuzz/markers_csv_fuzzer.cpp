// Fuzzes the markers CSV reader (`gwsweep eval --object O.toml --markers M.csv`): read_marker_csv
// on the bytes written to a scratch file (the reader takes a path).

#include <cstddef>
#include <cstdint>

#include "engine/formats/input_error.hpp"
#include "engine/formats/marker_csv.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gwsweep;
  const std::filesystem::path path = fuzz::write_scratch_file("markers.csv", data, size);
  try {
    const MarkerFile file = read_marker_csv(path);
    fuzz::require(!file.grasps.empty(), "markers CSV accepted without a grasp");
    for (const MarkerGraspRecord& g : file.grasps) {
      fuzz::require(!g.grasp.empty() && !g.markers.empty(), "grasp without name or markers");
      for (const MarkerRecord& m : g.markers) {
        fuzz::require(!m.finger.empty() && m.marker.allFinite(), "bad marker accepted");
      }
    }
  } catch (const InputError& e) {
    fuzz::rejected(e);
  }
  return 0;
}
