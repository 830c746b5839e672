#include "command_registry.hpp"
#include "progress.hpp"
#include "snapshot_args.hpp"

#include "splitbottom/contacts/bond_number.hpp"
#include "splitbottom/io/run_snapshots.hpp"
#include "splitbottom/reports/force_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sbtool {

void add_snapshot_options(CLI::App &cmd, SnapshotArgs &args)
{
  cmd.add_option("--run", args.run, "Run folder (its dumps, scene.env and SHEAR line)")->required();
  auto *step = cmd.add_option("--step", args.step,
                              "Snapshot step (default: the last with particle and contact dumps)");
  auto *all = cmd.add_flag("--all", args.all, "Pool every snapshot that has both dumps");
  all->excludes(step);
  cmd.add_option("--skip-angle", args.skip_angle_rad,
                 "With --all: leave out the snapshots before this rotation angle [rad]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber)
      ->needs(all);
  cmd.add_option("--layers", args.layers, "Height layers (pressure levels) from 0 to H")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd.add_option("--k1", args.k1_N_per_m,
                 "Loading stiffness k1 [N/m] (default: the run's parameters.txt)");
  cmd.add_option("--kp", args.kp_N_per_m,
                 "Limit unloading stiffness kp [N/m] (default: the run's parameters.txt)");
  cmd.add_option("--phi-f", args.phi_f,
                 "Plastic limit fraction phi_f [-] (default: the run's parameters.txt)");
  cmd.add_option("--kc", args.kc_N_per_m, "Adhesion stiffness kc [N/m] (default: the run's)");
}

std::ofstream open_output_file(const std::string &path)
{
  std::ofstream out(path);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", path));
  return out;
}

std::vector<std::int64_t> steps_with_both_dumps(const splitbottom::RunSnapshots &snapshots)
{
  const auto particle_steps = snapshots.particle_steps();
  std::vector<std::int64_t> steps;
  for (const auto s : snapshots.contact_steps())
    if (std::binary_search(particle_steps.begin(), particle_steps.end(), s)) steps.push_back(s);
  return steps;
}

std::vector<std::int64_t> steps_from_angle(const splitbottom::RunInfo &info,
                                           std::vector<std::int64_t> steps, double skip_angle_rad)
{
  const double rad_per_step = info.rotation_rate_rad_per_s * info.timestep_s;
  steps.erase(std::remove_if(steps.begin(), steps.end(),
                             [&](std::int64_t s) {
                               return (static_cast<double>(s) + 0.5) * rad_per_step <
                                      skip_angle_rad;
                             }),
              steps.end());
  return steps;
}

splitbottom::LudingParameters law_of_run(const splitbottom::RunInfo &info, const SnapshotArgs &args)
{
  splitbottom::LudingParameters law;
  if (info.parameters) {
    law = info.parameters->law;
  } else if (!(args.k1_N_per_m && args.kp_N_per_m && args.phi_f)) {
    throw std::runtime_error(fmt::format("{}: no parameters.txt, the run's contact law (a run "
                                         "made before the deck wrote it): give --k1, --kp and "
                                         "--phi-f",
                                         info.folder));
  }
  law.kc_N_per_m = info.kc_N_per_m;
  // a flag given overrides the run's value, and says so when it differs
  auto apply = [&](const char *name, const std::optional<double> &given, double &value) {
    if (!given) return;
    if (*given != value && (info.parameters || name == std::string_view("kc")))
      fmt::print("override: {} = {} instead of the run's {}\n", name, *given, value);
    value = *given;
  };
  apply("k1", args.k1_N_per_m, law.k1_N_per_m);
  apply("kp", args.kp_N_per_m, law.kp_N_per_m);
  apply("phi_f", args.phi_f, law.phi_f);
  apply("kc", args.kc_N_per_m, law.kc_N_per_m);
  splitbottom::validate(law); // std::invalid_argument: exit 2
  return law;
}

LoadedRun load_run(const SnapshotArgs &args)
{
  LoadedRun run;
  run.info = splitbottom::read_run_info(args.run);
  run.law = law_of_run(run.info, args);
  const splitbottom::RunSnapshots snapshots(args.run);
  auto steps = steps_with_both_dumps(snapshots);
  if (steps.empty())
    throw std::runtime_error(
        fmt::format("{}: no step with both a particle and a contact dump", args.run));
  if (args.step) {
    if (!std::binary_search(steps.begin(), steps.end(), *args.step))
      throw std::runtime_error(
          fmt::format("{}: no particle and contact dumps at step {}", args.run, *args.step));
    steps = {*args.step};
  } else if (!args.all) {
    steps = {steps.back()};
  } else if (args.skip_angle_rad > 0.0) {
    steps = steps_from_angle(run.info, std::move(steps), args.skip_angle_rad);
    if (steps.empty())
      throw std::runtime_error(fmt::format("{}: no snapshot after {} rad of rotation (the run "
                                           "turned {} rad)",
                                           args.run, args.skip_angle_rad, run.info.angle_rad));
  }
  Progress progress("reading snapshots", steps.size());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    run.snapshots.push_back(
        splitbottom::make_contact_set(snapshots.contacts(steps[k]), snapshots.particles(steps[k])));
    splitbottom::append(run.set, run.snapshots.back());
    progress.done(k, fmt::format("step {}", steps[k]));
  }
  run.steps = steps.size() == 1
                  ? fmt::format("step {}", steps[0])
                  : fmt::format("{} steps {}-{}", steps.size(), steps.front(), steps.back());
  return run;
}

