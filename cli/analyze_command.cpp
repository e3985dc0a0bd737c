#include "cli/analyze_command.hpp"

#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli/option_values.hpp"
#include "cli/results_file.hpp"
#include "cli/run_cli.hpp"
#include "engine/formats/input_error.hpp"
#include "engine/formats/input_file.hpp"
#include "io/durable_file.hpp"
#include "io/output_target.hpp"
#include "stats/analysis_spec.hpp"
#include "stats/trial_analyses.hpp"

namespace gwsweep::cli {
namespace {

struct AnalyzeArguments {
  std::vector<std::string> results_paths;
  std::string analyses_path;
  std::string out;
  std::string resamples;
  std::string permutations;
  std::string seed;
  std::string threads = "0";
  bool verdicts = false;
};

std::string file_text(const std::string& path) { return read_input_text(path, "analyses file"); }

void run_analyze(const AnalyzeArguments& args) {
  // Command-line problems first (exit status 2), before any file is read.
  std::optional<std::size_t> resamples, permutations;
  std::optional<std::uint64_t> seed;
  if (!args.resamples.empty())
    resamples = static_cast<std::size_t>(parse_integer(args.resamples, "--resamples"));
  if (!args.permutations.empty())
    permutations = static_cast<std::size_t>(parse_integer(args.permutations, "--permutations"));
  if (!args.seed.empty()) seed = static_cast<std::uint64_t>(parse_integer(args.seed, "--seed"));
  const int threads = parse_integer(args.threads, "--threads");
  std::optional<OutputTarget> out;
  if (!args.out.empty()) out = resolve_output_target(args.out);

  const LoadedResults results = load_results(args.results_paths);
  // The analyses: the study's own (its text is in the file), or another file's [analysis].
  AnalysisSpec spec;
  if (!args.analyses_path.empty()) {
    spec = parse_analysis_spec(file_text(args.analyses_path), args.analyses_path);
  } else {
    const std::string text = metadata_value(results.metadata, "gwsweep.study_toml");
    if (text.empty())
      throw std::runtime_error(results.label +
                               ": records no study (not written by gwsweep run?); "
                               "give the analyses with --analyses FILE.toml");
    const std::string study = metadata_value(results.metadata, "gwsweep.study_file");
    spec = parse_analysis_spec(text, study.empty() ? results.label : study);
  }
  if (spec.empty())
    throw usage_error(args.analyses_path.empty()
                          ? "no analyses: the study has no [[analysis.spread]] or "
                            "[[analysis.compare]] (docs/analyses.md), and no --analyses FILE.toml "
                            "was given"
                          : "no analyses: " + args.analyses_path +
                                " has no [[analysis.spread]] or [[analysis.compare]]");
  if (resamples) spec.resamples = *resamples;
  if (permutations) spec.permutations = *permutations;
  if (seed) spec.seed = *seed;

  AnalysisReport report;
  try {
    report = run_analyses(spec, results.schema, results.rows, threads);
  } catch (const std::invalid_argument& e) {
    throw usage_error(e.what());
  }
  // Everything is computed: write the file, then print (a failed write shows no table).
  if (out) write_output(*out, format_analysis_csv(report, results.label));
  if (out && out->kind == OutputKind::standard_output) return;
  std::cout << format_analysis_text(report, results.label, args.verdicts) << std::flush;
  if (!std::cout) throw std::runtime_error("standard output: write failed");
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto args = std::make_shared<AnalyzeArguments>();
  CLI::App* cmd = app.add_subcommand(
      "analyze",
      "Run a study's analyses of trials (contact spread, comparisons of levels with "
      "trial-bootstrap intervals and permutation p-values) at every grid point");
  cmd->add_option("results", args->results_paths,
                  "Results file (Parquet) of a study of trials, or all the shards of one run")
      ->required();
  cmd->add_option("--analyses", args->analyses_path,
                  "A TOML file whose [analysis] section replaces the study's")
      ->type_name("FILE.toml");
  cmd->add_option("--out", args->out,
                  "Also write every row as CSV (a regular file atomically; '-' prints the CSV "
                  "instead of the tables)")
      ->type_name("FILE.csv");
  cmd->add_option("--resamples", args->resamples, "Bootstrap resamples (overrides the study's)")
      ->check(integer_at_least(100));
  cmd->add_option("--permutations", args->permutations, "Permutations (overrides the study's)")
      ->check(integer_at_least(100));
  cmd->add_option("--seed", args->seed,
                  "Seed of the intervals and p-values (overrides the study's)")
      ->check(integer_at_least(0));
  cmd->add_option("--threads", args->threads,
                  "Threads (default: all cores); results do not depend on it")
      ->check(integer_in_range(0, kMaxThreads));
  cmd->add_flag(
      "--verdicts", args->verdicts,
      "Print only the verdicts of each compare (its verdict matrices on a two-axis sweep)");
  cmd->callback([args] { run_analyze(*args); });
}

}  // namespace gwsweep::cli
