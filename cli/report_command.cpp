#include "cli/report_command.hpp"

#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/option_values.hpp"
#include "cli/results_file.hpp"
#include "cli/run_cli.hpp"
#include "io/durable_file.hpp"
#include "io/output_target.hpp"
#include "viz/report_data.hpp"
#include "viz/report_page.hpp"

namespace gwsweep::cli {
namespace {

struct ReportArguments {
  std::vector<std::string> results_paths;
  std::string out;
  std::string resamples = "10000";
  std::string seed = "0";
  std::string threads = "0";
  bool quiet = false;
};

std::uint64_t parse_seed(const std::string& text) {
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size())
    throw usage_error("--seed: '" + text + "' is not an integer in [0, 2^64)");
  return value;
}

// Stage lines on stderr, only for a person watching a terminal (a log or a test sees nothing),
// each with the seconds since the start: a report of a large study takes a while.
class Progress {
 public:
  explicit Progress(bool quiet) : on_(!quiet && ::isatty(STDERR_FILENO) == 1) {}
  void operator()(std::string_view stage) const {
    if (!on_) return;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "gwsweep report: %6.1f s  %.*s\n", seconds, int(stage.size()),
                 stage.data());
  }

 private:
  bool on_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

void run_report(const ReportArguments& args) {
  // Command-line problems and the output first (exit status 2), before any file is read.
  viz::ReportOptions options;
  options.bootstrap.resamples =
      static_cast<std::size_t>(parse_integer(args.resamples, "--resamples"));
  options.bootstrap.seed = parse_seed(args.seed);
  options.bootstrap.threads = parse_integer(args.threads, "--threads");
  const OutputTarget out = resolve_output_target(args.out);
  // A regular file must be named .html: `--out RESULTS.parquet` would otherwise replace the
  // results with their report.
  if (out.is_regular() && !args.out.ends_with(".html") && !args.out.ends_with(".htm"))
    throw usage_error("--out: '" + args.out + "' must end in .html");

  const Progress progress(args.quiet);
  options.progress = [&progress](std::string_view stage) { progress(stage); };
  progress("reading " + std::to_string(args.results_paths.size()) + " file(s)");
  const LoadedResults results = load_results(args.results_paths);
  const viz::ReportData data = viz::build_report_data(
      {results.label, &results.schema, &results.rows, &results.metadata}, options);
  progress("writing " + args.out);
  write_output(out, viz::report_page_html(data));
  progress("done");
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArguments>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "One self-contained HTML page of a study: settings, fractions, distributions, sensitivity "
      "curves with bootstrap bands, analyses, samples for GWS pictures");
  cmd->add_option("RESULTS.parquet", args->results_paths,
                  "A result file written by gwsweep run, or all the shards of one run")
      ->required();
  cmd->add_option("--out", args->out,
                  "The page (REPORT.html: replaced atomically; a device or FIFO is written "
                  "straight)")
      ->type_name("REPORT.html")
      ->required();
  cmd->add_option("--resamples", args->resamples,
                  "Bootstrap resamples of the fractions and curves (as summarize's; the analyses "
                  "keep the study's own)")
      ->check(integer_at_least(100))
      ->type_name("B")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of those bootstrap intervals (as summarize's)")
      ->type_name("S")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads,
                  "OpenMP threads; 0: all cores. No number depends on it")
      ->check(integer_in_range(0, kMaxThreads))
      ->type_name("N")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "No progress lines on a terminal");
  cmd->callback([args] { run_report(*args); });
}

}  // namespace gwsweep::cli
