#include "cli/eval_command.hpp"

#include <algorithm>
#include <cstddef>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/option_values.hpp"
#include "cli/run_cli.hpp"
#include "io/durable_file.hpp"
#include "engine/formats/eval_table.hpp"
#include "engine/formats/grasp_csv.hpp"
#include "engine/evaluation/grasp_evaluation.hpp"
#include "engine/formats/input_error.hpp"
#include "engine/formats/input_file.hpp"
#include "engine/evaluation/marker_grasps.hpp"
#include "engine/evaluation/mass_disturbances.hpp"
#include "engine/formats/marker_csv.hpp"
#include "engine/formats/object_loader.hpp"
#include "engine/formats/trials_csv.hpp"
#include "jobs/eval_pipeline.hpp"

namespace gwsweep::cli {
namespace {

// Option values as typed: converted after parsing by the parsers that also validated them
// (cli/option_values.hpp). The defaults are the documented ones and show in --help.
struct EvalArguments {
  std::string grasps_path;
  std::string object_path;
  std::string markers_path;
  std::string trials_path;
  std::string applied = "disturbance";
  std::string model = "pcwf";
  std::string mu = "0.5";
  std::string edges = "8";
  std::string torsion_length = "0";
  std::string sampling = "parametric";
  std::string ref = "0,0,0";
  std::string torque_scale;
  std::string space = "6d";
  std::string norm = "l1";
  std::string free = "fz,tx,ty";
  std::string slice_at = "0,0,0";
  std::vector<std::string> disturbances;
  std::string out = "-";
  std::string threads = "0";
  bool no_facet_count = false;
};

// The options whose presence matters after parsing: required without a default, or only
// meaningful for some model or space (given elsewhere, they are a mistake worth reporting).
struct EvalOptions {
  CLI::Option* grasps = nullptr;
  CLI::Option* object = nullptr;
  CLI::Option* markers = nullptr;
  CLI::Option* trials = nullptr;
  CLI::Option* applied = nullptr;
  CLI::Option* ref = nullptr;
  CLI::Option* edges = nullptr;
  CLI::Option* torsion_length = nullptr;
  CLI::Option* sampling = nullptr;
  CLI::Option* torque_scale = nullptr;
  CLI::Option* free = nullptr;
  CLI::Option* slice_at = nullptr;
};

constexpr const char* kTorqueScaleMissing =
    "--torque-scale is required: it is the torque scale rho (mm) that divides torques into wrench "
    "coordinates (torque/rho, in N), e.g. the object's max radius about --ref (40 for a sphere of "
    "radius 40 mm about its centre); or give --object OBJECT.toml --markers MARKERS.csv, whose "
    "object file gives it";

// `--disturbance all`: every disturbance set of the object file, in file order.
constexpr const char* kAllDisturbances = "all";

bool given(const CLI::Option* option) { return option->count() > 0; }

// Where the grasps come from: a grasps CSV, or an object file with a markers or trials file.
// Exactly one.
bool from_markers(const EvalOptions& options) {
  const bool grasps = given(options.grasps);
  const bool object = given(options.object);
  const bool markers = given(options.markers);
  const bool trials = given(options.trials);
  if (markers && trials) throw usage_error("give --markers or --trials, not both");
  if (grasps && (object || markers || trials))
    throw usage_error(
        "GRASPS.csv cannot be combined with --object/--markers/--trials: give either a grasps "
        "CSV, or --object OBJECT.toml with --markers MARKERS.csv or --trials TRIALS.csv");
  if (object != (markers || trials))
    throw usage_error(object ? "--object needs --markers MARKERS.csv or --trials TRIALS.csv (the "
                               "markers to project)"
                             : std::string(markers ? "--markers" : "--trials") +
                                   " needs --object OBJECT.toml (the surface to project on)");
  if (given(options.applied) && !trials) throw usage_error("--applied needs --trials");
  if (!grasps && !object)
    throw usage_error(
        "GRASPS.csv is required, or --object OBJECT.toml --markers MARKERS.csv instead");
  return object;
}

// A trials file as marker grasps (one per trial, fingers in the file's common order), so that
// trials are projected and evaluated exactly as markers are.
MarkerFile trials_as_markers(const TrialsFile& trials) {
  MarkerFile markers;
  markers.path = trials.path;
  for (const TrialRecord& trial : trials.trials) {
    MarkerGraspRecord grasp;
    grasp.grasp = trial.id;
    for (const TrialFinger& f : trial.fingers)
      grasp.markers.push_back({f.finger, f.marker, f.line});
    markers.grasps.push_back(std::move(grasp));
  }
  return markers;
}

ContactModel contact_model(const EvalArguments& args, const EvalOptions& options) {
  ContactModel model;
  if (args.model == "frictionless") model.kind = ContactModelKind::frictionless;
  if (args.model == "pcwf") model.kind = ContactModelKind::pcwf;
  if (args.model == "sfc") model.kind = ContactModelKind::sfc;
  if (given(options.edges) && model.kind != ContactModelKind::pcwf)
    throw usage_error("--edges applies only to --model pcwf");
  if (given(options.torsion_length) && model.kind != ContactModelKind::sfc)
    throw usage_error("--torsion-length applies only to --model sfc");
  if (given(options.sampling) && model.kind != ContactModelKind::sfc)
    throw usage_error("--sampling applies only to --model sfc");
  model.edges = parse_integer(args.edges, "--edges");
  model.torsion_length = parse_finite_number(args.torsion_length, "--torsion-length");
  model.sampling = args.sampling == "graspit" ? SfcSampling::graspit : SfcSampling::parametric;
  return model;
}

// The torque frame of a grasps CSV: all from the command line.
TorqueFrame torque_frame(const EvalArguments& args, const EvalOptions& options) {
  // No default on purpose: rho scales every torque coordinate, so a silent guess would silently
  // change Q_eps. The explanation is in the message because this is a first-run error.
  if (!given(options.torque_scale)) throw usage_error(kTorqueScaleMissing);
  TorqueFrame frame;
  const std::vector<double> ref = parse_number_list(args.ref, 3, "--ref");
  frame.reference = Vec3(ref[0], ref[1], ref[2]);
  frame.torque_scale = parse_finite_number(args.torque_scale, "--torque-scale");
  return frame;
}

Space metric_space(const EvalArguments& args, const EvalOptions& options) {
  Space space;
  if (args.space == "6d") space.kind = SpaceKind::full6d;
  if (args.space == "slice") space.kind = SpaceKind::slice;
  if (args.space == "projection") space.kind = SpaceKind::projection;
  if (given(options.free) && space.kind == SpaceKind::full6d)
    throw usage_error("--free applies only to --space slice or projection");
  if (given(options.slice_at) && space.kind != SpaceKind::slice)
    throw usage_error("--slice-at applies only to --space slice");
  space.free = parse_coordinate_triple(args.free, "--free");
  const std::vector<double> fixed = parse_number_list(args.slice_at, 3, "--slice-at");
  std::copy(fixed.begin(), fixed.end(), space.fixed_values.begin());
  return space;
}

// One --disturbance value: six numbers, the name of a disturbance set of the object, or `all`.
struct DisturbanceRequest {
  std::optional<Disturbance> numeric;  // physical force and torque about the reference point
  std::string name;                    // when not numeric: a set name, or kAllDisturbances
};

std::vector<DisturbanceRequest> disturbance_requests(const EvalArguments& args, bool with_object) {
  std::vector<DisturbanceRequest> requests;
  for (const std::string& text : args.disturbances) {
    DisturbanceRequest request;
    if (is_name_value(text)) {
      if (!with_object)
        throw usage_error("--disturbance: " + quoted_for_message(text) +
                          " is not FX,FY,FZ,TX,TY,TZ; names of disturbance sets (and 'all') need "
                          "--object OBJECT.toml");
      request.name = text;
    } else {
      const std::vector<double> v = parse_number_list(text, 6, "--disturbance");
      Disturbance d;
      d.force = Vec3(v[0], v[1], v[2]);
      d.torque = Vec3(v[3], v[4], v[5]);
      request.numeric = d;
    }
    requests.push_back(std::move(request));
  }
  return requests;
}

// The disturbances in column order with their column labels: a set's name, or the position in
// the whole list for a numeric one. Named sets are taken about the object's torque reference.
// `object` is null for a grasps CSV, where disturbance_requests admitted numeric values only.
struct ResolvedDisturbances {
  std::vector<Disturbance> loads;
  std::vector<std::string> labels;
};

std::string known_disturbance_names(const ObjectSpec& object) {
  std::string known;
  for (const DisturbanceSpec& spec : object.disturbances)
    known += (known.empty() ? "" : ", ") + spec.name;
  return known.empty() ? std::string("none: the file has no [disturbances]") : known;
}

bool has_disturbance(const ObjectSpec& object, const std::string& name) {
  return std::any_of(object.disturbances.begin(), object.disturbances.end(),
                     [&](const DisturbanceSpec& spec) { return spec.name == name; });
}

ResolvedDisturbances resolve_disturbances(const std::vector<DisturbanceRequest>& requests,
                                          const ObjectSpec* object) {
  ResolvedDisturbances out;
  auto add = [&out](Disturbance d, std::string label) {
    out.loads.push_back(std::move(d));
    out.labels.push_back(std::move(label));
  };
  for (const DisturbanceRequest& request : requests) {
    if (request.numeric) {
      add(*request.numeric, std::to_string(out.loads.size()));
    } else if (request.name == kAllDisturbances) {
      if (object->disturbances.empty())
        throw usage_error("--disturbance all: " + object->source.string() +
                          " defines no disturbance sets");
      for (const DisturbanceSpec& spec : object->disturbances)
        add(disturbance_from_spec(spec, *object), spec.name);
    } else {
      // The name came from the command line, so it is a usage error, naming the file looked in.
      if (!has_disturbance(*object, request.name))
        throw usage_error("--disturbance: unknown disturbance " + quoted_for_message(request.name) +
                          " in " + object->source.string() +
                          " (known: " + known_disturbance_names(*object) + ", or all)");
      add(named_disturbance(*object, request.name), request.name);
    }
  }
  // Each Q_w column must have its own name (the same set twice, or `all` beside a name).
  std::set<std::string> seen;
  for (const std::string& label : out.labels)
    if (!seen.insert(label).second)
      throw usage_error("--disturbance: '" + label + "' is given more than once (column q_w_" +
                        label + " would repeat)");
  return out;
}

// The fingers of the contact columns: those of the first grasp, in its order. Every grasp must
// have the same set (in any order), so that each row fills the same columns.
std::vector<std::string> finger_layout(const std::vector<MarkerGrasp>& grasps,
                                       const std::string& markers_path) {
  std::vector<std::string> fingers;
  if (grasps.empty()) return fingers;
  const MarkerGrasp& first = grasps.front();
  for (const ContactProvenance& p : first.provenance) fingers.push_back(p.finger);
  std::string listed;
  for (const std::string& f : fingers) listed += (listed.empty() ? "" : ", ") + f;
  const std::string rule =
      "every grasp needs the same fingers, one column group each (the first "
      "grasp '" +
      first.name + "' has " + listed + ")";
  for (const MarkerGrasp& grasp : grasps) {
    for (const ContactProvenance& p : grasp.provenance)
      if (std::find(fingers.begin(), fingers.end(), p.finger) == fingers.end())
        throw InputError(markers_path, static_cast<int>(p.line), "finger",
                         "grasp '" + grasp.name + "' has finger '" + p.finger + "': " + rule);
    for (const std::string& f : fingers) {
      const bool present = std::any_of(grasp.provenance.begin(), grasp.provenance.end(),
                                       [&](const ContactProvenance& p) { return p.finger == f; });
      if (!present)
        throw InputError(markers_path, static_cast<int>(grasp.provenance.front().line), "finger",
                         "grasp '" + grasp.name + "' has no finger '" + f + "': " + rule);
    }
  }
  return fingers;
}

// Fills `row` with the metrics of marker grasp `grasp` and its contact columns in `fingers`
// order.
void make_marker_row(const MarkerGrasp& grasp, const std::vector<std::string>& fingers,
                     std::size_t disturbance_count, GraspEvaluator& evaluator, EvalRow& row) {
  row.grasp = grasp.name;
  row.q_w.assign(disturbance_count, 0.0);
  row.quality = evaluator.evaluate(grasp.contacts, row.q_w);
  row.contacts.clear();
  for (const std::string& finger : fingers)
    for (std::size_t i = 0; i < grasp.provenance.size(); ++i)
      if (grasp.provenance[i].finger == finger)
        row.contacts.push_back(EvalContact{grasp.contacts[i].point, grasp.contacts[i].normal,
                                           grasp.provenance[i].marker_distance});
}

// Fails before any output for a layout whose columns clash (a finger named like another
// column), blaming the input file that named them.
void check_layout(const EvalTableLayout& layout, const std::string& blame) {
  if (const auto column = duplicate_eval_column(layout))
    throw InputError(blame, "output column '" + *column +
                                "' would appear twice: rename the finger or the disturbance");
}

EvalPipelineOptions pipeline_options(const EvalArguments& args) {
  EvalPipelineOptions options;
  options.threads = parse_integer(args.threads, "--threads");
  return options;
}

void run_eval_grasps_csv(const EvalArguments& args, GraspEvalOptions eval_options,
                         const EvalOptions& options, double default_mu,
                         const std::vector<DisturbanceRequest>& requests, const OutputTarget& out) {
  eval_options.frame = torque_frame(args, options);
  ResolvedDisturbances loads = resolve_disturbances(requests, nullptr);
  EvalPipelineModel model{eval_options, std::move(loads.loads), {}};
  model.layout.disturbance_labels = std::move(loads.labels);
  model.layout.linf = eval_options.norm == GwsNorm::linf;

  std::ifstream in = open_input_file(args.grasps_path, "grasps file");
  // The header is read before the output is created: a wrong file leaves nothing behind.
  GraspCsvReader reader(in, args.grasps_path, default_mu);
  PartialFile table(out);
  evaluate_grasps_csv(reader, model, table, pipeline_options(args));
  table.commit();
}

void run_eval_markers(const EvalArguments& args, GraspEvalOptions eval_options,
                      const EvalOptions& options, double mu,
                      const std::vector<DisturbanceRequest>& requests, const OutputTarget& out) {
  // Parse the overrides before reading any file (command-line errors first).
  std::optional<Vec3> ref;
  if (given(options.ref)) {
    const std::vector<double> r = parse_number_list(args.ref, 3, "--ref");
    ref = Vec3(r[0], r[1], r[2]);
  }
  std::optional<double> torque_scale;
  if (given(options.torque_scale))
    torque_scale = parse_finite_number(args.torque_scale, "--torque-scale");

  // The object's torque frame, with the overrides applied before any disturbance is computed,
  // so named sets and numeric disturbances are all taken about the same point.
  ObjectSpec object = load_object_spec(args.object_path);
  if (ref) object.torque_frame.reference = *ref;
  if (torque_scale) object.torque_frame.torque_scale = *torque_scale;
  eval_options.frame = object.torque_frame;
  ResolvedDisturbances loads = resolve_disturbances(requests, &object);

  EvalTableLayout layout;
  layout.disturbance_labels = loads.labels;
  layout.linf = eval_options.norm == GwsNorm::linf;
  if (args.trials_path.empty()) {
    const std::vector<MarkerGrasp> grasps =
        load_marker_grasps(args.markers_path, object.surface, mu);
    layout.fingers = finger_layout(grasps, args.markers_path);
    check_layout(layout, args.markers_path);
    const std::size_t columns = loads.loads.size();
    const EvalPipelineModel model{eval_options, std::move(loads.loads), layout};
    PartialFile table(out);
    evaluate_rows(
        grasps.size(),
        [&](std::size_t i, GraspEvaluator& evaluator, EvalRow& row) {
          make_marker_row(grasps[i], model.layout.fingers, columns, evaluator, row);
        },
        model, table, pipeline_options(args));
    table.commit();
    return;
  }

  // Trials: the id column is `trial`, the factors follow it, and q_w_applied is the Q_w of each
  // trial's applied disturbance (a set of the object, evaluated even when not asked for).
  const TrialsFile trials = read_trials_csv(args.trials_path);
  const std::vector<MarkerGrasp> grasps =
      project_marker_grasps(trials_as_markers(trials), object.surface, mu);
  layout.id_column = "trial";
  layout.factor_names = trials.factor_names;
  layout.fingers = trials.fingers;
  const int applied = trials.factor_index(args.applied);
  if (applied < 0 && given(options.applied)) {
    throw InputError(args.trials_path,
                     "field '" + args.applied + "': no such factor column (--applied)");
  }
  std::vector<std::size_t> applied_load;  // per trial: index into loads
  if (applied >= 0) {
    std::vector<std::string> known;
    for (const DisturbanceSpec& d : object.disturbances) known.push_back(d.name);
    require_factor_values(trials, args.applied, known);
    layout.applied = true;
    for (const TrialRecord& t : trials.trials) {
      const std::string& name = t.factors[static_cast<std::size_t>(applied)];
      const auto found = std::find(loads.labels.begin(), loads.labels.end(), name);
      if (found != loads.labels.end()) {
        applied_load.push_back(static_cast<std::size_t>(found - loads.labels.begin()));
      } else {
        applied_load.push_back(loads.loads.size());  // an extra load without a column
        loads.loads.push_back(named_disturbance(object, name));
        loads.labels.push_back(name);
      }
    }
  }
  check_layout(layout, args.trials_path);
  const std::size_t columns = layout.disturbance_labels.size();
  const std::size_t loads_count = loads.loads.size();  // the columns, then the extra applied ones
  const EvalPipelineModel model{eval_options, std::move(loads.loads), layout};
  PartialFile table(out);
  evaluate_rows(
      grasps.size(),
      [&](std::size_t t, GraspEvaluator& evaluator, EvalRow& row) {
        make_marker_row(grasps[t], model.layout.fingers, loads_count, evaluator, row);
        row.factors = trials.trials[t].factors;
        if (model.layout.applied) row.q_w_applied = row.q_w[applied_load[t]];
        row.q_w.resize(columns);
      },
      model, table, pipeline_options(args));
  table.commit();
}

void run_eval(const EvalArguments& args, const EvalOptions& options) {
  // Command-line problems first (exit status 2), before any file is touched.
  const bool markers = from_markers(options);
  GraspEvalOptions eval_options;
  eval_options.model = contact_model(args, options);
  eval_options.space = metric_space(args, options);
  eval_options.quality.count_facets = !args.no_facet_count;
  eval_options.norm = args.norm == "linf" ? GwsNorm::linf : GwsNorm::l1;
  if (eval_options.norm == GwsNorm::linf && args.no_facet_count)
    throw usage_error("--no-facet-count applies only to --norm l1 (linf counts no facets)");
  const double mu = parse_finite_number(args.mu, "--mu");
  const std::vector<DisturbanceRequest> requests = disturbance_requests(args, markers);
  // Where the table goes, checked before any input is read (never renamed over a device).
  const OutputTarget out = resolve_output_target(args.out);
  if (markers)
    run_eval_markers(args, eval_options, options, mu, requests, out);
  else
    run_eval_grasps_csv(args, eval_options, options, mu, requests, out);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  // Shared with the callback, which runs after parsing while `app` is still alive.
  auto args = std::make_shared<EvalArguments>();
  EvalOptions options;
  CLI::App* eval = app.add_subcommand(
      "eval",
      "Force closure, Q_eps and Q_w of every grasp in a grasps CSV (one row per contact: "
      "grasp,x,y,z,nx,ny,nz[,mu]; n is the inward normal), or of the grasps made by "
      "projecting recorded markers (--markers) onto an object (--object)");

  options.grasps =
      eval->add_option("GRASPS.csv", args->grasps_path,
                       "The grasps CSV file (required unless --object and --markers are given)");
  options.object =
      eval->add_option("--object", args->object_path,
                       "Object TOML file (surface, torque frame, sites, named disturbances); "
                       "needs --markers, replaces GRASPS.csv")
          ->type_name("OBJECT.toml");
  options.markers =
      eval->add_option("--markers", args->markers_path,
                       "Markers CSV (grasp,finger,mx,my,mz in mm) projected onto the --object "
                       "surface; adds per finger the contact point, inward normal and marker "
                       "distance columns")
          ->type_name("MARKERS.csv");
  options.trials =
      eval->add_option("--trials", args->trials_path,
                       "Trials CSV (trial,finger,mx,my,mz plus factor columns; docs/trials.md) "
                       "projected onto the --object surface: one row per trial with its factors "
                       "and q_w_applied")
          ->type_name("TRIALS.csv");
  options.applied =
      eval->add_option("--applied", args->applied,
                       "With --trials: the factor naming each trial's applied disturbance set")
          ->type_name("FACTOR")
          ->capture_default_str();
  eval->add_option("--model", args->model, "Contact model")
      ->check(CLI::IsMember({"frictionless", "pcwf", "sfc"}))
      ->capture_default_str();
  eval->add_option("--mu", args->mu, "Friction coefficient for contacts without a mu column")
      ->check(mu_value())
      ->type_name("M")
      ->capture_default_str();
  options.edges = eval->add_option("--edges", args->edges, "Friction-cone edges (pcwf)")
                      ->check(integer_in_range(3, kMaxFrictionEdges))
                      ->type_name("N")
                      ->capture_default_str();
  options.torsion_length =
      eval->add_option("--torsion-length", args->torsion_length,
                       "Torsion length e in mm (sfc; 8a/15 for a patch of radius a)")
          ->check(torsion_length_value())
          ->type_name("E")
          ->capture_default_str();
  options.sampling =
      eval->add_option("--sampling", args->sampling, "How sfc samples its limit surface")
          ->check(CLI::IsMember({"parametric", "graspit"}))
          ->capture_default_str();
  options.ref =
      eval->add_option("--ref", args->ref,
                       "Torque reference point c in mm; default 0,0,0, or with --object the "
                       "object's torque_reference (then --ref overrides it, keeping its scale)")
          ->check(reference_point_value())
          ->type_name("X,Y,Z");
  options.torque_scale =
      eval->add_option("--torque-scale", args->torque_scale,
                       "REQUIRED without --object. Torque scale rho in mm (torque coordinates are "
                       "torque/rho), e.g. the object's max radius about --ref; with --object it "
                       "overrides the object's torque_scale")
          ->check(torque_scale_value())
          ->type_name("RHO");
  eval->add_option("--space", args->space, "Space the metrics are computed in")
      ->check(CLI::IsMember({"6d", "slice", "projection"}))
      ->capture_default_str();
  eval->add_option(
          "--norm", args->norm,
          "l1: the total normal force is bounded (columns q_eps, q_w_*); linf: each "
          "finger's normal force is (columns q_eps_linf, q_w_linf_*; docs/semantics.md 10)")
      ->check(CLI::IsMember({"l1", "linf"}))
      ->capture_default_str();
  options.free = eval->add_option("--free", args->free,
                                  "The three free coordinates of slice/projection, among "
                                  "fx fy fz tx ty tz")
                     ->check(coordinate_triple())
                     ->type_name("C1,C2,C3")
                     ->capture_default_str();
  options.slice_at = eval->add_option("--slice-at", args->slice_at,
                                      "Values of the three fixed wrench coordinates of a slice, in "
                                      "coordinate order (N; torque coordinates are torque/rho)")
                         ->check(slice_values_value())
                         ->type_name("V1,V2,V3")
                         ->capture_default_str();
  eval->add_option("--disturbance", args->disturbances,
                   "A disturbance acting on the object: a wrench (force in N, torque in N*mm "
                   "about the reference point), column q_w_K (K = its position among all "
                   "disturbances); or with --object the NAME of one of the object's disturbance "
                   "sets, column q_w_NAME, or 'all' for every set in file order. Repeatable, "
                   "mixed freely, columns in order")
      ->check(disturbance_value())
      ->type_name("FX,FY,FZ,TX,TY,TZ|NAME|all")
      // One value per occurrence (a later positional is never swallowed), every occurrence kept.
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  eval->add_option("--threads", args->threads,
                   "Threads (default: all cores, or OMP_NUM_THREADS); the table is the same for "
                   "any number")
      ->check(integer_in_range(0, kMaxThreads))
      ->type_name("N")
      ->capture_default_str();
  eval->add_flag("--no-facet-count", args->no_facet_count,
                 "Skip the merged facet count (n_facets = -1); the hull of a grasp in force "
                 "closure is then built only as far as Q_eps and Q_w need");
  eval->add_option("--out", args->out,
                   "Output CSV file, written atomically (as FILE.partial, renamed when complete); "
                   "- for stdout")
      ->check(CLI::Validator(
          [](std::string& text) { return text.empty() ? std::string("empty file name") : ""; }, ""))
      ->type_name("FILE")
      ->capture_default_str();

  eval->callback([args, options] { run_eval(*args, options); });
}

}  // namespace gwsweep::cli
