#pragma once
// Metrics over a set of disturbances (docs/semantics.md section 11): the worst-case Q_w, the
// fraction of the members resisted and the task-wrench-space scale. A set is evaluated through
// its members: they are appended to the evaluator's disturbances after the plain ones (one Q_w
// each), and set_metrics reduces their Q_w values, so a set costs nothing beyond its members' Q_w
// and allocates nothing per grasp.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "engine/evaluation/grasp_evaluation.hpp"
#include "engine/formats/object_spec.hpp"

namespace gwsweep {

/// A set made concrete: its members in physical units (the listed wrenches, one disturbance
/// per combination of sites, or the polytope's vertices).
struct DisturbanceSet {
  std::string name;
  DisturbanceSetKind kind = DisturbanceSetKind::list;
  std::vector<Disturbance> members;  ///< non-empty
};

struct SetMetrics {
  double q_w_worst = 0.0;          ///< max over the members of Q_w (N); +inf if one is not resisted
  double resisted_fraction = 1.0;  ///< members with a finite Q_w / members
  double tws_scale = 0.0;          ///< largest s with s * (-set) in the GWS: 1 / q_w_worst
};

/// "list", "combinations" or "polytope".
const char* disturbance_set_kind_name(DisturbanceSetKind kind);

/// The reduction of the members' Q_w values (non-empty): q_w_worst = max (any +inf gives +inf),
/// resisted_fraction = finite / all, tws_scale = 1 / q_w_worst (0 when q_w_worst is +inf, +inf
/// when every member is the zero wrench). No allocation.
SetMetrics set_metrics(std::span<const double> member_q_w);

/// The members of `spec` for `object` (its torque reference and gravity): list and polytope
/// wrenches as given; for combinations, every choice of `count` distinct sites in
/// lexicographic order of their positions in `sites` (the first member puts the weights in the
/// first `count` sites), each weight at its site plus, with include_object_weight, the object's
/// own weight at its centre of mass. Members are named NAME/0, NAME/1, ...
DisturbanceSet make_disturbance_set(const DisturbanceSetSpec& spec, const ObjectSpec& object);

/// The members of a list or polytope set (spec.kind != combinations): its wrenches as given.
DisturbanceSet wrench_disturbance_set(const DisturbanceSetSpec& spec);

/// Where each set's members sit in an evaluator's disturbance list: set k's members are
/// q_w[first[k] .. first[k + 1]).
struct SetLayout {
  std::vector<std::size_t> first;  ///< sets.size() + 1 offsets
};

/// Appends every set's members to `disturbances` (after what is there) and returns their layout.
SetLayout append_set_members(std::vector<Disturbance>& disturbances,
                             std::span<const DisturbanceSet> sets);

/// set_metrics of each set of `layout` from the evaluator's full q_w (plain ones and members);
/// `out` has one slot per set. No allocation.
void reduce_sets(const SetLayout& layout, std::span<const double> q_w, std::span<SetMetrics> out);

}  // namespace gwsweep
