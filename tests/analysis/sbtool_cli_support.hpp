#pragma once

// Runs the built sbtool binary (path from the build system) the way a user or script would, from
// a fresh folder per test. Header-only; SBTOOL_PATH and SBTOOL_TEST_WORKDIR come from CMake.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace sbtool_test {

struct RunResult {
  int exit_code = -1;
  std::string output; // stdout and stderr together
};

inline RunResult run(const std::string &args)
{
  const std::string command = std::string("'") + SBTOOL_PATH + "' " + args + " 2>&1";
  RunResult r;
  FILE *pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class SbtoolCli : public ::testing::Test {
 protected:
  void SetUp() override
  {
    // One directory per test, so ctest can run the tests in parallel.
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(SBTOOL_TEST_WORKDIR) / info->test_suite_name() / info->name();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  std::string path(const std::string &name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

} // namespace sbtool_test
