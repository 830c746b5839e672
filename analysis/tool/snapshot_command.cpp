#include "cell_grid.hpp"
#include "command_registry.hpp"
#include "gnuplot.hpp"

#include "splitbottom/io/run_info.hpp"
#include "splitbottom/io/run_snapshots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace sbtool {
namespace {

struct SnapshotPlotArgs {
  std::string run;
  std::optional<std::int64_t> step; // default: the last
  std::string out;
  std::string gnuplot = "gnuplot";
};

namespace fs = std::filesystem;

CLI::App *add_snapshot_command(CLI::App &app, SnapshotPlotArgs &args)
{
  auto *cmd = app.add_subcommand(
      "snapshot", "Plot a particle snapshot as the paper's Fig. 3: the top layer seen from above "
                  "and a slab through the axis seen from the front, grains coloured by "
                  "omega/Omega");
  cmd->add_option("--run", args.run, "Run folder (dumps or an HDF5 file, scene.env)")->required();
  cmd->add_option("--step", args.step, "Snapshot step (default: the last)");
  cmd->add_option("--out", args.out, "Plot (.png or .svg)")->required();
  cmd->add_option("--gnuplot", args.gnuplot, "gnuplot executable")->capture_default_str();
  return cmd;
}

int run_snapshot(const SnapshotPlotArgs &args)
{
  const auto job =
      checked_job(args.gnuplot, args.out, 1400, 700, "sbtool snapshot --run " + args.run);
  const auto info = splitbottom::read_run_info(args.run);
  const splitbottom::RunSnapshots snapshots(args.run);
  const auto steps = snapshots.particle_steps();
  if (steps.empty()) throw std::runtime_error(fmt::format("{}: no particle snapshot", args.run));
  const std::int64_t step = args.step.value_or(steps.back());
  const auto f = snapshots.particles(step); // throws for a step that is not there
  const auto mobile = mobile_grains(f);
  const double a = mobile.mean_radius_m, z_top = mobile.top_m;
  // the top layer: the mobile grains within two mean diameters of the highest; the front slab:
  // |y| < 2 <a> (all grains, glued ones included, as the paper's picture)
  WorkDir dir("");
  const fs::path top = dir.path() / "top.dat", front = dir.path() / "front.dat";
  std::size_t n_top = 0, n_front = 0;
  {
    auto t = open_file(top), s = open_file(front);
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double x = f.x_m[i], y = f.y_m[i], r = std::hypot(x, y);
      const double omega = r > 0.0 ? (x * f.vy_m_per_s[i] - y * f.vx_m_per_s[i]) /
                                         (r * r * info.rotation_rate_rad_per_s)
                                   : 0.0;
      const auto line = [&](double u, double v) {
        return fmt::format("{} {} {} {}\n", 1e3 * u, 1e3 * v, 1e3 * f.radius_m[i], omega);
      };
      if (f.type[i] == 1 && f.z_m[i] > z_top - 4.0 * a) {
        t << line(x, y);
        ++n_top;
      }
      if (std::abs(y) < 2.0 * a) {
        s << line(x, f.z_m[i]);
        ++n_front;
      }
    }
  }
  const std::string body = fmt::format(
      R"(set multiplot layout 1,2
set size ratio -1
set palette defined (0 '#2c7bb6', 0.5 '#ffffbf', 1 '#d7191c')
set cbrange [-0.1:1.1]
set cblabel '{{/Symbol w}}/{{/Symbol W}}'
set style fill solid noborder
set title 'top layer from above, step {0} ({1:.2f} rad)'
set xlabel 'x [mm]'
set ylabel 'y [mm]'
plot {2} using 1:2:3:4 with circles lc palette notitle
set title 'front: |y| < 2<a>'
set ylabel 'z [mm]'
plot {3} using 1:2:3:4 with circles lc palette notitle
unset multiplot
)",
      step, static_cast<double>(step) * info.rotation_rate_rad_per_s * info.timestep_s,
      gp_quote(top.string()), gp_quote(front.string()));
  run_gnuplot(job, dir, body);
  fmt::print("step {}: {} grains in the top layer, {} in the front slab -> {}\n", step, n_top,
             n_front, fs::absolute(args.out).string());
  return exit_ok;
}

const CommandRegistrar registrar{"snapshot", add_snapshot_command, run_snapshot};

} // namespace

} // namespace sbtool
