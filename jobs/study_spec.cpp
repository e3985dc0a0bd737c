#include "jobs/study_spec.hpp"

#include "jobs/model_toml.hpp"
#include "jobs/study_schema.hpp"
#include "stats/analysis_spec.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "engine/formats/input_error.hpp"
#include "engine/formats/input_file.hpp"
#include "engine/formats/input_limits.hpp"
#include "engine/evaluation/mass_disturbances.hpp"
#include "engine/formats/object_loader.hpp"
#include "engine/formats/disturbance_set_toml.hpp"
#include "engine/formats/disturbance_toml.hpp"
#include "engine/formats/toml_fields.hpp"

namespace gwsweep {
namespace {

// Truncated normals are drawn by rejection; bounds holding less mass than this are refused so
// that a draw needs on average at most 1/kMinTruncatedMass tries.
constexpr double kMinTruncatedMass = 1e-3;
// Relative mass noise above this would truncate a noticeable share of draws at zero.
constexpr double kMaxMassRelSd = 0.5;

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Replicates per trial: a study of a million trials x this stays far below the sample limit.
constexpr std::uint64_t kMaxReplicates = 1'000'000;

// An integer in [minimum, maximum], checked before any narrowing (2^31 must not become negative,
// 2^32 + 1 must not become 1).
int as_integer_in_range(const TomlFields& f, const toml::node& node, std::string_view path,
                        std::int64_t minimum, std::int64_t maximum) {
  const auto* i = node.as_integer();
  if (!i) f.fail(node, path, "must be an integer");
  if (i->get() < minimum || i->get() > maximum) {
    f.fail(node, path,
           "must be in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "], got " +
               std::to_string(i->get()));
  }
  return static_cast<int>(i->get());
}

std::uint64_t as_integer_at_least(const TomlFields& f, const toml::node& node,
                                  std::string_view path, std::int64_t minimum) {
  const auto* i = node.as_integer();
  if (!i) f.fail(node, path, "must be an integer");
  if (i->get() < minimum) {
    f.fail(node, path,
           "must be >= " + std::to_string(minimum) + ", got " + std::to_string(i->get()));
  }
  return static_cast<std::uint64_t>(i->get());
}

// A friction coefficient: in [0, kMaxMu], where mu^2 and the cone's edges stay exact enough.
double mu_value(const TomlFields& f, const toml::node& node, std::string_view path) {
  return f.as_in_range(node, path, 0.0, input_limits::kMaxMu);
}

// Marker noise sigma: in [0, kMaxMarkerSigmaMm], so noisy markers stay finite coordinates.
double marker_sigma_value(const TomlFields& f, const toml::node& node, std::string_view path) {
  return f.as_in_range(node, path, 0.0, input_limits::kMaxMarkerSigmaMm);
}

// One mu distribution: a bare number (fixed) or a table with `dist` and its parameters.
MuDistribution read_mu(const TomlFields& f, const toml::node& node, const std::string& path) {
  MuDistribution d;
  if (node.is_number()) {
    d.a = mu_value(f, node, path);
    return d;
  }
  const toml::table& t = f.as_table(node, path);
  const std::string dist = f.as_string(f.required(t, path, "dist"), join_key(path, "dist"));
  // Every parameter within the limits of mu (input_limits.hpp), so draws stay far from overflow.
  const auto in_range = [&](std::string_view key, double lo, double hi) {
    return f.as_in_range(f.required(t, path, key), join_key(path, key), lo, hi);
  };
  const auto non_negative = [&](std::string_view key) {
    return mu_value(f, f.required(t, path, key), join_key(path, key));
  };
  const auto positive = [&](std::string_view key, double hi) {
    const double value = in_range(key, 0.0, hi);
    if (!(value > 0.0)) f.fail(*t.get(key), join_key(path, key), "must be > 0");
    return value;
  };
  if (dist == "fixed") {
    f.reject_unknown_keys(t, path, {"dist", "value"});
    d.a = non_negative("value");
  } else if (dist == "uniform") {
    f.reject_unknown_keys(t, path, {"dist", "lo", "hi"});
    d.kind = MuDistribution::Kind::uniform;
    d.a = non_negative("lo");
    d.b = non_negative("hi");
    if (!(d.b > d.a)) f.fail(*t.get("hi"), join_key(path, "hi"), "must be > lo");
  } else if (dist == "truncated_normal") {
    f.reject_unknown_keys(t, path, {"dist", "mean", "sd", "lo", "hi"});
    d.kind = MuDistribution::Kind::truncated_normal;
    d.a = in_range("mean", -input_limits::kMaxMu, input_limits::kMaxMu);
    d.b = positive("sd", input_limits::kMaxMu);
    d.c = non_negative("lo");
    d.d = non_negative("hi");
    if (!(d.d > d.c)) f.fail(*t.get("hi"), join_key(path, "hi"), "must be > lo");
    const double mass = normal_cdf((d.d - d.a) / d.b) - normal_cdf((d.c - d.a) / d.b);
    if (!(mass >= kMinTruncatedMass)) {
      f.fail(t, path, "bounds [lo, hi] hold less than 0.1% of the normal (mean, sd)");
    }
  } else if (dist == "lognormal") {
    f.reject_unknown_keys(t, path, {"dist", "log_mean", "log_sd"});
    d.kind = MuDistribution::Kind::lognormal;
    d.a = in_range("log_mean", -input_limits::kMaxLogMu, std::log(input_limits::kMaxMu));
    d.b = positive("log_sd", input_limits::kMaxLogSd);
  } else {
    f.fail(*t.get("dist"), join_key(path, "dist"),
           "unknown distribution " + quoted_for_message(dist) +
               " (expected fixed, uniform, truncated_normal or lognormal)");
  }
  return d;
}

QualityOptions read_output(const TomlFields& f, const toml::table& root) {
  QualityOptions options;
  const toml::node* node = root.get("output");
  if (!node) return options;
  const toml::table& t = f.as_table(*node, "output");
  f.reject_unknown_keys(t, "output", {"facet_count"});
  if (const toml::node* n = t.get("facet_count"))
    options.count_facets = f.as_bool(*n, "output.facet_count");
  return options;
}

// [metrics] norm = "l1" | "linf": which GWS the metrics are of (docs/semantics.md section 10).
// Read after [output], so that a facet count asked of linf (which counts none) is refused.
void read_metrics(const TomlFields& f, const toml::table& root, GraspEvalOptions& eval) {
  const toml::node* node = root.get("metrics");
  if (!node) return;
  const toml::table& t = f.as_table(*node, "metrics");
  f.reject_unknown_keys(t, "metrics", {"norm"});
  const toml::node* n = t.get("norm");
  if (!n) return;
  const std::string norm = f.as_string(*n, "metrics.norm");
  if (norm == "l1") {
    eval.norm = GwsNorm::l1;
  } else if (norm == "linf") {
    eval.norm = GwsNorm::linf;
  } else {
    f.fail(*n, "metrics.norm",
           "unknown norm " + quoted_for_message(norm) + " (expected l1 or linf)");
  }
  const toml::node* output = root.get("output");
  if (eval.norm == GwsNorm::linf && output && output->as_table() &&
      output->as_table()->get("facet_count")) {
    f.fail(*output->as_table()->get("facet_count"), "output.facet_count",
           "applies only to [metrics] norm = \"l1\" (linf counts no facets)");
  }
}

// [grasp] trials = "FILE": the fingers are the trials file's; each trial's markers are its own.
void read_trials(const TomlFields& f, const toml::table& t, StudySpec& spec) {
  f.reject_unknown_keys(t, "grasp", {"trials", "replicates", "applied"});
  const toml::node& node = *t.get("trials");
  // A missing file, a directory, a FIFO, a name too long...: reported at the line that names it.
  const std::filesystem::path path = f.as_readable_file(node, "grasp.trials");
  spec.trials = read_trials_csv(path);  // its errors name the trials file
  spec.markers = true;
  if (const toml::node* n = t.get("replicates")) {
    spec.replicates = as_integer_at_least(f, *n, "grasp.replicates", 1);
    if (spec.replicates > kMaxReplicates) {
      f.fail(*n, "grasp.replicates", "must be at most " + std::to_string(kMaxReplicates));
    }
  }
  spec.applied_factor = "disturbance";
  if (const toml::node* n = t.get("applied")) {
    spec.applied_factor = f.as_string(*n, "grasp.applied");
    if (spec.trials->factor_index(spec.applied_factor) < 0) {
      f.fail(*n, "grasp.applied",
             "the trials file " + path.string() + " has no factor column " +
                 quoted_for_message(spec.applied_factor));
    }
  } else if (spec.trials->factor_index(spec.applied_factor) < 0) {
    spec.applied_factor.clear();  // the default factor is optional
  }
  for (const std::string& name : spec.trials->fingers) {
    StudyFinger finger;
    finger.name = name;
    finger.position = spec.trials->trials.front().fingers[spec.fingers.size()].marker;
    spec.fingers.push_back(std::move(finger));
  }
}

void read_grasp(const TomlFields& f, const toml::table& root, StudySpec& spec) {
  const toml::table& t = f.as_table(f.required(root, "", "grasp"), "grasp");
  if (t.get("trials")) {
    read_trials(f, t, spec);
    return;
  }
  f.reject_unknown_keys(t, "grasp", {"markers", "contacts", "trials"});
  const toml::node* markers = t.get("markers");
  const toml::node* contacts = t.get("contacts");
  if (markers && contacts)
    f.fail(*contacts, "grasp.contacts", "give markers or contacts, not both");
  if (!markers && !contacts) f.fail(t, "grasp", "needs markers, contacts or trials");
  spec.markers = markers != nullptr;
  const std::string list_key = spec.markers ? "grasp.markers" : "grasp.contacts";
  const toml::array& list = f.as_array(spec.markers ? *markers : *contacts, list_key);
  if (list.empty()) f.fail(list, list_key, "must list at least one finger");
  if (list.size() > input_limits::kMaxContactsPerGrasp)
    f.fail(list, list_key,
           "lists " + std::to_string(list.size()) + " fingers, more than " +
               std::to_string(input_limits::kMaxContactsPerGrasp) +
               " (the most contacts a grasp may have)");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = list_key + "[" + std::to_string(i) + "]";
    const toml::table& e = f.as_table(list[i], path);
    StudyFinger finger;
    finger.name = f.as_string(f.required(e, path, "finger"), join_key(path, "finger"));
    if (finger.name.empty()) f.fail(e, join_key(path, "finger"), "must not be empty");
    for (const StudyFinger& other : spec.fingers) {
      if (other.name == finger.name) f.fail(e, join_key(path, "finger"), "appears twice");
    }
    if (spec.markers) {
      f.reject_unknown_keys(e, path, {"finger", "position"});
      finger.position = f.as_vec3(f.required(e, path, "position"), join_key(path, "position"));
    } else {
      f.reject_unknown_keys(e, path, {"finger", "point", "normal"});
      finger.position = f.as_vec3(f.required(e, path, "point"), join_key(path, "point"));
      const Vec3 n = f.as_vec3(f.required(e, path, "normal"), join_key(path, "normal"));
      if (!(n.norm() > 0.0)) f.fail(*e.get("normal"), join_key(path, "normal"), "must be non-zero");
      finger.normal = n.normalized();
    }
    spec.fingers.push_back(std::move(finger));
  }
}

