#include "jobs/study_schema.hpp"

#include <filesystem>

#include "gwsweep/version.hpp"
#include "engine/formats/eval_table.hpp"
#include "jobs/study_provenance.hpp"
#include "parquet/parquet_writer.hpp"

namespace gwsweep {

std::string q_w_column_prefix(const StudySpec& spec) {
  return spec.eval.norm == GwsNorm::linf ? "q_w_linf_" : "q_w_";
}

TableSchema study_schema(const StudySpec& spec) {
  TableSchema s;
  s.push_back(int64_column("sample", "", "sample index: grid_point * samples_per_point + k"));
  s.push_back(int32_column("grid_point", "", "index of the sweep grid point (first axis slowest)"));
  if (spec.trials) {
    s.push_back(string_column("trial", "the trial's id in the trials file"));
    s.push_back(int32_column("replicate", "", "replicate of the trial at this grid point"));
    for (const std::string& factor : spec.trials->factor_names) {
      s.push_back(string_column(factor, "factor of the trial (from the trials file)"));
    }
  }
  for (const SweepAxis& axis : spec.sweep) {
    s.push_back(double_column(std::string("grid_") + sweep_parameter_name(axis.parameter),
                              sweep_parameter_unit(axis.parameter),
                              "swept value at this grid point"));
  }
  s.push_back(double_column("marker_sigma", "mm", "sd of the isotropic marker noise"));
  for (const StudyFinger& f : spec.fingers) {
    s.push_back(double_column("mu_" + f.name, "", "friction coefficient drawn for " + f.name));
  }
  for (const DisturbanceSpec& d : spec.disturbances) {
    s.push_back(
        double_column("mass_" + d.name + "_g", "g", "total drawn mass of disturbance " + d.name));
  }
  for (std::size_t k = 0; k < spec.disturbances.size(); ++k) {
    if (!spec.random_bins[k]) continue;
    s.push_back(string_column("sites_" + spec.disturbances[k].name,
                              "sites drawn for " + spec.disturbances[k].name + ", joined by '+'"));
  }
  for (std::size_t k = 0; k < spec.disturbances.size(); ++k) {
    if (!disturbance_is_drawn(spec, k)) continue;
    const std::string& name = spec.disturbances[k].name;
    for (const char* axis : {"fx", "fy", "fz"}) {
      s.push_back(
          double_column("wrench_" + name + "_" + axis, "N", "drawn force of disturbance " + name));
    }
    for (const char* axis : {"tx", "ty", "tz"}) {
      s.push_back(
          double_column("wrench_" + name + "_" + axis, "N*mm",
                        "drawn torque of disturbance " + name + " about the torque reference"));
    }
  }
  for (const StudyFinger& f : spec.fingers) {
    for (const char* axis : {"x", "y", "z"}) {
      s.push_back(double_column(f.name + "_" + axis, "mm", "contact point of " + f.name));
    }
  }
  for (const StudyFinger& f : spec.fingers) {
    for (const char* axis : {"nx", "ny", "nz"}) {
      s.push_back(double_column(f.name + "_" + axis, "", "unit inward normal at " + f.name));
    }
  }
  if (spec.eval.norm == GwsNorm::linf) {
    // The names eval --norm linf writes; no q_eps_signed (the origin is always in the L-infinity
    // GWS) and no n_facets (its facets are not counted).
    s.push_back(
        bool_column("force_closure", "L-infinity GWS full-dimensional and q_eps_linf > tolerance"));
    s.push_back(double_column("q_eps_linf", "N",
                              "radius of the largest origin-centred ball in the L-infinity GWS"));
  } else {
    s.push_back(bool_column("force_closure", "hull full-dimensional and q_eps_signed > tolerance"));
    s.push_back(double_column("q_eps", "N", "max(0, q_eps_signed)"));
    s.push_back(double_column("q_eps_signed", "N", "min over facets of -offset"));
    s.push_back(int32_column("n_facets", "", "hull facets after merging coplanar simplices"));
  }
  const std::string q_w = q_w_column_prefix(spec);
  const std::string force = spec.eval.norm == GwsNorm::linf
                                ? "least largest single-contact normal force resisting "
                                : "minimum total normal force resisting ";
  for (const DisturbanceSpec& d : spec.disturbances) {
    s.push_back(double_column(q_w + d.name, "N", force + d.name + " (+inf: cannot)"));
  }
  if (!spec.trial_applied.empty()) {
    s.push_back(double_column(q_w + "applied", "N",
                              "Q_w of the disturbance the trial was lifted against (factor " +
                                  spec.applied_factor + ")"));
  }
  for (const DisturbanceSet& set : spec.disturbance_sets) {
    const std::string kind = disturbance_set_kind_name(set.kind);
    const SetColumnNames names = set_column_names(set.name, spec.eval.norm == GwsNorm::linf);
    s.push_back(double_column(names.q_w_worst, "N",
                              "largest Q_w over the members of " + kind + " set " + set.name +
                                  " (+inf: one is not resisted)"));
    s.push_back(
        double_column(names.resisted_fraction, "",
                      "fraction of the members of " + set.name + " resisted" +
                          (set.kind == DisturbanceSetKind::polytope ? " (its vertices)" : "")));
    s.push_back(double_column(
        names.tws_scale, "",
        "largest s with s * (-" + set.name + ") inside the GWS: 1 / " + names.q_w_worst));
  }
  s.push_back(string_column("status", "ok, or why the sample has no metrics (projection_failed)"));
  return s;
}

void append_sample_row(const StudySpec& spec, const SampleRecord& r, RowBatch& batch) {
  const DrawnSample& d = r.drawn;
  std::size_t c = 0;
  const auto put = [&](double v) { batch.values<double>(c++).push_back(v); };
  batch.values<std::int64_t>(c++).push_back(static_cast<std::int64_t>(d.index));
  batch.values<std::int32_t>(c++).push_back(static_cast<std::int32_t>(d.grid.index));
  const TrialRecord* trial = spec.trials ? &spec.trials->trials[d.trial.trial] : nullptr;
  if (trial) {
    batch.values<std::string>(c++).push_back(trial->id);
    batch.values<std::int32_t>(c++).push_back(static_cast<std::int32_t>(d.trial.replicate));
    for (const std::string& value : trial->factors) batch.values<std::string>(c++).push_back(value);
  }
  for (double v : d.grid.axis_values) put(v);
  put(d.grid.marker_sigma);
  for (double mu : d.mu) put(mu);
  for (double m : d.masses_g) put(m);
  for (std::size_t k = 0; k < d.bins.size(); ++k) {
    if (!spec.random_bins[k]) continue;
    std::string& text = batch.values<std::string>(c++).emplace_back();
    for (int i : d.bins[k]) {
      if (!text.empty()) text += '+';
      text += spec.random_bins[k]->sites[static_cast<std::size_t>(i)].name;
    }
  }
  for (std::size_t k = 0; k < d.disturbances.size(); ++k) {
    if (!disturbance_is_drawn(spec, k)) continue;
    for (int i = 0; i < 3; ++i) put(d.disturbances[k].force[i]);
    for (int i = 0; i < 3; ++i) put(d.disturbances[k].torque[i]);
  }
  for (const Contact& contact : d.contacts) {
    for (int k = 0; k < 3; ++k) put(contact.point[k]);
  }
  for (const Contact& contact : d.contacts) {
    for (int k = 0; k < 3; ++k) put(contact.normal[k]);
  }
  batch.values<bool>(c++).push_back(r.quality.force_closure);
  put(r.quality.q_eps);
  if (spec.eval.norm != GwsNorm::linf) {
    put(r.quality.q_eps_signed);
    batch.values<std::int32_t>(c++).push_back(r.quality.n_facets);
  }
  for (std::size_t k = 0; k < spec.disturbances.size(); ++k) put(r.q_w[k]);
  if (!spec.trial_applied.empty())
    put(r.q_w[static_cast<std::size_t>(spec.trial_applied[d.trial.trial])]);
  for (const SetMetrics& m : r.sets) {
    put(m.q_w_worst);
    put(m.resisted_fraction);
    put(m.tws_scale);
  }
  batch.values<std::string>(c++).emplace_back(sample_status_name(d.status));
}

std::vector<KeyValue> study_key_value_metadata(const StudySpec& spec) {
  std::vector<KeyValue> out = {
      {"gwsweep.study_file", std::filesystem::absolute(spec.source).lexically_normal().string()},
      {"gwsweep.study_toml", spec.text},
      {"gwsweep.seed", std::to_string(spec.seed)},
      {"gwsweep.total_samples", std::to_string(spec.total_samples())},
      {"gwsweep.version", GWSWEEP_VERSION},
  };
  for (KeyValue& entry : provenance_key_value_metadata(spec)) out.push_back(std::move(entry));
  return out;
}

}  // namespace gwsweep
