#pragma once

// The sbtool subcommands. Each registers its options on the app and runs after parsing; run_*
// returns the process exit code and lets std::exception escape for main to report.

#include "splitbottom/speed_accuracy.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sbtool {

// Documented in `sbtool --help`.
enum ExitCode : int {
  exit_ok = 0,
  exit_fit_failed = 1, // the input was read but a fit failed; the failure is reported
  exit_usage = 2,      // bad options, unreadable or malformed input, missing external tool
};

struct FitArgs {
  std::string profile;
  std::string H;           // a height in m, or "auto": take it from fields_json
  std::string fields_json; // written by `sbtool fields --json`
  std::string Rs;          // a radius in m, or "auto": the cell's, from fields_json
  // the base z0 of the flow: "auto" (fields_json's glued bottom layer), "floor" (0) or a height in
  // m; "" : auto with fields_json, floor without
  std::string base;
  double zmin_over_H = 0.1;
  double zmax_over_H = 1.0;
  bool absolute_sigma = false;
  std::size_t bootstrap = 0; // resamples; 0: none
  std::size_t block = 3;
  std::string csv_out;
  std::string json_out;
};
CLI::App *add_fit_command(CLI::App &app, FitArgs &args);
int run_fit(const FitArgs &args);

struct FieldsArgs {
  std::string chunks;
  std::string run;            // a run folder: omega_rz.txt, rot and dt from it instead
  double rot_rad_per_s = 0.0; // 0: not given
  double timestep_s = 0.0;    // 0: not given
  std::size_t skip_blocks = 0;
  double skip_time_s = 0.0;
  double skip_angle_rad = -1.0; // < 0: not given (with --run: 0.1 unless another skip is given)
  double until_angle_rad = 0.0; // > 0: the window ends there (the approach to the steady state)
  bool skip_blocks_given = false;
  bool skip_time_given = false;
  std::size_t min_blocks = 3;
  double min_sigma = 1e-6;
  std::string r_column = "Coord1";
  std::string z_column = "Coord2";
  bool allow_incomplete = false;
  std::string out;
  std::string json_out;
};
CLI::App *add_fields_command(CLI::App &app, FieldsArgs &args);
int run_fields(const FieldsArgs &args);

struct ConvertArgs {
  std::string run;
  std::string out;
  int deflate_level = 4;
  bool quiet = false;
};
CLI::App *add_convert_command(CLI::App &app, ConvertArgs &args);
int run_convert(const ConvertArgs &args);

struct SynthArgs {
  std::string out;
  double A1 = 0.5, A2 = 0.5;
  double beta = 2.52;
  double Wtop_m = 0.0117, gamma = 0.507;
  double H_m = 0.0365, Rs_m = 0.085;
  double r_min_m = 0.02, r_max_m = 0.105;
  int n_r = 44, n_z = 18;
  double noise = 0.01;
  std::uint64_t seed = 1;
};
CLI::App *add_synth_command(CLI::App &app, SynthArgs &args);
int run_synth(const SynthArgs &args);

struct PlotArgs {
  std::string profile;
  std::string out;
  std::string what = "bands";
  double H_m = 0.0;
  double Rs_m = 0.0;
  double base_height_m = 0.0; // z0, as `fit --base`
  double zmin_over_H = 0.1;
  double zmax_over_H = 1.0;
  std::string fit_json; // H, Rs, base and z/H range from `sbtool fit --json` instead
  std::string gnuplot = "gnuplot";
  std::string keep_dir;
};
CLI::App *add_plot_command(CLI::App &app, PlotArgs &args);
int run_plot(const PlotArgs &args);

// Options shared by `bond` and `forces`: the run folder, which snapshots, the contact law.
struct SnapshotArgs {
  std::string run;
  std::optional<std::int64_t> step; // default: the last step with both dumps
  bool all = false;                 // pool every step with both dumps
  double skip_angle_rad = 0.0;      // with all: leave out the steps before this rotation angle
  // the contact law comes from the run's parameters.txt; these override it (and say so)
  std::optional<double> k1_N_per_m, kp_N_per_m, phi_f, kc_N_per_m;
  std::size_t layers = 5;
};

struct BondArgs {
  SnapshotArgs snapshots;
  double layer_diameters = 2.0;
  std::optional<double> H_m; // top of the layers; default the run's nominal filling height
  std::optional<double> p_max_Pa;
  std::string json_out;
};
CLI::App *add_bond_command(CLI::App &app, BondArgs &args);
int run_bond(const BondArgs &args);

struct ForcesArgs {
  SnapshotArgs snapshots;
  std::string fit_json;
  std::string profile;
  std::optional<double> H_m, Rs_m; // with --profile
  std::string select = "inside";
  double bin_width = 0.1;
  double tail_min = 1.0;
  double threshold = 0.9;
  std::string directions_from; // a profile CSV: the measured omega gradient, not the fitted laws
  std::string csv_out;
  std::string json_out;
};
CLI::App *add_forces_command(CLI::App &app, ForcesArgs &args);
int run_forces(const ForcesArgs &args);

// The (r, z) cells and kernel of `coarse` and `stress` (cell_grid.hpp).
struct CellGridArgs {
  double width_radii = 1.0;  // Gaussian width in mean radii; 0: plain bins
  double bin_radii = 1.0;    // cell size in mean radii (the deck's bins are one a0)
  double fine_widths = 0.25; // fine-grid cell in widths; 0: the kernel evaluated per grain
};

