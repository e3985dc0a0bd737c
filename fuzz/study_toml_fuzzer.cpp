// Fuzzes the study reader (`gwsweep run STUDY.toml`): parse_study_spec on the bytes, as
// load_study_spec does with the file's text. The study is placed in examples/studies/ (it is
// never written there), so its relative paths reach the example objects and trials.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/formats/input_error.hpp"
#include "fuzz/fuzz_support.hpp"
#include "jobs/study_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gwsweep;
  static const std::filesystem::path source =
      fuzz::source_dir() / "examples" / "studies" / "fuzz-input.toml";
  try {
    const StudySpec spec =
        parse_study_spec(std::string(reinterpret_cast<const char*>(data), size), source);
    fuzz::require(spec.grid_points() >= 1 && spec.samples_per_point >= 1, "empty study accepted");
    for (const Disturbance& d : spec.nominal_disturbances) {
      fuzz::require(d.force.allFinite() && d.torque.allFinite(), "non-finite disturbance");
    }
  } catch (const InputError& e) {
    fuzz::rejected(e);
  }
  return 0;
}
