#pragma once
// The table `gwsweep eval` writes: one CSV row of metrics per grasp.
//
//   grasp,force_closure,q_eps,q_eps_signed,n_facets,q_w_<D1>,...,q_w_<Dk>
//        [,<F>_x,<F>_y,<F>_z,<F>_nx,<F>_ny,<F>_nz,<F>_marker_distance for every finger F]
//
// or, for the L-infinity norm (EvalTableLayout::linf), grasp,force_closure,q_eps_linf,
// q_w_linf_<D1>,...,q_w_linf_<Dk>[, the same contact columns].
//
// force_closure is 0 or 1, n_facets an integer, every other number is printed in the shortest
// form that reads back to the same double (std::to_chars without a precision: 0.1, not
// 0.10000000000000001; 1e+22); +inf (a disturbance the grasp cannot resist) is printed as `inf`. Q_w columns follow the order the disturbances
// were given; each is named by its label: a disturbance's name from an object file, or its
// 0-based position among all the disturbances for a numeric one (so a table of numeric
// disturbances only has q_w_0..q_w_{k-1}). The contact columns, present only for grasps built from
// markers, give per finger the projected contact point (mm), its unit inward normal and the
// distance from the marker to it (mm), fingers in the order the layout lists them; a contact
// coordinate that is -0 prints as 0. Lines end with '\n'.
//
// Disturbance sets (EvalTableLayout::set_labels, docs/semantics.md section 11) add three columns
// each after the Q_w block: q_w_worst_<S>, resisted_fraction_<S>, tws_scale_<S> (linf:
// q_w_worst_linf_<S>, resisted_fraction_linf_<S>, tws_scale_linf_<S>), reduced from the set's
// members' Q_w, which a row carries after its labelled ones (EvalRow::q_w).

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "kernels/grasp_quality.hpp"

namespace gwsweep {

/// The contact columns of one finger of one grasp (grasps built from markers).
struct EvalContact {
  Vec3 point = Vec3::Zero();           ///< projected contact point, mm
  Vec3 inward_normal = Vec3::UnitZ();  ///< unit
  double marker_distance = 0.0;        ///< |marker - point|, mm
};

/// One grasp's results: its id, the kernel's metrics, one Q_w per disturbance and, for grasps
/// built from markers, one EvalContact per finger of the layout (empty otherwise).
struct EvalRow {
  std::string grasp;
  QualityResult quality;
  /// One per disturbance label, then one per member of each set of the layout, set after set.
  std::vector<double> q_w;
  std::vector<EvalContact> contacts;
  std::vector<std::string> factors;  ///< trials: one value per layout factor
  double q_w_applied = 0.0;          ///< trials with an applied disturbance: its Q_w
};

/// What varies between tables: the id column's name, the factor columns after it (trials), the
/// Q_w column labels (q_w_<label>, in order), whether a q_w_applied column follows them, and the
/// fingers with contact columns (none for grasps given as contacts).
struct EvalTableLayout {
  std::string id_column = "grasp";
  std::vector<std::string> factor_names;
  std::vector<std::string> disturbance_labels;
  bool applied = false;
  std::vector<std::string> fingers;
  /// The L-infinity norm's columns (eval --norm linf): force_closure,q_eps_linf, then
  /// q_w_linf_<label> (and q_w_linf_applied); q_eps_signed and n_facets are left out (the origin
  /// is always in the L-infinity GWS, and its facets are not counted).
  bool linf = false;
  /// Disturbance sets: their labels (a set's name, or its 0-based position among the sets) and
  /// how many members each has (> 0), in column order.
  std::vector<std::string> set_labels;
  std::vector<std::size_t> set_members;
};

/// The three columns of a set labelled `label` (eval and studies alike): q_w_worst_<label>,
/// resisted_fraction_<label>, tws_scale_<label>, or for linf q_w_worst_linf_<label>,
/// resisted_fraction_linf_<label>, tws_scale_linf_<label>.
struct SetColumnNames {
  std::string q_w_worst, resisted_fraction, tws_scale;
};
SetColumnNames set_column_names(const std::string& label, bool linf);

/// The layout of `disturbance_count` numeric disturbances and no contact columns: labels
/// "0".."k-1".
EvalTableLayout indexed_layout(std::size_t disturbance_count);

/// The column names in output order. The single definition of the schema: the writer and the
/// tests use it.
std::vector<std::string> eval_table_columns(const EvalTableLayout& layout);

/// eval_table_columns(indexed_layout(disturbance_count)).
std::vector<std::string> eval_table_columns(std::size_t disturbance_count);

/// The first column name that occurs more than once in eval_table_columns(layout) (a disturbance
/// label or finger name that clashes with another column), or nullopt when all differ.
std::optional<std::string> duplicate_eval_column(const EvalTableLayout& layout);

/// A double as the table prints it: the shortest decimal text that reads back to the same
/// double (C locale); `inf`, `-inf` and `nan` for the non-finite values.
std::string format_metric(double value);

/// The header line (with its '\n'). Throws std::invalid_argument if two columns would have the
/// same name (duplicate_eval_column).
std::string eval_table_header(const EvalTableLayout& layout);

/// Appends one row (with its '\n') to `out`: the streaming form of write_eval_table, for rows
/// formatted in parallel and written in order. Throws std::invalid_argument, appending nothing,
/// if the row does not match the layout (one Q_w per label, one factor per factor name, one
/// EvalContact per finger).
void append_eval_row(std::string& out, const EvalRow& row, const EvalTableLayout& layout);

/// Writes the header and one row per element of `rows`, in order.
/// Grasp ids and column names containing a comma, quote or line break are quoted as RFC 4180 says.
/// Throws std::invalid_argument if a row does not have exactly one Q_w value per disturbance label
/// and one EvalContact per finger of `layout`, or if two columns would have the same name
/// (duplicate_eval_column); nothing is written then. Stream errors are left in the stream's state
/// for the caller to check.
void write_eval_table(std::ostream& out, std::span<const EvalRow> rows,
                      const EvalTableLayout& layout);

/// write_eval_table(out, rows, indexed_layout(disturbance_count)).
void write_eval_table(std::ostream& out, std::span<const EvalRow> rows,
                      std::size_t disturbance_count);

}  // namespace gwsweep
