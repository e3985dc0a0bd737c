#include "cli/summarize_command.hpp"

#include <charconv>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "cli/option_values.hpp"
#include "cli/results_file.hpp"
#include "cli/run_cli.hpp"
#include "io/durable_file.hpp"
#include "io/output_set.hpp"
#include "io/output_target.hpp"
#include "stats/summary_stats.hpp"
#include "stats/summary_table.hpp"

namespace gwsweep::cli {
namespace {

constexpr int kMinResamples = 100;

// Option values as typed; converted after parsing.
struct SummarizeArguments {
  std::vector<std::string> results_paths;
  std::string by;
  std::string metrics;
  std::string ci = "0.95";
  std::string resamples = "10000";
  std::string seed = "0";
  std::string out;
  std::string compare;
  std::string threads = "0";
};

// "a,b,c" -> {"a", "b", "c"}; an empty item is a usage error naming the option.
std::vector<std::string> comma_list(const std::string& text, const std::string& option) {
  std::vector<std::string> items;
  if (text.empty()) return items;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) throw usage_error(option + ": empty name in '" + text + "'");
    items.push_back(item);
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

// A confidence level strictly between 0 and 1.
CLI::Validator open_unit_interval() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (ec != std::errc() || ptr != end) return "'" + text + "' is not a number";
        if (!(value > 0.0 && value < 1.0)) return "'" + text + "' must be in (0, 1), e.g. 0.95";
        return {};
      },
      "");
}

// A seed: a decimal integer in [0, 2^64).
CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (ec != std::errc() || ptr != end) return "'" + text + "' is not an integer in [0, 2^64)";
        return {};
      },
      "");
}

std::uint64_t parse_seed(const std::string& text) {
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) {
    throw usage_error("--seed: '" + text + "' is not an integer in [0, 2^64)");
  }
  return value;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void write_table(const OutputTarget& target, const SummaryOutputTable& table,
                 const std::vector<KeyValue>& provenance) {
  if (ends_with(target.named, ".parquet")) {
    write_summary_parquet(target, table, provenance);
  } else {
    write_output(target, format_summary_csv(table, provenance));
  }
}

void run_summarize(const SummarizeArguments& args) {
  // Command-line problems first (exit status 2), before the file is read.
  SummaryRequest request;
  request.by = comma_list(args.by, "--by");
  request.metrics = comma_list(args.metrics, "--metrics");
  request.bootstrap.level = parse_finite_number(args.ci, "--ci");
  request.bootstrap.resamples =
      static_cast<std::size_t>(parse_integer(args.resamples, "--resamples"));
  request.bootstrap.seed = parse_seed(args.seed);
  request.bootstrap.threads = parse_integer(args.threads, "--threads");
  try {
    if (!args.compare.empty()) request.compare = parse_compare_spec(args.compare);
  } catch (const SummaryRequestError& e) {
    throw usage_error(e.what());
  }

  // Where the outputs go, checked before the input is read (never renamed over a device).
  // A regular file's format is its extension; a stream (device, FIFO, "-") gets CSV.
  std::optional<OutputTarget> out, compare_out;
  if (!args.out.empty()) {
    out = resolve_output_target(args.out);
    if (out->is_regular() && !ends_with(args.out, ".csv") && !ends_with(args.out, ".parquet")) {
      throw usage_error("--out: '" + args.out + "' must end in .csv or .parquet");
    }
    if (request.compare) {
      if (!out->is_regular()) {
        throw usage_error(
            "--out: --compare writes two tables (FILE and its .compare table): "
            "give a regular file, not '" +
            args.out + "'");
      }
      compare_out = resolve_output_target(comparison_output_path(args.out));
    }
  }

  const LoadedResults results = load_results(args.results_paths);
  Summary summary;
  try {
    summary = summarize_table(results.schema, results.rows, request);
  } catch (const SummaryRequestError& e) {
    throw usage_error(e.what());
  }

  // Everything is computed: write the files, then print (so a failed write shows no table).
  if (!args.out.empty()) {
    const std::vector<KeyValue> provenance = summary_provenance(summary, results.label);
    if (summary.compare) {
      // Two tables: both or neither (io/output_set.hpp).
      OutputSet outputs;
      const OutputTarget table_at = outputs.stage(*out);
      const OutputTarget compare_at = outputs.stage(*compare_out);
      write_table(table_at, summary_output_table(summary), provenance);
      write_table(compare_at, comparison_output_table(summary), provenance);
      outputs.commit();
    } else {
      write_table(*out, summary_output_table(summary), provenance);
    }
  }
  if (out && out->kind == OutputKind::standard_output) return;  // the CSV went there instead
  std::cout << format_summary_text(summary, results.label) << std::flush;
  if (!std::cout) throw std::runtime_error("standard output: write failed");
}

}  // namespace

void add_summarize_command(CLI::App& app) {
  auto args = std::make_shared<SummarizeArguments>();
  CLI::App* cmd =
      app.add_subcommand("summarize",
                         "Per-group statistics of a result file's Q metrics (count, force-closure "
                         "fraction, mean, sd, median, resisted fraction) with bootstrap percentile "
                         "and BCa confidence intervals");
  cmd->add_option("RESULTS.parquet", args->results_paths,
                  "A result file written by gwsweep, or all the shards of one run (run --shard)")
      ->required();
  cmd->add_option("--by", args->by, "Group by these columns (comma-separated); default: all rows")
      ->type_name("COL,...");
  cmd->add_option("--metrics", args->metrics,
                  "Numeric columns to summarise (comma-separated); default: every q_* column")
      ->type_name("M,...");
  cmd->add_option("--ci", args->ci, "Confidence level of the intervals, in (0, 1)")
      ->check(open_unit_interval())
      ->type_name("LEVEL")
      ->capture_default_str();
  cmd->add_option("--resamples", args->resamples, "Bootstrap resamples (at least 100)")
      ->check(integer_at_least(kMinResamples))
      ->type_name("B")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the bootstrap's counter-based generator")
      ->check(seed_value())
      ->type_name("S")
      ->capture_default_str();
  cmd->add_option("--out", args->out,
                  "Also write the table to FILE.csv or FILE.parquet (with --compare, the "
                  "comparisons go to FILE.compare.csv / FILE.compare.parquet); a device or FIFO "
                  "gets CSV, and '-' prints the CSV instead of the text table")
      ->type_name("FILE");
  cmd->add_option("--compare", args->compare,
                  "Difference of means B - A between the rows where COL is A and where it is B "
                  "(within each --by group)")
      ->type_name("COL=A,B");
  cmd->add_option("--threads", args->threads, "OpenMP threads for the bootstrap; 0: all cores")
      ->check(integer_in_range(0, kMaxThreads))
      ->type_name("N")
      ->capture_default_str();
  cmd->callback([args] { run_summarize(*args); });
}

}  // namespace gwsweep::cli