void add_disturbance(const TomlFields& f, const toml::node& node, const std::string& path,
                     DisturbanceSpec d, StudySpec& spec) {
  for (const DisturbanceSpec& other : spec.disturbances) {
    if (other.name == d.name)
      f.fail(node, path, "disturbance " + quoted_for_message(d.name) + " appears twice");
  }
  spec.disturbances.push_back(std::move(d));
  spec.random_bins.emplace_back();
}

void add_disturbance_set(const TomlFields& f, const toml::node& node, const std::string& path,
                         const DisturbanceSetSpec& set, StudySpec& spec) {
  for (const DisturbanceSet& other : spec.disturbance_sets) {
    if (other.name == set.name)
      f.fail(node, path, "disturbance set " + quoted_for_message(set.name) + " appears twice");
  }
  spec.disturbance_sets.push_back(make_disturbance_set(set, spec.object));
}

// [disturbances] set_names = [...] (the object file's sets) and [disturbances.sets.NAME].
void read_disturbance_sets(const TomlFields& f, const toml::table& t, StudySpec& spec) {
  if (const toml::node* n = t.get("set_names")) {
    const toml::array& names = f.as_array(*n, "disturbances.set_names");
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string path = "disturbances.set_names[" + std::to_string(i) + "]";
      const std::string name = f.as_string(names[i], path);
      const DisturbanceSetSpec* found = nullptr;
      std::string known;
      for (const DisturbanceSetSpec& set : spec.object.disturbance_sets) {
        if (set.name == name) found = &set;
        known += (known.empty() ? "" : ", ") + set.name;
      }
      if (!found) {
        f.fail(names[i], path,
               "unknown disturbance set " + quoted_for_message(name) + " of " +
                   spec.object.source.string() + " (known: " + (known.empty() ? "none" : known) +
                   ")");
      }
      add_disturbance_set(f, names[i], path, *found, spec);
    }
  }
  if (const toml::node* n = t.get("sets")) {
    const toml::table& sets = f.as_table(*n, "disturbances.sets");
    for (const auto& [key, value] : TomlFields::in_file_order(sets)) {
      const std::string path = join_key("disturbances.sets", key->str());
      const DisturbanceSetSpec set =
          read_disturbance_set_table(f, *value, path, std::string(key->str()), spec.object.sites);
      add_disturbance_set(f, *value, path, set, spec);
    }
  }
}