struct CoarseArgs {
  std::string run;
  CellGridArgs grid;
  double skip_angle_rad = 0.1;
  std::string out;
};
CLI::App *add_coarse_command(CLI::App &app, CoarseArgs &args);
int run_coarse(const CoarseArgs &args);

struct ContactsArgs {
  SnapshotArgs snapshots;
  std::string what = "chains";
  double z_min_m = 0.0, z_max_m = 0.0; // chains: the slab
  double threshold_N = 0.002;          // chains: repulsive forces above this in red
  std::string fit_json;                // overlap: the band
  double slab_m = 0.002;               // overlap: height of each slab
  std::string out;
  std::string gnuplot = "gnuplot";
};
CLI::App *add_contacts_command(CLI::App &app, ContactsArgs &args);
int run_contacts(const ContactsArgs &args);

struct SnapshotPlotArgs {
  std::string run;
  std::optional<std::int64_t> step; // default: the last
  std::string out;
  std::string gnuplot = "gnuplot";
};
CLI::App *add_snapshot_command(CLI::App &app, SnapshotPlotArgs &args);
int run_snapshot(const SnapshotPlotArgs &args);

struct StressArgs {
  std::string run;
  CellGridArgs grid;
  double skip_angle_rad = 0.1;
  std::size_t branch_points = 4;
  double gravity_m_per_s2 = 9.81;
  std::string out, json_out, plot_out;
  std::string gnuplot = "gnuplot";
};
CLI::App *add_stress_command(CLI::App &app, StressArgs &args);
int run_stress(const StressArgs &args);

struct TableArgs {
  std::vector<std::string> folders;
  std::string markdown_out, csv_out, plot_out, force_plot_out;
  std::string paper_csv, side_by_side_out; // the paper's Table I, and ours next to it
  std::string gnuplot = "gnuplot";
};
CLI::App *add_table_command(CLI::App &app, TableArgs &args);
int run_table(const TableArgs &args);

struct WindowsArgs {
  std::string run;
  double every_rad = 0.1;
  double zmin_over_H = 0.1;
  double zmax_over_H = 0.9;
  std::string csv_out;
};
// The header line of `windows --csv`, which `windows-plot` reads back.
inline constexpr const char *kWindowsCsvHeader =
    "from_rad,to_rad,H_m,Rc_top_m,W_top_m,beta,gamma,overlap_over_plastic_limit,snapshots,status";
CLI::App *add_windows_command(CLI::App &app, WindowsArgs &args);
int run_windows(const WindowsArgs &args);

struct WindowsPlotArgs {
  std::vector<std::string> inputs; // [LABEL=]windows.csv
  std::string out;
  std::string gnuplot = "gnuplot";
  std::string keep_dir;
};
CLI::App *add_windows_plot_command(CLI::App &app, WindowsPlotArgs &args);
int run_windows_plot(const WindowsPlotArgs &args);

struct SteadyArgs {
  std::vector<std::string> inputs; // [LABEL=]windows.csv
  double from_rad = 0.1;
  double resolve_sigma = 2.0;
  double relative_tolerance = 0.01;
  std::string markdown_out;
};
CLI::App *add_steady_command(CLI::App &app, SteadyArgs &args);
int run_steady(const SteadyArgs &args);

struct CompareArgs {
  std::vector<std::string> references, variants;
  std::vector<std::string> paired; // VARIANT=REFERENCE, folder names
  std::vector<std::string> nulls;  // paired stems that should change nothing
  std::vector<double> kcs;         // the kc compared [N/m]; empty: the first reference's
  std::string markdown_out, csv_out;
  std::string paper_csv, side_by_side_out; // Table I over the references, the paper's next to it
  std::string effects_plot_out, gnuplot = "gnuplot";
};
CLI::App *add_compare_command(CLI::App &app, CompareArgs &args);
int run_compare(const CompareArgs &args);

struct AccuracyArgs {
  std::string reference;
  std::vector<std::string> variants;
  double transient_rad = 0.1;
  splitbottom::AccuracyTolerance tolerance;
  std::string csv_out, plot_out, title = "cost against accuracy";
  std::string gnuplot = "gnuplot";
};
CLI::App *add_accuracy_command(CLI::App &app, AccuracyArgs &args);
int run_accuracy(const AccuracyArgs &args);

struct FloorArgs {
  std::vector<std::string> runs;
  double threshold_over_radius = 0.1;
  std::string out;
};
CLI::App *add_floor_command(CLI::App &app, FloorArgs &args);
int run_floor(const FloorArgs &args);

struct StabilityArgs {
  std::vector<std::string> screens;
  double blowup = 10.0;
  std::string out;
};
CLI::App *add_stability_command(CLI::App &app, StabilityArgs &args);

struct ThermoArgs {
  std::string log;
  std::vector<std::string> columns;
  bool max = false, neighbors = false;
};
CLI::App *add_thermo_command(CLI::App &app, ThermoArgs &args);
int run_thermo(const ThermoArgs &args);
int run_stability(const StabilityArgs &args);

struct TimingArgs {
  std::vector<std::string> logs; // LABEL=FILE
  std::string section, reference, out;
  std::size_t run = 0;   // 0: the last run of each log
  bool all_runs = false; // every run of each log added up (combined_runs)
  bool breakdown = false;
};
CLI::App *add_timing_command(CLI::App &app, TimingArgs &args);
int run_timing(const TimingArgs &args);

struct MediansArgs {
  std::vector<std::string> samples; // LABEL=VALUE
  std::string reference, out;
  std::string measure = "value";
};
CLI::App *add_medians_command(CLI::App &app, MediansArgs &args);
int run_medians(const MediansArgs &args);

} // namespace sbtool
