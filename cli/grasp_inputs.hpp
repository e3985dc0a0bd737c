#pragma once
// What `eval` and `plot gws` share: the options that say which grasps (a grasps CSV, or an object
// with markers or trials), which contact model, torque frame and space, and which disturbances,
// with their checks and conversions. One definition, so the two commands accept the same
// options with the same names, defaults, checks and messages (docs/cli.md).

#include <fstream>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "engine/evaluation/grasp_evaluation.hpp"
#include "engine/evaluation/marker_grasps.hpp"
#include "engine/formats/marker_csv.hpp"
#include "engine/formats/object_loader.hpp"
#include "engine/formats/trials_csv.hpp"

namespace gwsweep::cli {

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
  std::string norm = "l1";  ///< eval only (plot gws draws the L1 hull)
  std::string free = "fz,tx,ty";
  std::string slice_at = "0,0,0";
  std::vector<std::string> disturbances;
  std::vector<std::string> disturbance_sets;  ///< eval only: --disturbance-set values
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

// One --disturbance value: six numbers, the name of a disturbance set of the object, or `all`.
struct DisturbanceRequest {
  std::optional<Disturbance> numeric;  // physical force and torque about the reference point
  std::string name;                    // when not numeric: a set name, or kAllDisturbances
};

// The disturbances in column order with their column labels: a set's name, or the position in
// the whole list for a numeric one. Named sets are taken about the object's torque reference.
// `object` is null for a grasps CSV, where disturbance_requests admitted numeric values only.
struct ResolvedDisturbances {
  std::vector<Disturbance> loads;
  std::vector<std::string> labels;
};

/// Adds the shared options (GRASPS.csv, --object, --markers, --trials, --model, --mu, --edges,
/// --torsion-length, --sampling, --ref, --torque-scale, --space, --free, --slice-at,
/// --disturbance) to `command`, bound to `args` (whose values are the defaults shown) and
/// recorded in `options`.
void add_grasp_source_options(CLI::App* command, EvalArguments& args, EvalOptions& options);

/// The grasps CSV named on the command line, open: `-` is standard input (a pipe; the reader
/// streams it), any other path a regular file (engine/formats/input_file.hpp). `name` is what
/// messages call it.
struct GraspsInput {
  std::ifstream file;
  std::istream* stream = nullptr;
  std::string name;
};
GraspsInput open_grasps_input(const std::string& path);

/// Whether the option was given on the command line.
bool given(const CLI::Option* option);

/// Where the grasps come from: false for a grasps CSV, true for an object with markers or
/// trials. Throws a usage error unless exactly one source is given.
bool from_markers(const EvalOptions& options);

/// A trials file as marker grasps (one per trial, fingers in the file's common order).
MarkerFile trials_as_markers(const TrialsFile& trials);

ContactModel contact_model(const EvalArguments& args, const EvalOptions& options);
/// The torque frame of a grasps CSV (all from the command line; --torque-scale required).
TorqueFrame torque_frame(const EvalArguments& args, const EvalOptions& options);
Space metric_space(const EvalArguments& args, const EvalOptions& options);

std::vector<DisturbanceRequest> disturbance_requests(const EvalArguments& args, bool with_object);
/// `object` is null for a grasps CSV (numeric disturbances only).
ResolvedDisturbances resolve_disturbances(const std::vector<DisturbanceRequest>& requests,
                                          const ObjectSpec* object);

/// The object file of --object with the --ref and --torque-scale overrides applied (both parsed
/// before the file is read: command-line errors first).
ObjectSpec load_object_in_frame(const EvalArguments& args, const EvalOptions& options);

}  // namespace gwsweep::cli
