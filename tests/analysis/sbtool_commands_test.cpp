// The subcommands of the built sbtool are those of analysis/tool/*_command.cpp, each of which
// registers itself: a command file whose registrar is missing, or is dropped by the linker, fails
// here. And `sbtool --version` prints the project version of the top-level CMakeLists.txt.

#include "sbtool_cli_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using sbtool_test::run;

// One command per analysis/tool/*_command.cpp, named after the file: windows_plot_command.cpp is
// `windows-plot`.
std::set<std::string> commands_of_source_files()
{
  const std::string suffix = "_command.cpp";
  std::set<std::string> names;
  for (const auto &entry :
       fs::directory_iterator(fs::path(SPLITBOTTOM_SOURCE_DIR) / "analysis" / "tool")) {
    const auto file = entry.path().filename().string();
    if (!entry.is_regular_file() || file.size() <= suffix.size() ||
        file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    auto name = file.substr(0, file.size() - suffix.size());
    std::replace(name.begin(), name.end(), '_', '-');
    names.insert(name);
  }
  return names;
}

// The names under "Subcommands:" in CLI11's help, in the order listed: each entry's line starts
// with two spaces and its name, a description's further lines are indented further.
std::vector<std::string> commands_of_help(const std::string &help)
{
  std::istringstream in(help);
  std::string line;
  while (std::getline(in, line) && line != "Subcommands:") {
  }
  std::vector<std::string> names;
  while (std::getline(in, line) && !line.empty()) {
    if (line.size() < 3 || line.compare(0, 2, "  ") != 0 || line[2] == ' ') continue;
    names.push_back(line.substr(2, line.find(' ', 2) - 2));
  }
  return names;
}

std::string project_version()
{
  std::ifstream in(fs::path(SPLITBOTTOM_SOURCE_DIR) / "CMakeLists.txt");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(R"(project\s*\(\s*splitbottom\s+VERSION\s+(\S+))")))
    return "";
  return m[1];
}

TEST(SbtoolCommands, HelpListsTheCommandOfEachCommandFile)
{
  const auto expected = commands_of_source_files();
  ASSERT_GE(expected.size(), 20u) << "no analysis/tool/*_command.cpp under " SPLITBOTTOM_SOURCE_DIR;

  const auto r = run("--help");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto listed = commands_of_help(r.output);
  EXPECT_EQ(std::set<std::string>(listed.begin(), listed.end()), expected) << r.output;
  EXPECT_EQ(listed.size(), expected.size()) << "a command listed twice:\n" << r.output;
  EXPECT_TRUE(std::is_sorted(listed.begin(), listed.end())) << r.output;
}

TEST(SbtoolCommands, EachCommandHasItsOwnHelp)
{
  for (const auto &name : commands_of_source_files()) {
    const auto r = run(name + " --help");
    EXPECT_EQ(r.exit_code, 0) << name << ":\n" << r.output;
    EXPECT_NE(r.output.find(name), std::string::npos) << name << ":\n" << r.output;
  }
}

TEST(SbtoolCommands, VersionIsTheProjectVersion)
{
  const auto version = project_version();
  ASSERT_FALSE(version.empty()) << "no project(splitbottom VERSION ...) in CMakeLists.txt";
  const auto r = run("--version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "sbtool " + version + "\n");
}

TEST(SbtoolCommands, NoCommandIsBadUsage)
{
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("no-such-command").exit_code, 2);
}

} // namespace
