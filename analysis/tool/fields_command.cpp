#include "command_registry.hpp"

#include "splitbottom/fields/axisymmetric_fields.hpp"
#include "splitbottom/fields/base_height.hpp"
#include "splitbottom/io/chunk_io.hpp"
#include "splitbottom/io/run_info.hpp"
#include "splitbottom/io/run_snapshots.hpp"
#include "splitbottom/reports/fields_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

namespace sbtool {
namespace {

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

// With --run and no other skip: the start-up transient of the shear.
constexpr double kDefaultSkipAngle_rad = 0.1;
// Block boundaries fall a few steps short of the nominal angles (the deck rounds each block to
// whole multiples of nevery steps), so a block that starts within 1% of the skip angle before it
// counts as starting at it.
constexpr double kSkipAngleSlack = 0.01;

CLI::App *add_fields_command(CLI::App &app, FieldsArgs &args)
{
  auto *cmd = app.add_subcommand(
      "fields", "Time-average a fix ave/chunk file (bin/cylinder) into the profile CSV that `fit` "
                "reads, and find the filling height H from the density profile");
  auto *chunks = cmd->add_option("--chunks", args.chunks,
                                 "fix ave/chunk output, e.g. omega_rz.txt (with --rot)");
  auto *run = cmd->add_option("--run", args.run,
                              "Run folder of the shear deck instead: its omega_rz.txt, and rot "
                              "and dt from its SHEAR line (screen.txt or log.lammps)")
                  ->check(CLI::ExistingDirectory)
                  ->excludes(chunks);
  cmd->add_option("--rot", args.rot_rad_per_s,
                  "Rotation rate of the outer part [rad/s] (needed with --chunks)")
      ->check(CLI::PositiveNumber)
      ->excludes(run);
  cmd->add_option("--timestep", args.timestep_s, "MD time step [s], to convert timesteps to times")
      ->check(CLI::PositiveNumber)
      ->excludes(run);
  auto *skip_time = cmd->add_option("--skip-time", args.skip_time_s,
                                    "Leave out blocks whose averaging starts before this time [s] "
                                    "(needs --timestep or --run)")
                        ->check(CLI::NonNegativeNumber);
  auto *skip_blocks =
      cmd->add_option("--skip-blocks", args.skip_blocks, "Leave out the first N blocks")
          ->excludes(skip_time);
  cmd->add_option("--skip-angle", args.skip_angle_rad,
                  "Leave out blocks whose averaging starts before the outer part has turned this "
                  "far [rad] (needs --timestep or --run; with --run the default is 0.1 unless "
                  "--skip-time or --skip-blocks is given)")
      ->check(CLI::NonNegativeNumber)
      ->excludes(skip_time)
      ->excludes(skip_blocks);
  cmd->add_option("--until-angle", args.until_angle_rad,
                  "Use only blocks that end by this rotation angle [rad]: with --skip-angle, a "
                  "window of the run, to follow its approach to the steady state")
      ->check(CLI::PositiveNumber);
  cmd->callback([&args, skip_time, skip_blocks]() {
    args.skip_time_given = skip_time->count() > 0;
    args.skip_blocks_given = skip_blocks->count() > 0;
  });
  cmd->add_option("--min-blocks", args.min_blocks,
                  "Leave out bins occupied in fewer of the blocks used")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{2}, std::size_t{1000000000}));
  cmd->add_option("--min-sigma", args.min_sigma, "Smallest sigma written to the profile [-]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--r-column", args.r_column, "Column holding the radial bin centre")
      ->capture_default_str();
  cmd->add_option("--z-column", args.z_column, "Column holding the axial bin centre")
      ->capture_default_str();
  cmd->add_flag("--allow-incomplete", args.allow_incomplete,
                "Drop an incomplete last block (a run cut short or still running) instead of "
                "failing");
  cmd->add_option("--out", args.out, "Profile CSV to write ('-' for standard output)")->required();
  cmd->add_option("--json", args.json_out,
                  "Write blocks, bins, H and the density profile as JSON (read by fit --H auto)");
  return cmd;
}

