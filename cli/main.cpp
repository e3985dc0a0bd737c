// The gwsweep program: one CLI11 app, one file per subcommand, one error boundary (run_cli).
#include <CLI/CLI.hpp>

#include "cli/analyze_command.hpp"
#include "cli/eval_command.hpp"
#include "cli/merge_command.hpp"
#include "cli/report_command.hpp"
#include "cli/plot_command.hpp"
#include "cli/run_cli.hpp"
#include "cli/run_command.hpp"
#include "cli/summarize_command.hpp"
#include "cli/synthesize_command.hpp"
#include "gwsweep/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"gwsweep: grasp-quality metrics (force closure, Q_eps, Q_w) in batch", "gwsweep"};
  app.set_version_flag("--version", std::string("gwsweep ") + GWSWEEP_VERSION);
  app.require_subcommand(1);
  // Subcommands: add one line per add_<name>_command.
  gwsweep::cli::add_eval_command(app);
  gwsweep::cli::add_run_command(app);
  gwsweep::cli::add_summarize_command(app);
  gwsweep::cli::add_analyze_command(app);
  gwsweep::cli::add_synthesize_command(app);
  gwsweep::cli::add_merge_command(app);
  gwsweep::cli::add_report_command(app);
  gwsweep::cli::add_plot_command(app);
  return gwsweep::cli::run_cli(app, argc, argv);
}
