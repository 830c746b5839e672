// `sbtool windows`: a run's approach to its steady state, window by window of rotation angle.

#include "command_registry.hpp"
#include "snapshot_args.hpp"
#include "window_series.hpp"

#include "splitbottom/band/band_analysis.hpp"
#include "splitbottom/core/contact_law.hpp"
#include "splitbottom/fields/axisymmetric_fields.hpp"
#include "splitbottom/fields/base_height.hpp"
#include "splitbottom/io/chunk_io.hpp"
#include "splitbottom/io/contact_sample.hpp"
#include "splitbottom/io/run_info.hpp"
#include "splitbottom/io/run_snapshots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

namespace sbtool {
namespace {

struct WindowsArgs {
  std::string run;
  double every_rad = 0.1;
  double zmin_over_H = 0.1;
  double zmax_over_H = 0.9;
  std::string csv_out;
};

// Blocks and snapshots within 1 % of a window edge count as on it (the deck rounds blocks).
constexpr double kSlack = 0.01;

// The mean of delta / delta^p_max(a12) over the touching contacts (make_contact_set has left
// out the pairs of two glued grains).
std::optional<double> mean_overlap_over_limit(const splitbottom::ContactSet &set,
                                              const splitbottom::LudingParameters &law)
{
  if (set.contacts.empty()) return std::nullopt;
  double sum = 0.0;
  for (const auto &c : set.contacts)
    sum += c.overlap_m / splitbottom::plastic_limit_overlap_m(
                             law, splitbottom::reduced_radius_m(c.radius1_m, c.radius2_m));
  return sum / static_cast<double>(set.contacts.size());
}

CLI::App *add_windows_command(CLI::App &app, WindowsArgs &args)
{
  auto *cmd = app.add_subcommand(
      "windows", "A run's approach to its steady state: per window of rotation, the band at the "
                 "top (Rc, W), the laws (beta, gamma) and the mean overlap over delta^p_max");
  cmd->add_option("--run", args.run, "Run folder (omega_rz.txt, snapshots, parameters.txt)")
      ->required();
  cmd->add_option("--every", args.every_rad, "Window length [rad]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--zmin", args.zmin_over_H, "Lowest z/H fitted")->capture_default_str();
  cmd->add_option("--zmax", args.zmax_over_H, "Highest z/H fitted")->capture_default_str();
  cmd->add_option("--csv", args.csv_out, "Write the windows as CSV");
  return cmd;
}

int run_windows(const WindowsArgs &args)
{
  const auto info = splitbottom::read_run_info(args.run);
  if (!info.parameters)
    throw std::runtime_error(fmt::format("{}: no parameters.txt: the run's contact law is needed "
                                         "for delta^p_max",
                                         args.run));
  const auto &law = info.parameters->law;
  const auto file = splitbottom::read_chunk_file(std::filesystem::path(args.run) / "omega_rz.txt");
  const splitbottom::RunSnapshots snapshots(args.run);
  const auto base = splitbottom::measure_run_base_height(snapshots);
  const auto steps = steps_with_both_dumps(snapshots);
  const double rot = info.rotation_rate_rad_per_s, dt = info.timestep_s;

  // an unfinished run (its partial folder) has windows as far as its last profile block
  double angle_rad = info.angle_rad;
  if (!file.blocks.empty())
    angle_rad = std::min(angle_rad, static_cast<double>(file.blocks.back().timestep) * rot * dt);
  WindowSeries series{args.run, {}};
  auto &windows = series.rows;
  const auto n = static_cast<std::size_t>(std::floor(angle_rad / args.every_rad + kSlack));
  for (std::size_t k = 0; k < n; ++k) {
    WindowRow w;
    w.from_rad = static_cast<double>(k) * args.every_rad;
    w.to_rad = w.from_rad + args.every_rad;
    try {
      splitbottom::FieldOptions o;
      o.rotation_rate_rad_per_s = rot;
      o.timestep_s = dt;
      o.skip_time_s = (1.0 - kSlack) * w.from_rad / rot;
      o.until_time_s = (1.0 + kSlack) * w.to_rad / rot;
      const auto fields = splitbottom::average_fields(file, o);
      if (!fields.filling_height.ok()) throw std::runtime_error("no filling height");
      w.H_m = fields.filling_height.H_m;
      splitbottom::BandAnalysisOptions band;
      band.H_m = w.H_m;
      band.Rs_m = info.cell.split_radius_m;
      band.base_height_m = base ? base->height_m : 0.0;
      band.zmin_over_H = args.zmin_over_H;
      band.zmax_over_H = args.zmax_over_H;
      const auto a = splitbottom::analyse_band(splitbottom::to_profile(fields), band);
      for (const auto &row : a.rows)
        if (row.erf.ok()) {
          w.Rc_top_m = row.erf.value("Rc");
          w.W_top_m = row.erf.value("W");
        }
      if (a.unger.ok()) w.beta = a.unger.value("beta");
      if (a.ries.ok()) w.gamma = a.ries.value("gamma");
    } catch (const std::exception &e) {
      w.status = e.what();
    }
    // the snapshots at the window's end, (from, to]
    double sum = 0.0;
    for (const auto s : steps) {
      const double angle = static_cast<double>(s) * rot * dt;
      if (angle <= w.from_rad + kSlack * args.every_rad ||
          angle > w.to_rad + kSlack * args.every_rad)
        continue;
      const auto set = splitbottom::make_contact_set(snapshots.contacts(s), snapshots.particles(s));
      if (const auto m = mean_overlap_over_limit(set, law)) {
        sum += *m;
        ++w.snapshots;
      }
    }
    if (w.snapshots > 0) w.overlap_over_limit = sum / static_cast<double>(w.snapshots);
    windows.push_back(w);
  }

  auto value = [](const std::optional<double> &v, double scale = 1.0) {
    return v ? fmt::format("{:.5g}", scale * *v) : std::string("-");
  };
  fmt::print("run {} ({}), kc = {} N/m; base z0 = {} m; windows of {} rad\n", args.run,
             info.parameters->label(), info.kc_N_per_m, base ? base->height_m : 0.0,
             args.every_rad);
  fmt::print("{:>7} {:>7} {:>11} {:>10} {:>7} {:>7} {:>9} {:>9}  status\n", "from", "to",
             "Rc_top[mm]", "W_top[mm]", "beta", "gamma", "<d>/d*", "snapshots");
  for (const auto &w : windows)
    fmt::print("{:>7.3f} {:>7.3f} {:>11} {:>10} {:>7} {:>7} {:>9} {:>9}  {}\n", w.from_rad,
               w.to_rad, value(w.Rc_top_m, 1e3), value(w.W_top_m, 1e3), value(w.beta),
               value(w.gamma), value(w.overlap_over_limit), w.snapshots, w.status);
  // where each quantity settles, so that the averaging window is chosen by the run
  splitbottom::SteadyStateOptions steady; // as `sbtool steady`, from the second window
  steady.from_rad = args.every_rad;
  steady.relative_tolerance = kSteadyRelativeTolerance;
  fmt::print("\n{}", steady_state_markdown(series, steady));
  if (!args.csv_out.empty()) {
    auto out = open_output_file(args.csv_out);
    write_windows_csv(out, series);
  }
  return windows.empty() ? exit_fit_failed : exit_ok;
}

const CommandRegistrar registrar{"windows", add_windows_command, run_windows};

} // namespace

} // namespace sbtool
