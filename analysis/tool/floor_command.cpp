// `sbtool floor`: mobile grains pressed into the smooth floor, per particle snapshot of runs.

#include "commands.hpp"
#include "snapshot_args.hpp"

#include "splitbottom/floor_squeeze.hpp"
#include "splitbottom/run_info.hpp"
#include "splitbottom/run_snapshots.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace sbtool {

CLI::App *add_floor_command(CLI::App &app, FloorArgs &args)
{
  auto *cmd = app.add_subcommand(
      "floor", "Mobile grains pressed into the smooth floor, per particle snapshot: how many sink "
               "deeper than the threshold, the deepest (overlap / radius), and how far from the "
               "split they lie");
  cmd->add_option("--run", args.runs, "Run folder or snapshot file (.h5); one or more")->required();
  cmd->add_option("--threshold", args.threshold_over_radius,
                  "A grain counts as sunk past this floor overlap over its radius")
      ->capture_default_str();
  cmd->add_option("--out", args.out, "Also write the table to this file");
  return cmd;
}

int run_floor(const FloorArgs &args)
{
  std::string table = fmt::format("{:<22} {:>8} {:>7} {:>9} {:>14} {:>12}\n", "run", "step",
                                  "n_sunk", "deepest", "r_min-Rs_mm", "r_max-Rs_mm");
  for (const auto &run : args.runs) {
    const auto info = splitbottom::read_run_info(run);
    const splitbottom::RunSnapshots snapshots(run);
    fs::path p = fs::absolute(run).lexically_normal();
    if (p.filename().empty()) p = p.parent_path(); // a trailing slash
    const std::string leaf = fs::is_directory(p) ? p.filename().string() : p.stem().string();
    const std::string name = info.scene.empty() ? leaf : info.scene + "/" + leaf;
    for (const auto step : snapshots.particle_steps()) {
      const auto s = splitbottom::floor_squeeze(snapshots.particles(step), info.cell.split_radius_m,
                                                args.threshold_over_radius);
      auto mm = [](const std::optional<double> &v) {
        return v ? fmt::format("{:.1f}", 1e3 * *v) : std::string("-");
      };
      table += fmt::format("{:<22} {:>8} {:>7} {:>9.3f} {:>14} {:>12}\n", name, s.timestep, s.sunk,
                           s.deepest_overlap_over_radius, mm(s.r_min_minus_split_m),
                           mm(s.r_max_minus_split_m));
    }
  }
  fmt::print("{}", table);
  if (!args.out.empty()) open_output_file(args.out) << table;
  return exit_ok;
}

} // namespace sbtool
