#pragma once
// A row of a study's result file as the grasp it evaluated, rebuilt from the file alone (the
// provenance of docs/studies.md): the contacts and normals from the row's <F>_x .. <F>_nz
// columns, each finger's friction from mu_<F>, the evaluation settings from the metadata key
// gwsweep.eval_arguments, and each disturbance D's wrench from the row's wrench_<D>_* columns
// (drawn per sample) or from the metadata key gwsweep.disturbance.<D> (the same in every row).
// Evaluating `contacts` with `options` and `disturbances` (GraspEvaluator) gives the row's
// stored metrics bit for bit; `gwsweep plot gws --results` and `gwsweep report` draw rows so.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/evaluation/grasp_evaluation.hpp"
#include "table/row_batch.hpp"
#include "table/table_schema.hpp"

namespace gwsweep {

/// One rebuilt row, with what the file stored beside it (to show and to check).
struct ResultRowGrasp {
  std::size_t row = 0;
  std::int64_t sample = 0;
  std::int32_t grid_point = 0;
  std::optional<std::string> trial;       ///< a study of trials: the trial's id
  std::optional<std::int32_t> replicate;  ///< a study of trials: the replicate
  std::string status;                     ///< "ok", or why the row has no grasp
  std::vector<std::string> fingers;       ///< in the file's finger order
  std::vector<Contact> contacts;          ///< one per finger: point, unit inward normal, mu
  GraspEvalOptions options;
  std::vector<Disturbance> disturbances;  ///< one per q_w_<D> (linf: q_w_linf_<D>) column
  // The row's stored metrics, of the norm options.norm says: an L-infinity study stores
  // q_eps_linf and q_w_linf_<D>, and neither q_eps_signed nor n_facets (here: q_eps and -1).
  bool force_closure = false;
  double q_eps = 0.0;
  double q_eps_signed = 0.0;
  std::int32_t n_facets = 0;
  std::vector<double> q_w;  ///< parallel to `disturbances`
};

/// The rows of one result table, ready to rebuild. The constructor checks once that the table
/// and its metadata hold everything a rebuild needs (a file written before gwsweep recorded its
/// provenance lacks some), so that rebuild() cannot fail on a column.
class ResultRowGrasps {
 public:
  /// `source` names the file(s) in messages. Throws std::runtime_error "SOURCE: ..." naming the
  /// first missing column or metadata key (or one of the wrong type) and what it is for.
  ResultRowGrasps(std::string source, const TableSchema& schema, const RowBatch& rows,
                  const std::vector<KeyValue>& metadata);

  std::size_t num_rows() const { return rows_.num_rows(); }
  const std::string& source() const { return source_; }
  const GraspEvalOptions& options() const { return options_; }
  const std::vector<std::string>& disturbance_names() const { return disturbance_names_; }

  /// Row `row` (< num_rows()) as its grasp. A row whose status is not "ok" (its markers did not
  /// project) is rebuilt too; its contacts are then not a grasp, and callers say so.
  ResultRowGrasp rebuild(std::size_t row) const;

 private:
  struct WrenchSource {
    std::optional<Disturbance> fixed;      // from gwsweep.disturbance.<D>
    std::array<std::size_t, 6> columns{};  // else wrench_<D>_fx .. _tz
  };
  std::string source_;
  const TableSchema& schema_;
  const RowBatch& rows_;
  GraspEvalOptions options_;
  std::vector<std::string> fingers_;
  std::vector<std::array<std::size_t, 7>> finger_columns_;  // x y z nx ny nz mu
  std::vector<std::string> disturbance_names_;
  std::vector<std::size_t> q_w_columns_;
  std::vector<WrenchSource> wrenches_;
  std::size_t sample_ = 0, grid_point_ = 0, status_ = 0;
  std::size_t force_closure_ = 0, q_eps_ = 0, q_eps_signed_ = 0, n_facets_ = 0;
  std::optional<std::size_t> trial_, replicate_;
};

}  // namespace gwsweep
