// Fuzzes the `[analysis]` reader (`gwsweep analyze --analyses A.toml`, and a study's own section):
// parse_analysis_spec on the bytes.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/formats/input_error.hpp"
#include "fuzz/fuzz_support.hpp"
#include "stats/analysis_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gwsweep;
  try {
    const AnalysisSpec spec =
        parse_analysis_spec(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml");
    fuzz::require(std::isfinite(spec.level) && spec.level > 0.0 && spec.level < 1.0,
                  "analysis accepted with a level outside (0, 1)");
    for (const CompareAnalysis& c : spec.compares) {
      fuzz::require(!c.name.empty() && !c.metric.empty(), "comparison without name or metric");
    }
  } catch (const InputError& e) {
    fuzz::rejected(e);
  }
  return 0;
}
