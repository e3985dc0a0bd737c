#pragma once
// The columns of a study's result file, defined once: study_schema() lists them (names, types,
// units, descriptions) and append_sample_row() fills one row in exactly that order.
//
// Columns, in file order (F = finger names, D = disturbance names, A = swept parameters):
//   sample (int64), grid_point (int32), grid_<A> (double; mm for marker_sigma),
//   marker_sigma (mm), mu_<F>, mass_<D>_g (g, drawn total mass), sites_<R> (string, for each
//   random-bins disturbance R: the drawn sites joined by '+'), wrench_<V>_fx .. _fz (N) and
//   wrench_<V>_tx .. _tz (N*mm about the torque reference) for each disturbance V drawn per sample
//   (disturbance_is_drawn: the others' wrenches are in the metadata),
//   <F>_x, <F>_y, <F>_z (mm, contact point), <F>_nx, <F>_ny, <F>_nz (unit inward normal),
//   force_closure (bool), q_eps (N), q_eps_signed (N), n_facets (int32), q_w_<D> (N, +inf when
//   the grasp cannot resist D), status (string: ok / projection_failed).
// With [metrics] norm = "linf" the metric columns are eval --norm linf's: force_closure,
// q_eps_linf, q_w_linf_<D> (and q_w_linf_applied); no q_eps_signed, no n_facets.

#include <string>
#include <vector>

#include "table/table_schema.hpp"
#include "table/row_batch.hpp"
#include "jobs/study_sample.hpp"
#include "jobs/study_spec.hpp"

namespace gwsweep {

/// "q_w_" or, for the L-infinity norm, "q_w_linf_": the prefix of the Q_w columns.
std::string q_w_column_prefix(const StudySpec& spec);

/// The result schema of `spec`.
TableSchema study_schema(const StudySpec& spec);

/// Appends `record` as one row to `batch` (made by RowBatch::for_schema(study_schema(spec))).
void append_sample_row(const StudySpec& spec, const SampleRecord& record, RowBatch& batch);

/// Key-value metadata of a study's file: gwsweep.study_file (its absolute path, so that a
/// resume may spell it differently), gwsweep.study_toml (its full text), gwsweep.seed,
/// gwsweep.total_samples, gwsweep.version, then provenance_key_value_metadata(spec)
/// (jobs/study_provenance.hpp).
std::vector<KeyValue> study_key_value_metadata(const StudySpec& spec);

}  // namespace gwsweep
