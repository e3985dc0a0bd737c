#include "cli/plot_command.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/grasp_inputs.hpp"
#include "cli/option_values.hpp"
#include "cli/run_cli.hpp"
#include "engine/formats/grasp_csv.hpp"
#include "engine/formats/input_error.hpp"
#include "io/durable_file.hpp"
#include "io/output_target.hpp"
#include "viz/gws_page.hpp"
#include "viz/gws_scene.hpp"
#include "viz/gws_svg.hpp"

namespace gwsweep::cli {
namespace {

// More panels than this side by side are unreadable; the user picks with --grasp.
constexpr std::size_t kMaxPanels = 8;

struct PlotArguments {
  EvalArguments grasps;
  std::string grasp_ids;
  std::string html_out;
  std::string svg_out;
  bool object_view = false;
};

struct PlotOptions {
  EvalOptions grasps;
  CLI::Option* grasp_ids = nullptr;
  CLI::Option* html_out = nullptr;
  CLI::Option* svg_out = nullptr;
};

struct NamedGrasp {
  std::string name;
  std::vector<Contact> contacts;
};

std::vector<std::string> split_ids(const std::string& text) {
  std::vector<std::string> ids;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string id = text.substr(start, comma - start);
    if (id.empty()) throw usage_error("--grasp: empty grasp id in " + quoted_for_message(text));
    ids.push_back(id);
    start = comma + 1;
  }
  return ids;
}

// The grasps to draw: those named by --grasp, in that order, or all of a small file.
std::vector<NamedGrasp> choose(std::vector<NamedGrasp> all, const PlotArguments& args,
                               const PlotOptions& options, const std::string& source) {
  if (!given(options.grasp_ids)) {
    if (all.empty()) throw InputError(source, "no grasps to draw");
    if (all.size() > kMaxPanels)
      throw usage_error(source + " has " + std::to_string(all.size()) + " grasps: choose up to " +
                        std::to_string(kMaxPanels) + " with --grasp ID[,ID...]");
    return all;
  }
  const std::vector<std::string> ids = split_ids(args.grasp_ids);
  if (ids.size() > kMaxPanels)
    throw usage_error("--grasp: at most " + std::to_string(kMaxPanels) + " grasps side by side");
  std::vector<NamedGrasp> chosen;
  for (const std::string& id : ids) {
    const auto it =
        std::find_if(all.begin(), all.end(), [&](const NamedGrasp& g) { return g.name == id; });
    if (it == all.end()) {
      std::string known;
      for (std::size_t i = 0; i < all.size() && i < 5; ++i) known += (i ? ", " : "") + all[i].name;
      if (all.size() > 5) known += ", ...";
      throw usage_error("--grasp: no grasp " + quoted_for_message(id) + " in " + source +
                        " (it has " + std::to_string(all.size()) + ": " + known + ")");
    }
    chosen.push_back(*it);
  }
  return chosen;
}

void run_plot_gws(const PlotArguments& args, const PlotOptions& options) {
  // Command-line problems first (exit status 2), before any file is touched.
  const EvalArguments& in = args.grasps;
  const bool markers = from_markers(options.grasps);
  GraspEvalOptions eval_options;
  eval_options.model = contact_model(in, options.grasps);
  eval_options.space = metric_space(in, options.grasps);
  if (eval_options.space.kind == SpaceKind::full6d)
    throw usage_error(
        "--space 6d cannot be drawn: a picture shows a 3-D space; use --space slice (the 6-D "
        "hull cut where the other coordinates are --slice-at) or --space projection");
  const double mu = parse_finite_number(in.mu, "--mu");
  const std::vector<DisturbanceRequest> requests = disturbance_requests(in, markers);
  if (!given(options.html_out) && !given(options.svg_out))
    throw usage_error("nothing to write: give --out FILE.html and/or --svg FILE.svg");
  std::optional<OutputTarget> html, svg;
  if (given(options.html_out)) html = resolve_output_target(args.html_out);
  if (given(options.svg_out)) svg = resolve_output_target(args.svg_out);

  std::vector<NamedGrasp> all;
  ResolvedDisturbances loads;
  std::string source;
  if (!markers) {
    eval_options.frame = torque_frame(in, options.grasps);
    loads = resolve_disturbances(requests, nullptr);
    GraspsInput input = open_grasps_input(in.grasps_path);
    source = input.name;
    for (GraspRecord& g : parse_grasps_csv(*input.stream, input.name, mu))
      all.push_back({std::move(g.id), std::move(g.contacts)});
  } else {
    const ObjectSpec object = load_object_in_frame(in, options.grasps);
    eval_options.frame = object.torque_frame;
    loads = resolve_disturbances(requests, &object);
    const bool trials = !in.trials_path.empty();
    source = trials ? in.trials_path : in.markers_path;
    const std::vector<MarkerGrasp> grasps =
        trials ? project_marker_grasps(trials_as_markers(read_trials_csv(in.trials_path)),
                                       object.surface, mu)
               : load_marker_grasps(in.markers_path, object.surface, mu);
    for (const MarkerGrasp& g : grasps) all.push_back({g.name, g.contacts});
  }
  for (std::size_t k = 0; k < loads.loads.size(); ++k) loads.loads[k].name = loads.labels[k];

  std::vector<viz::GwsScene> scenes;
  for (const NamedGrasp& g : choose(std::move(all), args, options, source))
    scenes.push_back(viz::make_gws_scene(g.name, g.contacts, eval_options, loads.loads));
  // Everything is computed before anything is written.
  std::string html_text, svg_text;
  if (html) {
    viz::GwsPageOptions page;
    page.object_view = args.object_view;
    page.title = "gwsweep plot gws: " + source;
    html_text = viz::gws_page(scenes, page);
  }
  if (svg) svg_text = viz::gws_svg(scenes);
  if (html) write_output(*html, html_text);
  if (svg) write_output(*svg, svg_text);
}

}  // namespace

void add_plot_command(CLI::App& app) {
  CLI::App* plot = app.add_subcommand("plot", "Pictures of grasps: `plot gws` draws the GWS");
  plot->require_subcommand(1);
  auto args = std::make_shared<PlotArguments>();
  PlotOptions options;
  CLI::App* gws = plot->add_subcommand(
      "gws",
      "The grasp wrench space of chosen grasps in slice or projection space (the hull, the Q_eps "
      "ball, each disturbance with its Q_w and exit point), as an interactive HTML page (--out) "
      "and/or a static SVG (--svg); grasps as for eval");
  args->grasps.space = "slice";  // 6d cannot be drawn: the default is the paper's slice
  add_grasp_source_options(gws, args->grasps, options.grasps);
  options.grasp_ids =
      gws->add_option("--grasp", args->grasp_ids,
                      "The grasps to draw, side by side with one shared scale (default: all, "
                      "at most 8)")
          ->type_name("ID[,ID...]");
  const auto file_name = CLI::Validator(
      [](std::string& text) { return text.empty() ? std::string("empty file name") : ""; }, "");
  options.html_out = gws->add_option("--out", args->html_out,
                                     "Self-contained interactive HTML page (opens offline)")
                         ->check(file_name)
                         ->type_name("FILE.html");
  options.svg_out = gws->add_option("--svg", args->svg_out, "Static SVG picture for papers")
                        ->check(file_name)
                        ->type_name("FILE.svg");
  gws->add_flag("--object-view", args->object_view,
                "In the HTML page, show each grasp's contacts and friction cones beside its GWS");
  gws->callback([args, options] { run_plot_gws(*args, options); });
}

}  // namespace gwsweep::cli
