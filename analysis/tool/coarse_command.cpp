#include "cell_grid.hpp"
#include "command_registry.hpp"
#include "progress.hpp"
#include "snapshot_args.hpp"

#include "splitbottom/fields/coarse_graining.hpp"
#include "splitbottom/io/profile_io.hpp"
#include "splitbottom/io/run_info.hpp"
#include "splitbottom/io/run_snapshots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace sbtool {

void add_cell_grid_options(CLI::App &cmd, CellGridArgs &args)
{
  cmd.add_option("--width", args.width_radii,
                 "Gaussian width w, in mean grain radii (0: plain binning)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--bin", args.bin_radii, "Cell size in r and z, in mean grain radii")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd.add_option("--fine", args.fine_widths,
                 "Convolve on a fine grid of this cell size, in widths (at most 0.5); 0: "
                 "evaluate the kernel for each grain")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.5));
}

MobileGrains mobile_grains(const splitbottom::ParticleFrame &f)
{
  MobileGrains m;
  std::size_t n = 0;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.type[i] == 1) {
      m.mean_radius_m += f.radius_m[i];
      m.top_m = std::max(m.top_m, f.z_m[i]);
      ++n;
    }
  if (n == 0) throw std::runtime_error(fmt::format("{}: no mobile grains (type 1)", f.source));
  m.mean_radius_m /= static_cast<double>(n);
  return m;
}

splitbottom::CoarseGrainOptions cell_grid(const splitbottom::RunInfo &info,
                                          const std::vector<splitbottom::ParticleFrame> &frames,
                                          const CellGridArgs &args)
{
  const auto mobile = mobile_grains(frames.back());
  const double a = mobile.mean_radius_m, z_top = mobile.top_m;
  splitbottom::CoarseGrainOptions o;
  o.r_min_m = info.cell.inner_radius_m;
  o.r_max_m = info.cell.outer_radius_m;
  o.sectors = info.cell.sectors;
  o.z_min_m = 0.0;
  const double bin = args.bin_radii * a;
  o.n_r = static_cast<std::size_t>(std::max(1.0, std::round((o.r_max_m - o.r_min_m) / bin)));
  o.n_z = static_cast<std::size_t>(std::ceil((z_top + 2.0 * a) / bin));
  o.z_max_m = static_cast<double>(o.n_z) * bin;
  o.width_m = args.width_radii * a;
  o.fine_cell_m = args.fine_widths * o.width_m;
  return o;
}

std::vector<std::int64_t> steps_after(const splitbottom::RunInfo &info,
                                      const std::vector<std::int64_t> &steps, double skip_angle_rad,
                                      const std::string &run)
{
  const auto out = steps_from_angle(info, steps, skip_angle_rad);
  if (out.size() < 2)
    throw std::runtime_error(fmt::format("{}: {} snapshot(s) after {} rad; the errors need two or "
                                         "more",
                                         run, out.size(), skip_angle_rad));
  return out;
}

namespace {

struct CoarseArgs {
  std::string run;
  CellGridArgs grid;
  double skip_angle_rad = 0.1;
  std::string out;
};

CLI::App *add_coarse_command(CLI::App &app, CoarseArgs &args)
{
  auto *cmd = app.add_subcommand(
      "coarse", "Coarse-grain a run's particle snapshots (Gaussian kernel, or plain bins) into "
                "the profile CSV that `fit` reads: omega/Omega per (r, z) cell with its error "
                "from the scatter between snapshots");
  cmd->add_option("--run", args.run, "Run folder (particle dumps or an HDF5 file, scene.env)")
      ->required();
  add_cell_grid_options(*cmd, args.grid);
  cmd->add_option("--skip-angle", args.skip_angle_rad,
                  "Leave out the snapshots before this rotation angle [rad]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", args.out, "Profile CSV (r, z, omega, sigma)")->required();
  return cmd;
}

int run_coarse(const CoarseArgs &args)
{
  const auto info = splitbottom::read_run_info(args.run);
  const splitbottom::RunSnapshots snapshots(args.run);
  std::vector<splitbottom::ParticleFrame> frames;
  const auto steps = steps_after(info, snapshots.particle_steps(), args.skip_angle_rad, args.run);
  Progress progress("coarse: reading snapshots", steps.size());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    frames.push_back(snapshots.particles(steps[k]));
    progress.done(k, fmt::format("step {}", steps[k]));
  }
  const auto o = cell_grid(info, frames, args.grid);
  const double bin = o.cell_r_m();

  const auto t0 = std::chrono::steady_clock::now();
  const auto field = splitbottom::coarse_grain(frames, o);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto profile = splitbottom::to_profile(field, info.rotation_rate_rad_per_s);
  splitbottom::write_profile_csv(
      args.out, profile,
      fmt::format("sbtool coarse --run {} --width {} --bin {} --fine {} --skip-angle {}: {} "
                  "snapshots, w = {:.4g} m, cells {:.4g} m",
                  args.run, args.grid.width_radii, args.grid.bin_radii, args.grid.fine_widths,
                  args.skip_angle_rad, frames.size(), o.width_m, bin));
  fmt::print("{} snapshots, {} grain samples, w = {:.4g} m, {} x {} cells of {:.4g} m: {:.3g} "
             "grain samples/s; {} cells in the profile -> {}\n",
             field.snapshots, field.grain_samples, o.width_m, o.n_r, o.n_z, bin,
             static_cast<double>(field.grain_samples) / std::max(seconds, 1e-9), profile.size(),
             args.out);
  return profile.empty() ? exit_fit_failed : exit_ok;
}

const CommandRegistrar registrar{"coarse", add_coarse_command, run_coarse};

} // namespace

} // namespace sbtool
