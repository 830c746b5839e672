// `sbtool floor`: mobile grains pressed into the smooth floor, per particle snapshot of runs.

#include "command_registry.hpp"
#include "snapshot_args.hpp"

#include "splitbottom/contacts/floor_squeeze.hpp"
#include "splitbottom/io/run_info.hpp"
#include "splitbottom/io/run_snapshots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace sbtool {
namespace {

struct FloorArgs {
  std::vector<std::string> runs;
  double threshold_over_radius = 0.1;
  std::string out;
};

CLI::App *add_floor_command(CLI::App &app, FloorArgs &args)
{
  auto *cmd = app.add_subcommand(
      "floor", "Mobile grains pressed into the smooth floor, per particle snapshot: how many sink "
               "deeper than the threshold, the deepest (overlap / radius), how far from the "
               "split they lie; the fastest mobile grain and where it is; the free floor between "
               "the bottom's resting and rotating glued grains at the split");
  cmd->add_option("--run", args.runs, "Run folder or snapshot file (.h5); one or more")->required();
  cmd->add_option("--threshold", args.threshold_over_radius,
                  "A grain counts as sunk past this floor overlap over its radius")
      ->capture_default_str();
  cmd->add_option("--out", args.out, "Also write the table to this file");
  return cmd;
}

int run_floor(const FloorArgs &args)
{
  // each run named as given (without a trailing slash), the column as wide as the longest
  std::vector<std::string> names;
  std::size_t width = 22;
  for (auto name : args.runs) {
    while (name.size() > 1 && name.back() == '/') name.pop_back();
    width = std::max(width, name.size());
    names.push_back(name);
  }
  std::string table =
      fmt::format("{:<{}} {:>8} {:>7} {:>9} {:>14} {:>12} {:>10} {:>11} {:>10} {:>12}\n", "run",
                  width, "step", "n_sunk", "deepest", "r_min-Rs_mm", "r_max-Rs_mm", "vmax_m/s",
                  "at_r-Rs_mm", "at_z_mm", "split_gap_mm");
  for (std::size_t k = 0; k < args.runs.size(); ++k) {
    const auto info = splitbottom::read_run_info(args.runs[k]);
    const splitbottom::RunSnapshots snapshots(args.runs[k]);
    for (const auto step : snapshots.particle_steps()) {
      const auto s = splitbottom::floor_squeeze(snapshots.particles(step), info.cell.split_radius_m,
                                                args.threshold_over_radius);
      auto mm = [](const std::optional<double> &v, int digits = 1) {
        return v ? fmt::format("{:.{}f}", 1e3 * *v, digits) : std::string("-");
      };
      table += fmt::format("{:<{}} {:>8} {:>7} {:>9.3f} {:>14} {:>12} {:>10.3f} {:>11} {:>10} "
                           "{:>12}\n",
                           names[k], width, s.timestep, s.sunk, s.deepest_overlap_over_radius,
                           mm(s.r_min_minus_split_m), mm(s.r_max_minus_split_m), s.fastest_m_per_s,
                           mm(s.fastest_r_minus_split_m), mm(s.fastest_z_m), mm(s.split_gap_m, 2));
    }
  }
  fmt::print("{}", table);
  if (!args.out.empty()) open_output_file(args.out) << table;
  return exit_ok;
}

const CommandRegistrar registrar{"floor", add_floor_command, run_floor};

} // namespace

} // namespace sbtool
