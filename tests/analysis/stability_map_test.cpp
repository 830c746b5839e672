// The thermo output read back from a screen file, and the stability map judged from it.

#include "splitbottom/io/thermo_log.hpp"
#include "splitbottom/reports/stability_map.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

using namespace splitbottom;

class ScreenFolder : public test::TempFolderTest {
 protected:
  ScreenFolder() : TempFolderTest("splitbottom_thermo_") {}

  // a short shear at dt = t_c/frac: SHEAR line, a thermo block with the given KE values, and
  // `ending` (Loop time, or an error)
  std::filesystem::path screen(const std::string &name, double kc, double frac,
                               const std::vector<std::string> &ke,
                               const std::string &ending = "Loop time of 1.5 on 2 procs\n",
                               const std::string &extra = "")
  {
    const double dt = 2.5e-4 / frac, rot = 0.5;
    const long steps = std::lround(0.05 / (rot * dt));
    std::string text = "LAMMPS (4 Feb 2025)\n" + extra +
                       fmt("SHEAR: kc = %g N/m, rot = %g rad/s (x4), dt = %.17g s (t_c/%g), %ld "
                           "steps for %.17g rad, I ~ 0.02\n",
                           kc, rot, dt, frac, steps, steps * rot * dt) +
                       "   Step          Time        v_progress     v_rotated        c_kem      \n";
    for (std::size_t i = 0; i < ke.size(); ++i)
      text += fmt("  %zu   %g   %g   %g   %s\n", i * 100, i * 100 * dt, 1.0, 0.0, ke[i].c_str());
    const auto path = dir_ / (name + ".txt");
    std::ofstream(path) << text << ending;
    return path;
  }

  template <typename... T> static std::string fmt(const char *format, T... args)
  {
    char buf[400];
    std::snprintf(buf, sizeof buf, format, args...);
    return buf;
  }
};

TEST_F(ScreenFolder, ThermoRowsByColumnAndHowTheRunEnded)
{
  const auto path = screen("a", 0, 25, {"1e-9", "3e-9", "2e-9"}, "Loop time of 1.5 on 2 procs\n",
                           "WARNING: Time step 1e-4 is above t_c/10 (src/GRANULAR/x.cpp:1)\n");
  auto log = read_thermo_log(path);
  EXPECT_EQ(log.columns.size(), 5u);
  ASSERT_EQ(log.rows.size(), 3u);
  EXPECT_EQ(*log.column("c_kem"), 4u);
  EXPECT_DOUBLE_EQ(*log.max_of("c_kem"), 3e-9);
  EXPECT_FALSE(log.max_of("c_other"));
  EXPECT_DOUBLE_EQ(*log.last_of("c_kem"), 2e-9);
  EXPECT_FALSE(log.last_of("c_other"));
  EXPECT_FALSE(log.neighbors);
  EXPECT_TRUE(log.completed);
  EXPECT_FALSE(log.error);
  ASSERT_EQ(log.warnings.size(), 1u);

  log = read_thermo_log(screen("b", 0, 25, {"1e-9", "-nan"}, ""));
  EXPECT_TRUE(std::isnan(*log.max_of("c_kem")));
  EXPECT_FALSE(log.completed);
  log = read_thermo_log(screen("c", 0, 25, {"1e-9"},
                               "ERROR: Lost atoms: original 10 current 9 (src/thermo.cpp:1)\n"));
  ASSERT_TRUE(log.error);
  EXPECT_EQ(*log.error, "ERROR: Lost atoms: original 10 current 9");
  EXPECT_THROW(read_thermo_log(dir_ / "none.txt"), std::runtime_error);
}

TEST_F(ScreenFolder, NeighboursOfTheLastRun)
{
  const auto path = screen("n", 0, 25, {"1e-9"},
                           "Loop time of 1.5 on 2 procs\nTotal # of neighbors = 1234\n"
                           "Ave neighs/atom = 5.5\nLoop time of 1.5 on 2 procs\n"
                           "Total # of neighbors = 98765\n");
  EXPECT_DOUBLE_EQ(*read_thermo_log(path).neighbors, 98765.0);
}

TEST_F(ScreenFolder, StabilityMapJudgesEachRunAgainstTheFirstOfItsKc)
{
  const auto runs = stability_map({
      screen("kc0-25", 0, 25, {"1e-9", "2e-9"}),
      screen("kc0-5", 0, 5, {"1e-9", "1.8e-9"}, "Loop time of 1 on 2 procs\n",
             "WARNING: the time step is above t_c/8 (src/x.cpp:1)\n"),
      screen("kc0-2", 0, 2, {"1e-9", "3e-8"}),
      screen("kc0-1.5", 0, 1.5, {"1e-9", "nan"}),
      screen("kc200-2", 200, 2, {"1e-9", "1e-7"}), // its own reference
      screen("kc200-1.5", 200, 1.5, {"1e-9"}, "ERROR: Lost atoms: original 10 current 9 (src/a)\n"),
  });
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[0].status, "ok");
  EXPECT_DOUBLE_EQ(*runs[0].tc_over_dt, 25.0);
  EXPECT_EQ(*runs[0].steps, 10000);
  EXPECT_FALSE(runs[0].warned_time_step);
  EXPECT_NEAR(*runs[1].ke_over_ref, 0.9, 1e-12);
  EXPECT_TRUE(runs[1].warned_time_step);
  EXPECT_EQ(runs[2].status, "failed: energy blow-up"); // 15 times the reference
  EXPECT_EQ(runs[3].status, "failed: kinetic energy not finite");
  EXPECT_EQ(runs[4].status, "ok");
  EXPECT_DOUBLE_EQ(*runs[4].ke_over_ref, 1.0);
  EXPECT_EQ(runs[5].status, "failed: ERROR: Lost atoms: original 10 current 9");
  const auto table = stability_table(runs);
  EXPECT_CONTAINS(table, "     0       2     0.000125      800        15       no  failed: energy "
                         "blow-up\n");
  EXPECT_THROW(stability_map({}, 1.0), std::invalid_argument);
}

} // namespace