int run_fields(const FieldsArgs &args)
{
  // Where the chunk file, the rotation rate and the time step come from.
  std::string chunks = args.chunks;
  double rot = args.rot_rad_per_s, timestep = args.timestep_s;
  std::optional<splitbottom::ShearLine> shear;
  if (!args.run.empty()) {
    shear = splitbottom::read_shear_line(args.run);
    chunks = (std::filesystem::path(args.run) / "omega_rz.txt").string();
    rot = shear->rotation_rate_rad_per_s;
    timestep = shear->timestep_s;
  } else if (chunks.empty()) {
    throw std::runtime_error("give --chunks FILE --rot RATE, or --run DIR");
  } else if (rot <= 0.0) {
    throw std::runtime_error("--chunks needs --rot (the rotation rate, rad/s)");
  }
  double skip_angle = args.skip_angle_rad;
  if (skip_angle < 0.0 && !args.run.empty() && !args.skip_time_given && !args.skip_blocks_given)
    skip_angle = kDefaultSkipAngle_rad;
  if ((args.skip_time_given || skip_angle >= 0.0) && timestep <= 0.0)
    throw std::runtime_error(fmt::format("{} needs --timestep (or --run)",
                                         args.skip_time_given ? "--skip-time" : "--skip-angle"));

  splitbottom::ChunkReadOptions read;
  read.incomplete_last_block = args.allow_incomplete ? splitbottom::IncompleteLastBlock::drop
                                                     : splitbottom::IncompleteLastBlock::reject;
  const auto file = splitbottom::read_chunk_file(chunks, read);

  splitbottom::FieldOptions options;
  options.rotation_rate_rad_per_s = rot;
  options.timestep_s = timestep;
  options.skip_time_s =
      skip_angle >= 0.0 ? (1.0 - kSkipAngleSlack) * skip_angle / rot : args.skip_time_s;
  options.skip_blocks = args.skip_blocks;
  if (args.until_angle_rad > 0.0) {
    if (timestep <= 0.0) throw std::runtime_error("--until-angle needs --timestep (or --run)");
    // a block that ends within the slack after the angle counts as ending at it
    options.until_time_s = (1.0 + kSkipAngleSlack) * args.until_angle_rad / rot;
  }
  options.min_blocks = args.min_blocks;
  options.columns.r = args.r_column;
  options.columns.z = args.z_column;
  // a sector's bins hold 1 / sectors of the annuli fix ave/chunk divides by
  if (!args.run.empty() && std::filesystem::exists(std::filesystem::path(args.run) / "scene.env"))
    options.sectors = splitbottom::read_run_info(args.run).cell.sectors;
  const auto fields = splitbottom::average_fields(file, options);

  // the base of the flow, from the glued grains of the run's first particle snapshot; a run
  // without a glued bottom still has its fields (fit then measures z from the floor)
  std::optional<splitbottom::BaseHeight> base;
  if (!args.run.empty()) {
    try {
      base = splitbottom::measure_run_base_height(splitbottom::RunSnapshots(args.run));
    } catch (const std::runtime_error &e) {
      fmt::print(stderr, "sbtool fields: warning: no base of the flow: {}\n", e.what());
    }
  }

  if (args.out == "-")
    splitbottom::write_fields_csv(std::cout, fields, args.min_sigma);
  else
    splitbottom::write_fields_csv(args.out, fields, args.min_sigma);
  if (!args.json_out.empty()) {
    std::ofstream out(args.json_out);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", args.json_out));
    auto j = nlohmann::json::parse(splitbottom::axisymmetric_fields_json(fields));
    // the cell's radii, for `fit --Rs auto`, when the run folder says its scale (scene.env)
    if (!args.run.empty() &&
        std::filesystem::exists(std::filesystem::path(args.run) / "scene.env")) {
      const auto cell = splitbottom::read_run_info(args.run).cell;
      j["cell"] = {{"inner_radius_m", cell.inner_radius_m},
                   {"split_radius_m", cell.split_radius_m},
                   {"outer_radius_m", cell.outer_radius_m},
                   {"nominal_filling_height_m", cell.nominal_filling_height_m},
                   {"sectors", cell.sectors}};
    }
    if (base)
      j["base"] = {{"height_m", base->height_m},
                   {"spread_m", base->spread_m},
                   {"grains", base->grains},
                   {"touch_gap_m", base->touch_gap_m},
                   {"what", "top of the glued bottom layer (mean z + radius)"},
                   {"step", base->step}};
    out << j.dump(2) << '\n';
  }

  // With the profile on standard output the summary goes to standard error.
  std::FILE *report = args.out == "-" ? stderr : stdout;
  if (shear)
    fmt::print(report, "run {}: rot = {} rad/s, dt = {} s ({})\n", args.run,
               shear->rotation_rate_rad_per_s, shear->timestep_s, shear->source);
  if (skip_angle >= 0.0)
    fmt::print(report,
               "skipping the first {} rad of rotation (blocks starting before t = {:.4g} s)\n",
               skip_angle, options.skip_time_s);
  if (args.until_angle_rad > 0.0)
    fmt::print(report, "up to {} rad of rotation (blocks ending by t = {:.4g} s)\n",
               args.until_angle_rad, options.until_time_s);
  if (fields.dropped_block)
    fmt::print(stderr, "sbtool fields: warning: {}:{}: {}; block dropped\n", fields.source,
               fields.dropped_block->line, fields.dropped_block->reason);
  fmt::print(report, "{}", splitbottom::axisymmetric_fields_summary(fields));
  if (base)
    fmt::print(
        report,
        "base of the flow z0 = {:.6g} m (+- {:.2g} m over {} glued bottom grains, step {})\n",
        base->height_m, base->spread_m, base->grains, base->step);

  if (fields.bins_kept() == 0) {
    fmt::print(stderr, "sbtool fields: no bin was occupied in {} or more blocks\n",
               fields.min_blocks);
    return exit_fit_failed;
  }
  if (!fields.filling_height.ok()) {
    fmt::print(stderr, "sbtool fields: filling height not found ({}: {})\n",
               splitbottom::to_string(fields.filling_height.status), fields.filling_height.reason);
    return exit_fit_failed;
  }
  return exit_ok;
}

const CommandRegistrar registrar{"fields", add_fields_command, run_fields};

} // namespace

} // namespace sbtool
