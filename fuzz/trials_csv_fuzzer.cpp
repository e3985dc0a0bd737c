// Fuzzes the trials CSV reader (`gwsweep eval --trials T.csv`, `[grasp] trials` of a study):
// read_trials_csv on the bytes written to a scratch file (the reader takes a path).

#include <cstddef>
#include <cstdint>

#include "engine/formats/input_error.hpp"
#include "engine/formats/trials_csv.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gwsweep;
  const std::filesystem::path path = fuzz::write_scratch_file("trials.csv", data, size);
  try {
    const TrialsFile file = read_trials_csv(path);
    fuzz::require(!file.trials.empty() && !file.fingers.empty(), "trials CSV accepted empty");
    for (const TrialRecord& t : file.trials) {
      fuzz::require(t.fingers.size() == file.fingers.size(), "trial with other fingers accepted");
      fuzz::require(t.factors.size() == file.factor_names.size(), "trial with missing factors");
      for (const TrialFinger& f : t.fingers) {
        fuzz::require(f.marker.allFinite(), "non-finite marker accepted");
      }
    }
  } catch (const InputError& e) {
    fuzz::rejected(e);
  }
  return 0;
}
