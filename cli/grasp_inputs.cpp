#include "cli/grasp_inputs.hpp"

#include <algorithm>
#include <iostream>
#include <set>
#include <stdexcept>

#include "cli/option_values.hpp"
#include "cli/run_cli.hpp"
#include "engine/evaluation/mass_disturbances.hpp"
#include "engine/formats/input_error.hpp"
#include "engine/formats/input_file.hpp"

namespace gwsweep::cli {
namespace {

constexpr const char* kTorqueScaleMissing =
    "--torque-scale is required: it is the torque scale rho (mm) that divides torques into wrench "
    "coordinates (torque/rho, in N), e.g. the object's max radius about --ref (40 for a sphere of "
    "radius 40 mm about its centre); or give --object OBJECT.toml --markers MARKERS.csv, whose "
    "object file gives it";

// `--disturbance all`: every disturbance set of the object file, in file order.
constexpr const char* kAllDisturbances = "all";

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

}  // namespace

// Null for an option the command does not have (plot has no --applied).
bool given(const CLI::Option* option) { return option != nullptr && option->count() > 0; }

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
  // CLI11 has checked the name against kContactModelNames / kSfcSamplingNames already.
  model.kind = contact_model_kind_named(args.model).value_or(ContactModelKind::pcwf);
  if (given(options.edges) && model.kind != ContactModelKind::pcwf)
    throw usage_error("--edges applies only to --model pcwf");
  if (given(options.torsion_length) && model.kind != ContactModelKind::sfc)
    throw usage_error("--torsion-length applies only to --model sfc");
  if (given(options.sampling) && model.kind != ContactModelKind::sfc)
    throw usage_error("--sampling applies only to --model sfc");
  model.edges = parse_integer(args.edges, "--edges");
  model.torsion_length = parse_finite_number(args.torsion_length, "--torsion-length");
  model.sampling = sfc_sampling_named(args.sampling).value_or(SfcSampling::parametric);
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

ObjectSpec load_object_in_frame(const EvalArguments& args, const EvalOptions& options) {
  std::optional<Vec3> ref;
  if (given(options.ref)) {
    const std::vector<double> r = parse_number_list(args.ref, 3, "--ref");
    ref = Vec3(r[0], r[1], r[2]);
  }
  std::optional<double> torque_scale;
  if (given(options.torque_scale))
    torque_scale = parse_finite_number(args.torque_scale, "--torque-scale");
  // The overrides apply before any disturbance is computed, so named sets and numeric
  // disturbances are all taken about the same point.
  ObjectSpec object = load_object_spec(args.object_path);
  if (ref) object.torque_frame.reference = *ref;
  if (torque_scale) object.torque_frame.torque_scale = *torque_scale;
  return object;
}

GraspsInput open_grasps_input(const std::string& path) {
  GraspsInput input;
  if (path == "-") {
    // A repeated grasp id in a pipe is judged by its 64-bit hash alone (grasp_csv.hpp).
    input.stream = &std::cin;
    input.name = "standard input";
  } else {
    input.file = open_input_file(path, "grasps file");
    input.stream = &input.file;
    input.name = path;
  }
  return input;
}

void add_grasp_source_options(CLI::App* eval, EvalArguments& args, EvalOptions& options) {
  options.grasps =
      eval->add_option("GRASPS.csv", args.grasps_path,
                       "The grasps CSV file, or - for standard input (required unless --object and "
                       "--markers are given)");
  options.object =
      eval->add_option("--object", args.object_path,
                       "Object TOML file (surface, torque frame, sites, named disturbances); "
                       "needs --markers, replaces GRASPS.csv")
          ->type_name("OBJECT.toml");
  options.markers =
      eval->add_option("--markers", args.markers_path,
                       "Markers CSV (grasp,finger,mx,my,mz in mm) projected onto the --object "
                       "surface; adds per finger the contact point, inward normal and marker "
                       "distance columns")
          ->type_name("MARKERS.csv");
  options.trials =
      eval->add_option("--trials", args.trials_path,
                       "Trials CSV (trial,finger,mx,my,mz plus factor columns; docs/trials.md) "
                       "projected onto the --object surface: one row per trial with its factors "
                       "and q_w_applied")
          ->type_name("TRIALS.csv");
  eval->add_option("--model", args.model, "Contact model")
      ->check(CLI::IsMember(std::vector<std::string>(kContactModelNames.begin(), kContactModelNames.end())))
      ->capture_default_str();
  eval->add_option("--mu", args.mu, "Friction coefficient for contacts without a mu column")
      ->check(mu_value())
      ->type_name("M")
      ->capture_default_str();
  options.edges = eval->add_option("--edges", args.edges, "Friction-cone edges (pcwf)")
                      ->check(integer_in_range(3, kMaxFrictionEdges))
                      ->type_name("N")
                      ->capture_default_str();
  options.torsion_length =
      eval->add_option("--torsion-length", args.torsion_length,
                       "Torsion length e in mm (sfc; 8a/15 for a patch of radius a)")
          ->check(torsion_length_value())
          ->type_name("E")
          ->capture_default_str();
  options.sampling =
      eval->add_option("--sampling", args.sampling, "How sfc samples its limit surface")
          ->check(CLI::IsMember(std::vector<std::string>(kSfcSamplingNames.begin(), kSfcSamplingNames.end())))
          ->capture_default_str();
  options.ref =
      eval->add_option("--ref", args.ref,
                       "Torque reference point c in mm; default 0,0,0, or with --object the "
                       "object's torque_reference (then --ref overrides it, keeping its scale)")
          ->check(reference_point_value())
          ->type_name("X,Y,Z");
  options.torque_scale =
      eval->add_option("--torque-scale", args.torque_scale,
                       "REQUIRED without --object. Torque scale rho in mm (torque coordinates are "
                       "torque/rho), e.g. the object's max radius about --ref; with --object it "
                       "overrides the object's torque_scale")
          ->check(torque_scale_value())
          ->type_name("RHO");
  eval->add_option("--space", args.space, "Space the metrics are computed in")
      ->check(CLI::IsMember({"6d", "slice", "projection"}))
      ->capture_default_str();
  options.free = eval->add_option("--free", args.free,
                                  "The three free coordinates of slice/projection, among "
                                  "fx fy fz tx ty tz")
                     ->check(coordinate_triple())
                     ->type_name("C1,C2,C3")
                     ->capture_default_str();
  options.slice_at = eval->add_option("--slice-at", args.slice_at,
                                      "Values of the three fixed wrench coordinates of a slice, in "
                                      "coordinate order (N; torque coordinates are torque/rho)")
                         ->check(slice_values_value())
                         ->type_name("V1,V2,V3")
                         ->capture_default_str();
  eval->add_option("--disturbance", args.disturbances,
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
}

}  // namespace gwsweep::cli
