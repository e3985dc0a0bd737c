// Fuzzes the trial-design reader (`gwsweep synthesize-trials DESIGN.toml`): parse_trial_design on
// the bytes, as load_trial_design does with the file's text. The design is placed in
// examples/trials/ (never written there), so `object = "../objects/..."` reaches the examples.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/formats/input_error.hpp"
#include "fuzz/fuzz_support.hpp"
#include "jobs/trial_synthesis.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gwsweep;
  static const std::filesystem::path source =
      fuzz::source_dir() / "examples" / "trials" / "fuzz-design.toml";
  try {
    const TrialDesign design =
        parse_trial_design(std::string(reinterpret_cast<const char*>(data), size), source);
    fuzz::require(!design.subjects.empty() && !design.disturbances.empty(),
                  "design accepted without subjects or disturbances");
    fuzz::require(
        design.trials_per_subject() >= 1 && design.trials_per_subject() <= kMaxTrialsPerSubject,
        "design accepted with a bad trial count");
  } catch (const InputError& e) {
    fuzz::rejected(e);
  }
  return 0;
}
