// sbtool: shear-band analysis for split-bottom cell runs.

#include "commands.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <exception>

int main(int argc, char **argv)
{
  CLI::App app{
      "sbtool: shear-band analysis of split-bottom cell runs\n\n"
      "Exit codes: 0 success, 1 a fit or measure failed or H was not found (reported), 2 bad "
      "usage, "
      "unreadable or malformed input, or a missing external tool.",
      "sbtool"};
  app.require_subcommand(1);
  app.fallthrough(false);

  sbtool::ConvertArgs convert_args;
  sbtool::FieldsArgs fields_args;
  sbtool::FitArgs fit_args;
  sbtool::SynthArgs synth_args;
  sbtool::PlotArgs plot_args;
  sbtool::BondArgs bond_args;
  sbtool::ForcesArgs forces_args;
  sbtool::TableArgs table_args;
  sbtool::CoarseArgs coarse_args;
  sbtool::StressArgs stress_args;
  sbtool::ContactsArgs contacts_args;
  sbtool::SnapshotPlotArgs snapshot_args;
  sbtool::WindowsArgs windows_args;
  sbtool::WindowsPlotArgs windows_plot_args;
  sbtool::SteadyArgs steady_args;
  sbtool::CompareArgs compare_args;
  sbtool::AccuracyArgs accuracy_args;
  sbtool::FloorArgs floor_args;
  sbtool::StabilityArgs stability_args;
  sbtool::ThermoArgs thermo_args;
  sbtool::TimingArgs timing_args;
  sbtool::MediansArgs medians_args;
  auto *convert = sbtool::add_convert_command(app, convert_args);
  auto *fields = sbtool::add_fields_command(app, fields_args);
  auto *fit = sbtool::add_fit_command(app, fit_args);
  auto *synth = sbtool::add_synth_command(app, synth_args);
  auto *plot = sbtool::add_plot_command(app, plot_args);
  auto *bond = sbtool::add_bond_command(app, bond_args);
  auto *forces = sbtool::add_forces_command(app, forces_args);
  auto *table = sbtool::add_table_command(app, table_args);
  auto *coarse = sbtool::add_coarse_command(app, coarse_args);
  auto *stress = sbtool::add_stress_command(app, stress_args);
  auto *contacts = sbtool::add_contacts_command(app, contacts_args);
  auto *snapshot = sbtool::add_snapshot_command(app, snapshot_args);
  auto *windows = sbtool::add_windows_command(app, windows_args);
  auto *windows_plot = sbtool::add_windows_plot_command(app, windows_plot_args);
  auto *steady = sbtool::add_steady_command(app, steady_args);
  auto *compare = sbtool::add_compare_command(app, compare_args);
  auto *accuracy = sbtool::add_accuracy_command(app, accuracy_args);
  auto *floor = sbtool::add_floor_command(app, floor_args);
  auto *stability = sbtool::add_stability_command(app, stability_args);
  auto *thermo = sbtool::add_thermo_command(app, thermo_args);
  auto *timing = sbtool::add_timing_command(app, timing_args);
  auto *medians = sbtool::add_medians_command(app, medians_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    // --help and friends exit 0; every real parse error is "bad usage".
    const int code = app.exit(e);
    return code == 0 ? sbtool::exit_ok : sbtool::exit_usage;
  }

  try {
    if (*convert) return sbtool::run_convert(convert_args);
    if (*fields) return sbtool::run_fields(fields_args);
    if (*fit) return sbtool::run_fit(fit_args);
    if (*synth) return sbtool::run_synth(synth_args);
    if (*plot) return sbtool::run_plot(plot_args);
    if (*bond) return sbtool::run_bond(bond_args);
    if (*forces) return sbtool::run_forces(forces_args);
    if (*table) return sbtool::run_table(table_args);
    if (*coarse) return sbtool::run_coarse(coarse_args);
    if (*stress) return sbtool::run_stress(stress_args);
    if (*contacts) return sbtool::run_contacts(contacts_args);
    if (*snapshot) return sbtool::run_snapshot(snapshot_args);
    if (*windows) return sbtool::run_windows(windows_args);
    if (*windows_plot) return sbtool::run_windows_plot(windows_plot_args);
    if (*steady) return sbtool::run_steady(steady_args);
    if (*compare) return sbtool::run_compare(compare_args);
    if (*accuracy) return sbtool::run_accuracy(accuracy_args);
    if (*floor) return sbtool::run_floor(floor_args);
    if (*stability) return sbtool::run_stability(stability_args);
    if (*thermo) return sbtool::run_thermo(thermo_args);
    if (*timing) return sbtool::run_timing(timing_args);
    if (*medians) return sbtool::run_medians(medians_args);
  } catch (const std::exception &e) {
    fmt::print(stderr, "sbtool: error: {}\n", e.what());
    return sbtool::exit_usage;
  }
  return sbtool::exit_usage;
}