namespace {

struct BondArgs {
  SnapshotArgs snapshots;
  double layer_diameters = 2.0;
  std::optional<double> H_m; // top of the layers; default the run's nominal filling height
  std::optional<double> p_max_Pa;
  std::string json_out;
};

CLI::App *add_bond_command(CLI::App &app, BondArgs &args)
{
  auto *cmd = app.add_subcommand(
      "bond", "Global and local granular Bond numbers of a run's contact snapshot(s)");
  add_snapshot_options(*cmd, args.snapshots);
  cmd->add_option("--layer", args.layer_diameters,
                  "Bottom layer for the global <f>, in mean diameters")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--H", args.H_m, "Top of the local layers [m] (default: nominal filling height)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--p-max", args.p_max_Pa,
                  "p_max of Appendix A [Pa] (default: k1 delta^p_max / A, A = 4 pi <a^2>/(phi C "
                  "g2) per layer)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--json", args.json_out, "Write the Bond numbers as JSON");
  return cmd;
}

int run_bond(const BondArgs &args)
{
  const auto run = load_run(args.snapshots);
  splitbottom::GlobalBondOptions global_options;
  global_options.law = run.law;
  global_options.layer_diameters = args.layer_diameters;
  const auto global = splitbottom::global_bond_number(run.snapshots, global_options);

  splitbottom::LocalBondOptions local_options;
  local_options.law = run.law;
  local_options.p_max_Pa = args.p_max_Pa;
  const double H = args.H_m.value_or(run.info.cell.nominal_filling_height_m);
  std::vector<splitbottom::LocalBondNumber> local;
  const auto n = args.snapshots.layers;
  for (std::size_t i = 0; i < n; ++i) {
    splitbottom::ContactRegion region;
    region.z_min_m = H * static_cast<double>(i) / static_cast<double>(n);
    region.z_max_m = H * static_cast<double>(i + 1) / static_cast<double>(n);
    region.r_min_m = run.info.cell.inner_radius_m;
    region.r_max_m = run.info.cell.outer_radius_m;
    region.sectors = run.info.cell.sectors;
    local.push_back(splitbottom::local_bond_number(run.set, region, local_options));
  }

  fmt::print("run: {} ({}), kc = {} N/m, k1 = {} N/m, kp = {} N/m, phi_f = {}\n",
             args.snapshots.run, run.steps, run.law.kc_N_per_m, run.law.k1_N_per_m,
             run.law.kp_N_per_m, run.law.phi_f);
  fmt::print("{}", splitbottom::bond_summary(global, local));
  if (!args.json_out.empty())
    open_output_file(args.json_out) << splitbottom::bond_json(global, local) << '\n';
  if (!global.ok()) {
    fmt::print(stderr, "sbtool bond: no global Bond number: {}\n", global.reason);
    return exit_fit_failed;
  }
  return exit_ok;
}

const CommandRegistrar registrar{"bond", add_bond_command, run_bond};

} // namespace

} // namespace sbtool
