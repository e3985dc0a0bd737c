// Fuzzes the grasps CSV reader (`gwsweep eval GRASPS.csv`): parse_grasps_csv on the bytes, the
// stream form of what read_grasps_csv does with the file.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "engine/formats/grasp_csv.hpp"
#include "engine/formats/input_error.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gwsweep;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const std::vector<GraspRecord> grasps = parse_grasps_csv(in, "fuzz.csv", 0.5);
    fuzz::require(!grasps.empty(), "grasps CSV accepted without a grasp");
    for (const GraspRecord& g : grasps) {
      fuzz::require(!g.id.empty() && !g.contacts.empty(), "grasp without id or contacts");
      for (const Contact& c : g.contacts) {
        fuzz::require(c.point.allFinite() && c.normal.allFinite(), "non-finite contact accepted");
        fuzz::require(std::abs(c.normal.norm() - 1.0) < 1e-9, "normal not normalised");
        fuzz::require(std::isfinite(c.mu) && c.mu >= 0.0, "bad mu accepted");
      }
    }
  } catch (const InputError& e) {
    fuzz::rejected(e);
  }
  return 0;
}