void read_disturbances(const TomlFields& f, const toml::table& root, StudySpec& spec) {
  const toml::node* node = root.get("disturbances");
  if (!node) return;
  const toml::table& t = f.as_table(*node, "disturbances");
  f.reject_unknown_keys(t, "disturbances", {"names", "extra", "random", "set_names", "sets"});
  read_disturbance_sets(f, t, spec);
  if (const toml::node* n = t.get("names")) {
    const toml::array& names = f.as_array(*n, "disturbances.names");
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string path = "disturbances.names[" + std::to_string(i) + "]";
      add_disturbance(f, names[i], path, object_disturbance(f, names[i], path, spec.object), spec);
    }
  }
  if (const toml::node* n = t.get("extra")) {
    const toml::table& extra = f.as_table(*n, "disturbances.extra");
    for (const auto& [key, value] : TomlFields::in_file_order(extra)) {
      const std::string path = join_key("disturbances.extra", key->str());
      DisturbanceSpec spec_d =
          read_disturbance_table(f, *value, path, std::string(key->str()), spec.object.sites);
      add_disturbance(f, *value, path, std::move(spec_d), spec);
    }
  }
  if (const toml::node* n = t.get("random")) {
    const toml::table& random = f.as_table(*n, "disturbances.random");
    for (const auto& [key, value] : TomlFields::in_file_order(random)) {
      const std::string path = join_key("disturbances.random", key->str());
      const toml::table& r = f.as_table(*value, path);
      f.reject_unknown_keys(r, path, {"sites", "count", "mass_g"});
      RandomBins bins;
      const toml::array& sites = f.as_array(f.required(r, path, "sites"), join_key(path, "sites"));
      for (std::size_t i = 0; i < sites.size(); ++i) {
        const std::string site_path = join_key(path, "sites") + "[" + std::to_string(i) + "]";
        const std::string name = f.as_string(sites[i], site_path);
        const NamedSite* found = nullptr;
        for (const NamedSite& site : spec.object.sites) {
          if (site.name == name) found = &site;
        }
        if (!found) {
          f.fail(sites[i], site_path,
                 "unknown site " + quoted_for_message(name) + " of " + spec.object.source.string());
        }
        for (const NamedSite& other : bins.sites) {
          if (other.name == name) f.fail(sites[i], site_path, "appears twice");
        }
        bins.sites.push_back(*found);
      }
      bins.count = as_integer_in_range(f, f.required(r, path, "count"), join_key(path, "count"), 1,
                                       std::numeric_limits<std::int32_t>::max());
      if (static_cast<std::size_t>(bins.count) > bins.sites.size()) {
        f.fail(*r.get("count"), join_key(path, "count"),
               "must be at most the number of sites (" + std::to_string(bins.sites.size()) + ")");
      }
      bins.mass_g = f.as_in_range(f.required(r, path, "mass_g"), join_key(path, "mass_g"), 0.0,
                                  input_limits::kMaxMassG);
      if (!(bins.mass_g > 0.0)) f.fail(*r.get("mass_g"), join_key(path, "mass_g"), "must be > 0");
      DisturbanceSpec d;
      d.name = std::string(key->str());
      d.description = "random bins";
      for (int i = 0; i < bins.count; ++i) {
        d.masses.push_back({bins.sites[static_cast<std::size_t>(i)].name,
                            bins.sites[static_cast<std::size_t>(i)].position, bins.mass_g});
      }
      add_disturbance(f, *value, path, std::move(d), spec);
      spec.random_bins.back() = std::move(bins);
    }
  }
}

