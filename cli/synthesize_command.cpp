#include "cli/synthesize_command.hpp"

#include <memory>
#include <string>
#include <vector>

#include "io/durable_file.hpp"
#include "io/output_target.hpp"
#include "jobs/trial_synthesis.hpp"

namespace gwsweep::cli {
namespace {

struct SynthesizeArguments {
  std::string design;
  std::string out = "-";
};

void run_synthesize(const SynthesizeArguments& args) {
  // Where the table goes, checked before any input is read (never renamed over a device).
  const OutputTarget out = resolve_output_target(args.out);
  const TrialDesign design = load_trial_design(args.design);
  const std::vector<AdaptedRotation> rotations = adapted_rotations(design);
  const std::vector<SynthesizedTrial> trials = synthesize_trials(design, rotations);
  write_output(out, format_trials_csv(design, trials, rotations, args.design));
}

}  // namespace

void add_synthesize_command(CLI::App& app) {
  auto args = std::make_shared<SynthesizeArguments>();
  CLI::App* cmd = app.add_subcommand(
      "synthesize-trials",
      "Write a SYNTHETIC trials CSV (not recorded data) from a design file (TOML): tripod grasps "
      "in blocked and random conditions with a tunable adaptation (docs/synthetic-trials.md)");
  cmd->add_option("design", args->design, "Design file (TOML)")->required();
  cmd->add_option("--out", args->out,
                  "Output trials CSV, written atomically; a symlink's target is written; a "
                  "device, FIFO or '-' (standard output, the default) is written straight");
  cmd->callback([args] { run_synthesize(*args); });
}

}  // namespace gwsweep::cli
