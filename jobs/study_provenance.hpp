#pragma once
// What a study's result file records so that any row can be recomputed from the file alone
// (docs/studies.md, "Provenance"): the inputs (the study and object files' text and SHA-256, the
// mesh's SHA-256), the evaluation settings as the `gwsweep eval` options that reproduce them, the
// torque frame, the wrench of every disturbance that is the same in every row, and the gwsweep
// build. The wrench of a disturbance that is drawn per sample (random bins, or mass noise at
// some grid point) is a column group of the rows instead (study_schema.hpp).

#include <cstddef>
#include <string>
#include <vector>

#include "jobs/study_spec.hpp"
#include "table/table_schema.hpp"

namespace gwsweep {

/// Whether disturbance `k`'s wrench may differ between samples: it has random bins, or some grid
/// point perturbs the masses (mass_rel_sd > 0 in [perturb] or in a swept value).
bool disturbance_is_drawn(const StudySpec& spec, std::size_t k);

/// The `gwsweep eval` options that evaluate a grasp as the study does, e.g.
/// "--model pcwf --edges 8 --ref 0,0,0 --torque-scale 40 --space projection --free fz,tx,ty".
/// Numbers are in shortest round-trip form, so the options reproduce the settings bit for bit.
std::string eval_arguments(const GraspEvalOptions& options);

/// "fx,fy,fz,tx,ty,tz" (N, N*mm about the torque reference): `gwsweep eval --disturbance`'s form.
std::string wrench_text(const Disturbance& disturbance);

/// The provenance entries of the file's key-value metadata (keys gwsweep.object_file,
/// gwsweep.object_toml, gwsweep.object_sha256, gwsweep.study_sha256, gwsweep.mesh_file and
/// gwsweep.mesh_sha256 for a mesh, gwsweep.torque_reference_mm, gwsweep.torque_scale_mm,
/// gwsweep.contact_model, gwsweep.eval_arguments, gwsweep.disturbance.<name> for each fixed
/// disturbance, gwsweep.source_commit). Reads the mesh file to hash it; throws
/// std::runtime_error naming it when it cannot.
std::vector<KeyValue> provenance_key_value_metadata(const StudySpec& spec);

}  // namespace gwsweep