double read_mass_rel_sd(const TomlFields& f, const toml::node& node, const std::string& path) {
  const double sd = f.as_non_negative(node, path);
  if (sd > kMaxMassRelSd) f.fail(node, path, "must be <= 0.5");
  return sd;
}

void read_perturb(const TomlFields& f, const toml::table& root, StudySpec& spec) {
  const toml::node* node = root.get("perturb");
  if (!node) return;
  const toml::table& t = f.as_table(*node, "perturb");
  f.reject_unknown_keys(t, "perturb", {"marker_sigma", "mu", "mu_per_finger", "mass_rel_sd"});
  if (const toml::node* n = t.get("marker_sigma")) {
    spec.marker_sigma = marker_sigma_value(f, *n, "perturb.marker_sigma");
  }
  if (const toml::node* n = t.get("mu")) {
    const MuDistribution mu = read_mu(f, *n, "perturb.mu");
    for (StudyFinger& finger : spec.fingers) finger.mu = mu;
  }
  if (const toml::node* n = t.get("mu_per_finger")) {
    const toml::table& per = f.as_table(*n, "perturb.mu_per_finger");
    for (const auto& [key, value] : TomlFields::in_file_order(per)) {
      const std::string path = join_key("perturb.mu_per_finger", key->str());
      StudyFinger* finger = nullptr;
      for (StudyFinger& s : spec.fingers) {
        if (s.name == key->str()) finger = &s;
      }
      if (!finger)
        f.fail_at_line(static_cast<long>(key->source().begin.line), path,
                       "no such finger in [grasp]");
      finger->mu = read_mu(f, *value, path);
    }
  }
  if (const toml::node* n = t.get("mass_rel_sd")) {
    spec.mass_rel_sd = read_mass_rel_sd(f, *n, "perturb.mass_rel_sd");
  }
}

