#pragma once
// Reading back the evaluation settings a study's result file records in its metadata key
// `gwsweep.eval_arguments` (jobs/study_provenance.hpp, eval_arguments): the `gwsweep eval`
// options that evaluate a row exactly as the study did. This is their inverse, for the programs
// that rebuild a row's grasp from the file alone (jobs/result_row_grasp.hpp), so that they need
// neither the command-line parser nor the study file.
//
// The text is machine-written, so the reader is strict: only the options eval_arguments writes,
// each at most once, with values in its form; anything else is refused, naming the token.

#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/evaluation/grasp_evaluation.hpp"

namespace gwsweep {

/// The settings of `text`, e.g. "--model pcwf --edges 8 --ref 0,0,0 --torque-scale 40 --space
/// slice --free fz,tx,ty --slice-at 0,0,0". Numbers read back bit for bit (they are written in
/// shortest round-trip form). Options eval_arguments leaves out keep GraspEvalOptions' defaults.
/// Throws std::invalid_argument saying which token is wrong.
GraspEvalOptions parse_recorded_eval_arguments(std::string_view text);

}  // namespace gwsweep
