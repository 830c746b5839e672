// Runs the pinned lmp executable on a deck in a scratch folder, for tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace splitbottom::test {

struct LmpRun {
  int exit_code = -1;
  std::string output; // screen output, stdout and stderr
  std::filesystem::path dir;

  bool contains(const std::string &text) const { return output.find(text) != std::string::npos; }
};

// Scratch folders live under the test's working directory (the build tree), one folder per test
// process so that tests can run in parallel; a process that passed removes its folder.
inline std::filesystem::path scratch_root()
{
  return std::filesystem::current_path() / "scratch" / std::to_string(getpid());
}

class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override
  {
    if (!::testing::UnitTest::GetInstance()->Failed()) std::filesystem::remove_all(scratch_root());
  }
};
inline ::testing::Environment *const scratch_cleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

inline std::filesystem::path scratch_dir(const std::string &name)
{
  auto dir = scratch_root() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// `env` is a list of NAME=value prefixed to the command; nproc > 1 runs under mpirun.
inline LmpRun run_lmp(const std::string &name, const std::string &deck, int nproc = 1,
                      const std::string &env = "", const std::string &lmp_args = "",
                      const std::string &lmp = SPLITBOTTOM_LMP)
{
  LmpRun run;
  run.dir = scratch_dir(name);
  std::ofstream(run.dir / "in.deck") << deck;
  std::string launcher;
  if (nproc > 1)
    launcher = std::string(SPLITBOTTOM_MPIEXEC) + " --oversubscribe --allow-run-as-root -np " +
               std::to_string(nproc) + " ";
  const std::string cmd = "cd '" + run.dir.string() + "' && env " + env + " " + launcher + lmp +
                          " -nocite -log log.lammps " + lmp_args + " -in in.deck > screen.txt 2>&1";
  const int status = std::system(cmd.c_str());
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(run.dir / "screen.txt");
  std::ostringstream text;
  text << in.rdbuf();
  run.output = text.str();
  return run;
}

// The first number printed after `key` in `text`, past spaces and an optional '=' ("dt 1e-5",
// "rot = 0.25"); NaN when the key is missing.
inline double number_after(const std::string &text, const std::string &key)
{
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(key + " *=? *([-+0-9.eE]+)"))) return NAN;
  return std::stod(m[1]);
}

// The number printed after `key` in the run's output (a deck's `print "KEY value"`); a missing key
// is a test failure.
inline double value_of(const LmpRun &run, const std::string &key)
{
  const double v = number_after(run.output, key);
  if (std::isnan(v)) ADD_FAILURE() << key << " missing:\n" << run.output;
  return std::isnan(v) ? 0.0 : v;
}

// Rows of a LAMMPS text dump (custom or local) at its last time step, as numbers.
inline std::vector<std::vector<double>> last_dump_frame(const std::filesystem::path &file)
{
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open dump " + file.string());
  std::vector<std::vector<double>> rows;
  std::string line;
  bool in_rows = false;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      rows.clear();
      in_rows = false;
    } else if (line.rfind("ITEM: ATOMS", 0) == 0 || line.rfind("ITEM: ENTRIES", 0) == 0) {
      in_rows = true;
    } else if (line.rfind("ITEM:", 0) == 0) {
      in_rows = false;
    } else if (in_rows) {
      std::istringstream s(line);
      std::vector<double> row;
      double x;
      while (s >> x) row.push_back(x);
      rows.push_back(row);
    }
  }
  return rows;
}

// largest difference between two dumps, relative to the largest value of each column group
inline double max_rel_diff(const std::vector<std::vector<double>> &a,
                           const std::vector<std::vector<double>> &b, std::size_t first,
                           std::size_t last)
{
  EXPECT_EQ(a.size(), b.size());
  double scale = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); i++)
    for (std::size_t k = first; k < last; k++) {
      scale = std::max(scale, std::fabs(a[i][k]));
      diff = std::max(diff, std::fabs(a[i][k] - b[i][k]));
    }
  return scale > 0.0 ? diff / scale : diff;
}

} // namespace splitbottom::test