void read_sweep(const TomlFields& f, const toml::table& root, StudySpec& spec) {
  const toml::node* node = root.get("sweep");
  if (!node) return;
  const toml::table& t = f.as_table(*node, "sweep");
  f.reject_unknown_keys(t, "sweep", {"mu", "marker_sigma", "mass_rel_sd"});
  const toml::table* perturb = root.get("perturb") ? root.get("perturb")->as_table() : nullptr;
  for (const auto& [key, value] : TomlFields::in_file_order(t)) {
    const std::string path = join_key("sweep", key->str());
    SweepAxis axis;
    if (key->str() == "mu") {
      axis.parameter = SweepParameter::mu;
    } else if (key->str() == "marker_sigma") {
      axis.parameter = SweepParameter::marker_sigma;
    } else {
      axis.parameter = SweepParameter::mass_rel_sd;
    }
    if (perturb && (perturb->get(key->str()) ||
                    (axis.parameter == SweepParameter::mu && perturb->get("mu_per_finger")))) {
      f.fail(*value, path, "is both swept and set in [perturb]: give it in one place");
    }
    const toml::array& values = f.as_array(*value, path);
    if (values.empty()) f.fail(*value, path, "must list at least one value");
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::string element = path + "[" + std::to_string(i) + "]";
      switch (axis.parameter) {
        case SweepParameter::mass_rel_sd:
          axis.values.push_back(read_mass_rel_sd(f, values[i], element));
          break;
        case SweepParameter::mu:
          axis.values.push_back(mu_value(f, values[i], element));
          break;
        case SweepParameter::marker_sigma:
          axis.values.push_back(marker_sigma_value(f, values[i], element));
          break;
      }
    }
    spec.sweep.push_back(std::move(axis));
  }
}

}  // namespace

