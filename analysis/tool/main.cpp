// sbtool: shear-band analysis for split-bottom cell runs. The subcommands register themselves
// (command_registry.hpp), one *_command.cpp each.

#include "command_registry.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <string>

#ifndef SBTOOL_VERSION
#error "SBTOOL_VERSION (the project version) comes from analysis/CMakeLists.txt"
#endif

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
  app.set_version_flag("--version", std::string("sbtool ") + SBTOOL_VERSION);

  const auto commands = sbtool::set_up_commands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    // --help, --version and friends exit 0; every real parse error is "bad usage".
    const int code = app.exit(e);
    return code == 0 ? sbtool::exit_ok : sbtool::exit_usage;
  }

  try {
    for (const auto &command : commands)
      if (*command.subcommand) return command.run();
  } catch (const std::exception &e) {
    fmt::print(stderr, "sbtool: error: {}\n", e.what());
    return sbtool::exit_usage;
  }
  return sbtool::exit_usage;
}
