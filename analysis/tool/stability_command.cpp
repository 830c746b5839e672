// `sbtool stability`: the time-step stability map from the screen output of short shears.

#include "command_registry.hpp"
#include "snapshot_args.hpp"

#include "splitbottom/reports/stability_map.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <vector>

namespace sbtool {
namespace {

struct StabilityArgs {
  std::vector<std::string> screens;
  double blowup = 10.0;
  std::string out;
};

CLI::App *add_stability_command(CLI::App &app, StabilityArgs &args)
{
  auto *cmd = app.add_subcommand(
      "stability", "The time-step stability map: per short shear (its screen output), t_c/dt, the "
                   "largest kinetic energy over that of the first good run of its kc, whether the "
                   "plugin warned about the time step, and whether the run failed (an error, a "
                   "kinetic energy that is not finite, or an energy blow-up)");
  cmd->add_option("--screen", args.screens,
                  "Screen output of a run (or its folder, holding screen.txt); runs of one kc in "
                  "the order to compare them, the first being the reference")
      ->required();
  cmd->add_option("--blowup", args.blowup, "Kinetic energy over the reference's that fails a run")
      ->capture_default_str();
  cmd->add_option("--out", args.out, "Also write the table to this file");
  return cmd;
}

int run_stability(const StabilityArgs &args)
{
  std::vector<std::filesystem::path> screens;
  for (const auto &s : args.screens)
    screens.push_back(std::filesystem::is_directory(s) ? std::filesystem::path(s) / "screen.txt"
                                                       : std::filesystem::path(s));
  const auto table = splitbottom::stability_table(splitbottom::stability_map(screens, args.blowup));
  fmt::print("{}", table);
  if (!args.out.empty()) open_output_file(args.out) << table;
  return exit_ok;
}

const CommandRegistrar registrar{"stability", add_stability_command, run_stability};

} // namespace

} // namespace sbtool