const char* sweep_parameter_name(SweepParameter parameter) {
  switch (parameter) {
    case SweepParameter::mu:
      return "mu";
    case SweepParameter::marker_sigma:
      return "marker_sigma";
    case SweepParameter::mass_rel_sd:
      return "mass_rel_sd";
  }
  return "?";
}

const char* sweep_parameter_unit(SweepParameter parameter) {
  return parameter == SweepParameter::marker_sigma ? "mm" : "";
}

std::uint64_t StudySpec::grid_points() const {
  std::uint64_t n = 1;
  for (const SweepAxis& axis : sweep) n *= axis.values.size();
  return n;
}

std::uint64_t StudySpec::total_samples() const { return grid_points() * samples_per_point; }

TrialSample trial_sample(const StudySpec& spec, std::uint64_t index) {
  const std::uint64_t within = index % spec.samples_per_point;
  return {static_cast<std::size_t>(within / spec.replicates), within % spec.replicates};
}

GridPoint grid_point(const StudySpec& spec, std::uint64_t index) {
  GridPoint point;
  point.index = index;
  point.marker_sigma = spec.marker_sigma;
  point.mass_rel_sd = spec.mass_rel_sd;
  point.axis_values.resize(spec.sweep.size());
  // Mixed-radix decoding, last axis fastest.
  std::uint64_t rest = index;
  for (std::size_t k = spec.sweep.size(); k-- > 0;) {
    const SweepAxis& axis = spec.sweep[k];
    const double value = axis.values[rest % axis.values.size()];
    rest /= axis.values.size();
    point.axis_values[k] = value;
    switch (axis.parameter) {
      case SweepParameter::mu:
        point.mu_swept = true;
        point.mu = value;
        break;
      case SweepParameter::marker_sigma:
        point.marker_sigma = value;
        break;
      case SweepParameter::mass_rel_sd:
        point.mass_rel_sd = value;
        break;
    }
  }
  return point;
}

namespace {

// The trials' applied disturbances: every value of the applied factor must name one of the
// object's sets; those the study does not list already are added (in the object's order), and
// each trial is mapped to its set's index. Sets samples_per_point to trials x replicates.
void add_applied_disturbances(const TomlFields& f, const toml::node& grasp_node, StudySpec& spec) {
  spec.samples_per_point = spec.trials->trials.size() * spec.replicates;
  if (spec.applied_factor.empty()) return;
  std::vector<std::string> known;
  for (const DisturbanceSpec& d : spec.object.disturbances) known.push_back(d.name);
  require_factor_values(*spec.trials, spec.applied_factor, known);
  const int factor = spec.trials->factor_index(spec.applied_factor);
  for (const DisturbanceSpec& d : spec.object.disturbances) {
    bool used = false, listed = false;
    for (const TrialRecord& t : spec.trials->trials) used = used || t.factors[factor] == d.name;
    for (const DisturbanceSpec& s : spec.disturbances) listed = listed || s.name == d.name;
    if (used && !listed) add_disturbance(f, grasp_node, "grasp.applied", d, spec);
  }
  for (const TrialRecord& t : spec.trials->trials) {
    for (std::size_t k = 0; k < spec.disturbances.size(); ++k) {
      if (spec.disturbances[k].name == t.factors[factor]) {
        spec.trial_applied.push_back(static_cast<int>(k));
        break;
      }
    }
  }
}

}  // namespace

