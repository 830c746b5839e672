#include "commands.hpp"

#include "splitbottom/axisymmetric_fields.hpp"
#include "splitbottom/chunk_io.hpp"
#include "splitbottom/fields_report.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace sbtool {

CLI::App *add_fields_command(CLI::App &app, FieldsArgs &args)
{
  auto *cmd = app.add_subcommand(
      "fields", "Time-average a fix ave/chunk file (bin/cylinder) into the profile CSV that `fit` "
                "reads, and find the filling height H from the density profile");
  cmd->add_option("--chunks", args.chunks, "fix ave/chunk output, e.g. omega_rz.txt")->required();
  cmd->add_option("--rot", args.rot_rad_per_s, "Rotation rate of the outer part [rad/s]")
      ->required()
      ->check(CLI::PositiveNumber);
  auto *timestep = cmd->add_option("--timestep", args.timestep_s,
                                   "MD time step [s], to convert timesteps to times")
                       ->check(CLI::PositiveNumber);
  auto *skip_time = cmd->add_option("--skip-time", args.skip_time_s,
                                    "Leave out blocks whose averaging starts before this time [s]")
                        ->check(CLI::NonNegativeNumber)
                        ->needs(timestep);
  cmd->add_option("--skip-blocks", args.skip_blocks, "Leave out the first N blocks")
      ->excludes(skip_time);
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
  splitbottom::ChunkReadOptions read;
  read.incomplete_last_block = args.allow_incomplete ? splitbottom::IncompleteLastBlock::drop
                                                     : splitbottom::IncompleteLastBlock::reject;
  const auto file = splitbottom::read_chunk_file(args.chunks, read);

  splitbottom::FieldOptions options;
  options.rotation_rate_rad_per_s = args.rot_rad_per_s;
  options.timestep_s = args.timestep_s;
  options.skip_time_s = args.skip_time_s;
  options.skip_blocks = args.skip_blocks;
  options.min_blocks = args.min_blocks;
  options.columns.r = args.r_column;
  options.columns.z = args.z_column;
  const auto fields = splitbottom::average_fields(file, options);

  if (args.out == "-")
    splitbottom::write_fields_csv(std::cout, fields, args.min_sigma);
  else
    splitbottom::write_fields_csv(args.out, fields, args.min_sigma);
  if (!args.json_out.empty()) {
    std::ofstream out(args.json_out);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", args.json_out));
    out << splitbottom::axisymmetric_fields_json(fields) << '\n';
  }

  // With the profile on standard output the summary goes to standard error.
  std::FILE *report = args.out == "-" ? stderr : stdout;
  if (fields.dropped_block)
    fmt::print(stderr, "sbtool fields: warning: {}:{}: {}; block dropped\n", fields.source,
               fields.dropped_block->line, fields.dropped_block->reason);
  fmt::print(report, "{}", splitbottom::axisymmetric_fields_summary(fields));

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

} // namespace sbtool
