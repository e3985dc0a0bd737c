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

#include "cli/disturbance_set_option.hpp"
#include "cli/grasp_inputs.hpp"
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

// The --disturbance-set values: their members join `loads` after what is there (one Q_w each,
// reduced to the set's three columns when the row is written) and their labels the layout.
void add_disturbance_sets(const EvalArguments& args, const ObjectSpec* object,
                          std::vector<Disturbance>& loads, EvalTableLayout& layout) {
  const LabelledSets sets = parse_disturbance_sets(args.disturbance_sets, object);
  append_set_members(loads, sets.sets);
  layout.set_labels = sets.labels;
  for (const DisturbanceSet& set : sets.sets) layout.set_members.push_back(set.members.size());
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
  add_disturbance_sets(args, nullptr, model.disturbances, model.layout);
  check_layout(model.layout, args.grasps_path);

  GraspsInput input = open_grasps_input(args.grasps_path);
  // The header is read before the output is created: a wrong file leaves nothing behind.
  GraspCsvReader reader(*input.stream, input.name, default_mu);
  PartialFile table(out);
  evaluate_grasps_csv(reader, model, table, pipeline_options(args));
  table.commit();
}

void run_eval_markers(const EvalArguments& args, GraspEvalOptions eval_options,
                      const EvalOptions& options, double mu,
                      const std::vector<DisturbanceRequest>& requests, const OutputTarget& out) {
  // The overrides are parsed before any file is read (command-line errors first).
  const ObjectSpec object = load_object_in_frame(args, options);
  eval_options.frame = object.torque_frame;
  ResolvedDisturbances loads = resolve_disturbances(requests, &object);

  EvalTableLayout layout;
  layout.disturbance_labels = loads.labels;
  layout.linf = eval_options.norm == GwsNorm::linf;
  add_disturbance_sets(args, &object, loads.loads, layout);
  // Every Q_w a row carries: the labelled ones, then the sets' members.
  const std::size_t row_q_w = loads.loads.size();
  if (args.trials_path.empty()) {
    const std::vector<MarkerGrasp> grasps =
        load_marker_grasps(args.markers_path, object.surface, mu);
    layout.fingers = finger_layout(grasps, args.markers_path);
    check_layout(layout, args.markers_path);
    const std::size_t columns = row_q_w;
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
  const std::size_t columns = row_q_w;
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
  // Sets without the object (wrench lists and polytopes) are checked now, with the other
  // command-line problems; those that name the object's sets or sites once it is read.
  if (!markers) static_cast<void>(parse_disturbance_sets(args.disturbance_sets, nullptr));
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

  add_grasp_source_options(eval, *args, options);
  options.applied =
      eval->add_option("--applied", args->applied,
                       "With --trials: the factor naming each trial's applied disturbance set")
          ->type_name("FACTOR")
          ->capture_default_str();
  eval->add_option("--threads", args->threads,
                   "Threads (default: all cores, or OMP_NUM_THREADS); the table is the same for "
                   "any number")
      ->check(integer_in_range(0, kMaxThreads))
      ->type_name("N")
      ->capture_default_str();
  eval->add_option(
          "--norm", args->norm,
          "l1: the total normal force is bounded (columns q_eps, q_w_*); linf: each "
          "finger's normal force is (columns q_eps_linf, q_w_linf_*; docs/semantics.md 10)")
      ->check(CLI::IsMember({"l1", "linf"}))
      ->capture_default_str();
  eval->add_option("--disturbance-set", args->disturbance_sets,
                   "A set of disturbances with columns q_w_worst_S, resisted_fraction_S, "
                   "tws_scale_S (linf: q_w_worst_linf_S, ...): list:W;W;... or polytope:W;W;... "
                   "(W = FX,FY,FZ,TX,TY,TZ), or with --object a NAME of its [disturbance_sets] or "
                   "combinations:COUNT:MASS_G:SITE,SITE,...; S is the name or the set's position. "
                   "Repeatable (docs/semantics.md 11)")
      ->type_name("NAME|KIND:...")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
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