StudySpec parse_study_spec(const std::string& text, const std::filesystem::path& source) {
  const TomlFields f(source);
  const toml::table root = parse_toml_text(text, source);
  f.reject_unknown_keys(root, "",
                        {"seed", "object", "samples_per_point", "contact", "space", "grasp",
                         "disturbances", "perturb", "sweep", "output", "metrics", "analysis"});
  const std::uint64_t seed = as_integer_at_least(f, f.required(root, "", "seed"), "seed", 0);
  // With trials the samples per grid point are trials x replicates, so the key must be absent.
  const toml::node* grasp_node = root.get("grasp");
  const bool with_trials =
      grasp_node && grasp_node->is_table() && grasp_node->as_table()->get("trials");
  std::uint64_t samples_per_point = 0;
  if (with_trials) {
    if (const toml::node* n = root.get("samples_per_point")) {
      f.fail(*n, "samples_per_point",
             "not with [grasp] trials: each grid point has trials x replicates samples");
    }
  } else {
    samples_per_point =
        as_integer_at_least(f, f.required(root, "", "samples_per_point"), "samples_per_point", 1);
  }
  const toml::node& object_node = f.required(root, "", "object");
  const std::filesystem::path object_path = f.as_readable_file(object_node, "object");
  StudySpec spec(load_object_spec(object_path));
  spec.source = source;
  spec.text = text;
  spec.seed = seed;
  spec.samples_per_point = samples_per_point;
  spec.eval.model = read_contact_section(f, root);
  spec.eval.frame = spec.object.torque_frame;
  spec.eval.space = read_space_section(f, root);
  spec.eval.quality = read_output(f, root);
  read_metrics(f, root, spec.eval);
  read_grasp(f, root, spec);
  // The analyses run later (gwsweep analyze), but a malformed [analysis] fails the run now.
  if (root.get("analysis")) {
    if (!grasp_node->as_table()->get("trials"))
      f.fail(*root.get("analysis"), "analysis", "analyses need [grasp] trials");
    static_cast<void>(parse_analysis_spec(text, source));
  }
  read_disturbances(f, root, spec);
  if (spec.trials) add_applied_disturbances(f, *grasp_node, spec);
  for (const DisturbanceSpec& d : spec.disturbances) {
    spec.nominal_disturbances.push_back(disturbance_from_spec(d, spec.object));
  }
  read_perturb(f, root, spec);
  read_sweep(f, root, spec);
  if (!spec.markers) {
    bool noisy = spec.marker_sigma > 0.0;
    for (const SweepAxis& axis : spec.sweep) {
      if (axis.parameter == SweepParameter::marker_sigma) {
        for (double v : axis.values) noisy = noisy || v > 0.0;
      }
    }
    if (noisy) {
      f.fail(root, "perturb.marker_sigma", "marker noise needs [grasp] markers, not contacts");
    }
  }
  // grid_point is an int32 column; the sample index an int64.
  constexpr std::uint64_t kMaxGridPoints = std::numeric_limits<std::int32_t>::max();
  constexpr std::uint64_t kMaxSamples = std::uint64_t{1} << 62;
  if (root.get("sweep") && spec.grid_points() > kMaxGridPoints) {
    f.fail(*root.get("sweep"), "sweep", "the grid has more than 2^31 - 1 points");
  }
  if (spec.trials) {
    // A factor column must not take the name of another output column (a finger's "thumb_x",
    // a disturbance's "mass_D1_g", ...): the file could not be written.
    const TableSchema schema = study_schema(spec);
    for (const std::string& factor : spec.trials->factor_names) {
      int uses = 0;
      for (const ColumnSpec& column : schema) uses += column.name == factor;
      if (uses > 1) {
        f.fail(*grasp_node->as_table()->get("trials"), "grasp.trials",
               "the factor column " + quoted_for_message(factor) + " of " +
                   spec.trials->path.string() + " has the name of another output column");
      }
    }
  }
  if (!spec.disturbance_sets.empty()) {
    // A set's columns (q_w_worst_<S>, ...) must not take another column's name.
    const TableSchema schema = study_schema(spec);
    for (const DisturbanceSet& set : spec.disturbance_sets) {
      for (const ColumnSpec& column : schema) {
        if (column.name.ends_with("_" + set.name) &&
            std::count_if(schema.begin(), schema.end(),
                          [&](const ColumnSpec& c) { return c.name == column.name; }) > 1) {
          f.fail(*root.get("disturbances"), "disturbances",
                 "the output column " + quoted_for_message(column.name) + " of disturbance set " +
                     quoted_for_message(set.name) + " would appear twice: rename the set");
        }
      }
    }
  }
  if (spec.grid_points() > kMaxSamples / spec.samples_per_point) {
    const toml::node* n = with_trials ? grasp_node : root.get("samples_per_point");
    f.fail(*n, with_trials ? "grasp" : "samples_per_point", "the study has too many samples");
  }
  return spec;
}

StudySpec load_study_spec(const std::filesystem::path& study_path) {
  return parse_study_spec(read_input_text(study_path, "study file"), study_path);
}

}  // namespace gwsweep
