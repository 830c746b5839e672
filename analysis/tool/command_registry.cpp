#include "command_registry.hpp"

#include <algorithm>
#include <stdexcept>

namespace sbtool {
namespace {

struct Registration {
  std::string name;
  CommandSetup setup;
};

// Constructed on first use, so that registrars in other files can run before or after this one's
// static initialisation.
std::vector<Registration> &registrations()
{
  static std::vector<Registration> all;
  return all;
}

std::vector<Registration> sorted_registrations()
{
  auto all = registrations();
  std::sort(all.begin(), all.end(),
            [](const Registration &a, const Registration &b) { return a.name < b.name; });
  const auto twice =
      std::adjacent_find(all.begin(), all.end(), [](const Registration &a, const Registration &b) {
        return a.name == b.name;
      });
  if (twice != all.end())
    throw std::logic_error("sbtool: the command '" + twice->name + "' is registered twice");
  return all;
}

} // namespace

CommandRegistrar::CommandRegistrar(std::string name, CommandSetup setup)
{
  registrations().push_back({std::move(name), std::move(setup)});
}

std::vector<Command> set_up_commands(CLI::App &app)
{
  std::vector<Command> commands;
  for (const auto &r : sorted_registrations()) {
    auto command = r.setup(app);
    if (command.subcommand == nullptr || command.subcommand->get_name() != r.name)
      throw std::logic_error("sbtool: the command registered as '" + r.name +
                             "' adds another subcommand");
    commands.push_back(std::move(command));
  }
  return commands;
}

} // namespace sbtool
