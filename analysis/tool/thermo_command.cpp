// `sbtool thermo`: values of a LAMMPS (or LIGGGHTS) log's thermo output, for scripts.

#include "command_registry.hpp"

#include "splitbottom/io/thermo_log.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace sbtool {
namespace {

struct ThermoArgs {
  std::string log;
  std::vector<std::string> columns;
  bool max = false, neighbors = false;
};

CLI::App *add_thermo_command(CLI::App &app, ThermoArgs &args)
{
  auto *cmd = app.add_subcommand(
      "thermo", "Values from the thermo output of a LAMMPS or LIGGGHTS log: per column named, its "
                "value in the last row (or its largest, --max) under the last header, and the "
                "neighbour pairs of the last run (--neighbors), on one line in the order asked");
  cmd->add_option("--log", args.log, "Log or screen output of the run")->required();
  cmd->add_option("--column", args.columns, "A thermo column, as its header names it");
  cmd->add_flag("--max", args.max, "The largest value of each column instead of the last");
  cmd->add_flag("--neighbors", args.neighbors,
                "Also the last 'Total # of neighbors' (printed after the columns)");
  return cmd;
}

int run_thermo(const ThermoArgs &args)
{
  if (args.columns.empty() && !args.neighbors)
    throw std::invalid_argument("thermo: nothing asked (--column NAME or --neighbors)");
  const auto log = splitbottom::read_thermo_log(args.log);
  std::string line;
  for (const auto &name : args.columns) {
    if (!log.column(name))
      throw std::runtime_error(fmt::format("{}: no thermo column '{}' (the last header has: {})",
                                           args.log, name, fmt::join(log.columns, " ")));
    const auto v = args.max ? log.max_of(name) : log.last_of(name);
    if (!v) throw std::runtime_error(fmt::format("{}: no thermo rows", args.log));
    line += (line.empty() ? "" : " ") + fmt::format("{:.10g}", *v);
  }
  if (args.neighbors) {
    if (!log.neighbors)
      throw std::runtime_error(fmt::format("{}: no 'Total # of neighbors' line", args.log));
    line += (line.empty() ? "" : " ") + fmt::format("{:.0f}", *log.neighbors);
  }
  fmt::print("{}\n", line);
  return exit_ok;
}

const CommandRegistrar registrar{"thermo", add_thermo_command, run_thermo};

} // namespace

} // namespace sbtool
