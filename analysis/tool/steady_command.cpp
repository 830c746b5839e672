// `sbtool steady`: from the windows of `sbtool windows --csv`, whether each quantity of a run is
// still drifting, where it settles, and so from which angle its windows may be averaged.

#include "command_registry.hpp"
#include "snapshot_args.hpp"
#include "window_series.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

namespace sbtool {
namespace {

struct SteadyArgs {
  std::vector<std::string> inputs; // [LABEL=]windows.csv
  double from_rad = 0.1;
  double resolve_sigma = 2.0;
  double relative_tolerance = kSteadyRelativeTolerance;
  std::string markdown_out;
};

CLI::App *add_steady_command(CLI::App &app, SteadyArgs &args)
{
  auto *cmd = app.add_subcommand(
      "steady", "Where a run's band, laws and mean overlap settle: one relaxation fitted per "
                "quantity to its windows (from `sbtool windows --csv`), the angle from which "
                "each is steady, and the averaging window that follows");
  cmd->add_option("--in", args.inputs,
                  "[LABEL=]windows.csv, once per run (label: the CSV's folder name)")
      ->required();
  cmd->add_option("--from", args.from_rad,
                  "Fit the windows whose middle is at or beyond this angle [rad] (the first "
                  "window holds the band's forming)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--resolve-sigma", args.resolve_sigma,
                  "A drift counts when it exceeds this many standard errors")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--relative-tolerance", args.relative_tolerance,
                  "A drift left below this fraction of the quantity's mean counts as settled (not "
                  "for Rc, a position)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--markdown", args.markdown_out, "Also write the report to this file");
  return cmd;
}

int run_steady(const SteadyArgs &args)
{
  splitbottom::SteadyStateOptions options;
  options.from_rad = args.from_rad;
  options.resolve_sigma = args.resolve_sigma;
  options.relative_tolerance = args.relative_tolerance;
  std::string md;
  for (const auto &in : args.inputs) {
    md += (md.empty() ? "" : "\n") + steady_state_markdown(read_windows_csv(in), options);
  }
  fmt::print("{}", md);
  if (!args.markdown_out.empty()) open_output_file(args.markdown_out) << md;
  return exit_ok;
}

const CommandRegistrar registrar{"steady", add_steady_command, run_steady};

} // namespace

} // namespace sbtool
