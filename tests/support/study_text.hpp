#pragma once
// A small valid study text and the message of parsing one, shared by the study file's tests
// (tests/jobs/study_spec_test.cpp, study_spec_limits_test.cpp).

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

}  // namespace gwsweep::testing_support
