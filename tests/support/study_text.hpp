#pragma once
// A small valid study text and the message of parsing one, shared by the study file's tests
// (tests/jobs/study_spec_test.cpp, study_spec_limits_test.cpp).

#include <cstdint>
#include <string>

#include "engine/formats/input_error.hpp"
#include "jobs/study_spec.hpp"

namespace gwsweep::testing_support {

/// The reference apparatus's object file.
inline const std::string& reference_object_path() {
  static const std::string path =
      std::string(GWSWEEP_SOURCE_DIR) + "/examples/objects/reference_apparatus.toml";
  return path;
}

/// A valid study of three markers on the reference apparatus: `top` is inserted before the
/// first table, `tables` after the [grasp] table (and after [disturbances] D1, D4 when
/// `with_disturbances`).
inline std::string minimal_study_text(const std::string& top, const std::string& tables,
                                      bool with_disturbances) {
  std::string text =
      "seed = 7\nobject = \"" + reference_object_path() + "\"\nsamples_per_point = 10\n" + top;
  text +=
      "[grasp]\nmarkers = [{finger = \"thumb\", position = [-44, 0, -15]},\n"
      "  {finger = \"index\", position = [22, 38, -15]},\n"
      "  {finger = \"middle\", position = [22, -38, -15]}]\n";
  if (with_disturbances) text += "[disturbances]\nnames = [\"D1\", \"D4\"]\n";
  return text + tables;
}

/// The InputError message of parsing `text` as a study, or "" when it parses.
inline std::string study_error_of(const std::string& text) {
  try {
    parse_study_spec(text, "study.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// A 6-D tripod study on the reference apparatus with every kind of perturbation: mu drawn per
/// finger, marker noise swept, disturbance masses perturbed, two weights in random bins.
inline std::string rich_study_text(std::uint64_t samples_per_point, std::uint64_t seed = 5) {
  return "seed = " + std::to_string(seed) + "\nobject = \"" + std::string(GWSWEEP_SOURCE_DIR) +
         "/examples/objects/reference_apparatus.toml\"\nsamples_per_point = " +
         std::to_string(samples_per_point) +
         "\n[contact]\nmodel = \"pcwf\"\n[space]\nkind = \"6d\"\n"
         "[grasp]\nmarkers = [{finger = \"thumb\", position = [-41.35, 0, -15.05]},\n"
         "  {finger = \"index\", position = [20.67, 35.81, -15.05]},\n"
         "  {finger = \"middle\", position = [20.67, -35.81, -15.05]}]\n"
         "[disturbances]\nnames = [\"D1\", \"D4\"]\n"
         "[disturbances.extra.light]\nmasses = [{site = \"bin2\", mass_g = 50}]\n"
         "[disturbances.random.R2]\nsites = [\"bin0\", \"bin1\", \"bin2\", \"bin3\", \"bin4\", "
         "\"bin5\"]\ncount = 2\nmass_g = 100\n"
         "[perturb]\nmass_rel_sd = 0.05\nmu = {dist = \"uniform\", lo = 0.3, hi = 0.9}\n"
         "[perturb.mu_per_finger]\n"
         "thumb = {dist = \"truncated_normal\", mean = 0.6, sd = 0.2, lo = 0.2, hi = 1.2}\n"
         "[sweep]\nmarker_sigma = [0, 2]\n";
}

}  // namespace gwsweep::testing_support
