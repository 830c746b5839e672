#include "command_registry.hpp"
#include "snapshot_args.hpp"

#include "splitbottom/band/band_analysis.hpp"
#include "splitbottom/contacts/contact_region.hpp"
#include "splitbottom/contacts/force_statistics.hpp"
#include "splitbottom/contacts/strain_rate_directions.hpp"
#include "splitbottom/io/profile_io.hpp"
#include "splitbottom/reports/force_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sbtool {
namespace {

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

splitbottom::BandGeometry band_of(const ForcesArgs &args)
{
  if (!args.fit_json.empty()) {
    if (!args.profile.empty() || args.H_m || args.Rs_m)
      throw std::runtime_error("--fit takes the band from the fit JSON: give it or --profile "
                               "--H --Rs, not both");
    return splitbottom::read_band_geometry_json(args.fit_json);
  }
  if (args.profile.empty() || !args.H_m || !args.Rs_m)
    throw std::runtime_error("the band comes from --fit FIT.json (`sbtool fit --json`) or from "
                             "--profile CSV --H M --Rs M");
  splitbottom::BandAnalysisOptions options;
  options.H_m = *args.H_m;
  options.Rs_m = *args.Rs_m;
  const auto analysis =
      splitbottom::analyse_band(splitbottom::read_profile_csv(args.profile), options);
  if (!analysis.ok())
    throw std::runtime_error(fmt::format("{}: the band fit failed (Unger: {}; Ries: {})",
                                         args.profile, analysis.unger.reason,
                                         analysis.ries.reason));
  return splitbottom::band_geometry(analysis);
}

CLI::App *add_forces_command(CLI::App &app, ForcesArgs &args)
{
  auto *cmd = app.add_subcommand(
      "forces", "Normal-force statistics per height layer, inside or outside the shear band");
  add_snapshot_options(*cmd, args.snapshots);
  cmd->add_option("--fit", args.fit_json, "The band: JSON written by `sbtool fit --json`");
  cmd->add_option("--profile", args.profile,
                  "Or fit the band to this profile CSV (with --H, --Rs)");
  cmd->add_option("--H", args.H_m, "Filling height [m], with --profile")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--Rs", args.Rs_m, "Split radius [m], with --profile")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--select", args.select, "Contacts inside or outside the band, or all")
      ->capture_default_str()
      ->check(CLI::IsMember({"inside", "outside", "all"}));
  cmd->add_option("--bin-width", args.bin_width, "PDF bin width in f/<f>")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--tail-min", args.tail_min, "Tail fit above this f/<f>")->capture_default_str();
  cmd->add_option("--threshold", args.threshold,
                  "A contact belongs to an eigen-direction when |n_c . n_dir| >= this")
      ->capture_default_str()
      ->check(CLI::Range(0.7072, 1.0));
  cmd->add_option("--directions-from", args.directions_from,
                  "Eigen-directions from the gradient of this measured profile CSV (`fields` or "
                  "`coarse`) instead of the fitted band's laws")
      ->check(CLI::ExistingFile);
  cmd->add_option("--csv", args.csv_out, "Write one line per layer as CSV");
  cmd->add_option("--json", args.json_out, "Write everything, PDFs included, as JSON");
  return cmd;
}

int run_forces(const ForcesArgs &args)
{
  const auto band = band_of(args);
  const auto run = load_run(args.snapshots);
  splitbottom::ForceStatisticsOptions options;
  options.law = run.law;
  options.pdf.bin_width = args.bin_width;
  options.tail.x_min = args.tail_min;
  options.direction_threshold = args.threshold;
  const auto side = args.select == "inside"    ? splitbottom::BandSide::inside
                    : args.select == "outside" ? splitbottom::BandSide::outside
                                               : splitbottom::BandSide::all;
  const auto gradient = args.directions_from.empty()
                            ? splitbottom::band_omega_gradient(band)
                            : splitbottom::measured_omega_gradient(
                                  splitbottom::read_profile_csv(args.directions_from));

  std::vector<splitbottom::ForceStatistics> regions;
  const auto n = args.snapshots.layers;
  for (std::size_t i = 0; i < n; ++i) {
    splitbottom::ContactRegion region;
    // layers of the flow, from its base z0 to the surface
    const double z0 = band.base_height_m, depth = band.H_m - band.base_height_m;
    region.z_min_m = z0 + depth * static_cast<double>(i) / static_cast<double>(n);
    region.z_max_m = z0 + depth * static_cast<double>(i + 1) / static_cast<double>(n);
    region.r_min_m = run.info.cell.inner_radius_m;
    region.r_max_m = run.info.cell.outer_radius_m;
    region.sectors = run.info.cell.sectors;
    region.side = side;
    region.band = band;
    regions.push_back(splitbottom::force_statistics(run.set, region, options, &gradient));
  }

  fmt::print("run: {} ({}), kc = {} N/m; band H = {} m, z0 = {} m, Rs = {} m, beta = {:.4g}, "
             "Wtop = {:.4g} m, gamma = {:.4g}; contacts {} the band; eigen-directions from {}\n",
             args.snapshots.run, run.steps, run.law.kc_N_per_m, band.H_m, band.base_height_m,
             band.Rs_m, band.beta, band.Wtop_m, band.gamma, args.select,
             args.directions_from.empty() ? std::string("the fitted laws")
                                          : "the gradient of " + args.directions_from);
  fmt::print("{}", splitbottom::force_statistics_summary(regions));
  if (!args.csv_out.empty()) {
    auto out = open_output_file(args.csv_out);
    splitbottom::write_force_statistics_csv(out, regions);
  }
  if (!args.json_out.empty())
    open_output_file(args.json_out) << splitbottom::force_statistics_json(regions) << '\n';
  const bool any =
      std::any_of(regions.begin(), regions.end(), [](const auto &r) { return r.ok(); });
  if (!any) {
    fmt::print(stderr, "sbtool forces: no layer has force statistics\n");
    return exit_fit_failed;
  }
  return exit_ok;
}

const CommandRegistrar registrar{"forces", add_forces_command, run_forces};

} // namespace

} // namespace sbtool
