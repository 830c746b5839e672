#pragma once

// Internal to sbtool: the subcommands register themselves, one file each. A *_command.cpp defines
// its options (an Args struct), the function adding them to the app and the function running the
// command, and registers the pair with a CommandRegistrar at namespace scope:
//
//   const CommandRegistrar registrar{"synth", add_synth_command, run_synth};
//
// main() calls set_up_commands(), parses, and runs the command given. The registrars only run if
// their object files are linked in: the command files are compiled into the executable itself
// (analysis/CMakeLists.txt), not into a static library the linker could leave them out of.

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sbtool {

// Documented in `sbtool --help`.
enum ExitCode : int {
  exit_ok = 0,
  exit_fit_failed = 1, // the input was read but a fit failed; the failure is reported
  exit_usage = 2,      // bad options, unreadable or malformed input, missing external tool
};

// A subcommand set up on the app: the CLI11 subcommand, and what runs it once it was parsed
// (returning the process exit code; std::exception escapes for main to report).
struct Command {
  CLI::App *subcommand = nullptr;
  std::function<int()> run;
};

// Adds one subcommand and its options to the app; its parsed values live in the returned runner.
using CommandSetup = std::function<Command(CLI::App &app)>;

class CommandRegistrar {
 public:
  // `name` is the subcommand's, as `setup` adds it.
  CommandRegistrar(std::string name, CommandSetup setup);

  // add(app, args) adds the subcommand, its options writing into args; run(args) runs it. The
  // Args are created per set-up and owned by the runner.
  template <class Args>
  CommandRegistrar(std::string name, CLI::App *(*add)(CLI::App &, Args &), int (*run)(const Args &))
      : CommandRegistrar(std::move(name), [add, run](CLI::App &app) {
          auto args = std::make_shared<Args>();
          CLI::App *subcommand = add(app, *args);
          return Command{subcommand, [args, run] { return run(*args); }};
        })
  {
  }
};

// Adds every registered subcommand to app, in alphabetical order. Throws std::logic_error when a
// name is registered twice or a setup adds a subcommand of another name than it was registered
// under.
std::vector<Command> set_up_commands(CLI::App &app);

} // namespace sbtool
