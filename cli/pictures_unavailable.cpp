// `plot` and `report` in a gwsweep built without its pictures (-DGWSWEEP_BUILD_VIZ=OFF, the
// default when another project includes gwsweep through add_subdirectory): the subcommands
// exist, so that a user gets a reason and a remedy instead of CLI11's "not expected" message.
#include <string>

#include "cli/plot_command.hpp"
#include "cli/report_command.hpp"
#include "cli/run_cli.hpp"

namespace gwsweep::cli {
namespace {

void add_unavailable(CLI::App& app, const std::string& name, const std::string& description) {
  CLI::App* command = app.add_subcommand(name, description + " (not in this build)");
  command->allow_extras();
  command->callback([name] {
    throw usage_error("gwsweep " + name +
                      ": this gwsweep was built without pictures (GWSWEEP_BUILD_VIZ=OFF); "
                      "configure with -DGWSWEEP_BUILD_VIZ=ON after scripts/install-node-deps.sh");
  });
}

}  // namespace

void add_plot_command(CLI::App& app) {
  add_unavailable(app, "plot", "Pictures of grasp wrench spaces");
}

void add_report_command(CLI::App& app) {
  add_unavailable(app, "report", "One self-contained HTML page of a study");
}

}  // namespace gwsweep::cli
