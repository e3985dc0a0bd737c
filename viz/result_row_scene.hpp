#pragma once
// The GWS picture of a row of a study's result file (gwsweep plot gws --results, and the
// report's pictures of chosen samples): the row's grasp rebuilt from the file
// (jobs/result_row_grasp.hpp) and drawn as any grasp is (viz/gws_scene.hpp), with a note that
// compares the drawn Q_eps and Q_w with the values the file stores for the row.

#include <optional>
#include <string>

#include "jobs/result_row_grasp.hpp"
#include "viz/gws_scene.hpp"

namespace gwsweep::viz {

/// "sample 12 (trial S01_01, replicate 3), grid point 4", the row's name in titles.
std::string result_row_name(const ResultRowGrasp& row);

/// The scene of `row`, titled `title`, in the file's space, or in `drawn_space` when given (a
/// study evaluated in 6d space must give one: a picture shows a 3-D space). In the file's
/// space the drawn values are the stored ones, and the note says so (or names any that differ:
/// a file written by another gwsweep build); in another space the note gives the file's values.
/// Throws std::invalid_argument for a row whose status is not "ok" (no grasp: its markers did
/// not project) and for a 6d space.
GwsScene result_row_scene(const ResultRowGrasp& row, const std::string& title,
                          const std::optional<Space>& drawn_space);

/// The space a picture of a row is drawn in when none is asked for: the file's, or for a study
/// evaluated in 6d space the paper's slice (fz, tx, ty at fx = fy = tz = 0).
Space default_drawn_space(const GraspEvalOptions& recorded);

}  // namespace gwsweep::viz
