// LAMMPS's loop timing read back from a log: the Loop time line and the section breakdown.

#include "splitbottom/io/loop_timing.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

namespace {

using namespace splitbottom;

class TimingFolder : public test::TempFolderTest {
 protected:
  TimingFolder() : TempFolderTest("splitbottom_timing_") {}
};

TEST_F(TimingFolder, EveryRunWithItsSections)
{
  std::ofstream(dir_ / "log.lammps") << R"(LAMMPS (4 Feb 2025)
Loop time of 0.5 on 2 procs for 10 steps with 1000 atoms

Section |  min time  |  avg time  |  max time  |%varavg| %total
---------------------------------------------------------------
Pair    | 0.2        | 0.3        | 0.4        |  10.0 | 60.00
Other   |            | 0.2        |            |       | 40.00
Loop time of 420.975 on 2 procs for 137630 steps with 17907 atoms

89.8% CPU use with 2 MPI tasks x no OpenMP threads

MPI task timing breakdown:
Section |  min time  |  avg time  |  max time  |%varavg| %total
---------------------------------------------------------------
Pair    | 213.24     | 214.81     | 216.39     |  10.7 | 51.03
Neigh   | 10.897     | 10.947     | 10.998     |   1.5 |  2.60
Comm    | 54.873     | 56.513     | 58.153     |  21.8 | 13.42
Output  | 1.1647     | 1.1675     | 1.1702     |   0.3 |  0.28
Modify  | 112.09     | 112.1      | 112.11     |   0.1 | 26.63
Other   |            | 25.43      |            |       |  6.04

Nlocal:         8953.5 ave        8964 max        8943 min
)";
  const auto t = read_loop_timings(dir_ / "log.lammps");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(*t[0].section_s("Other"), 0.2);
  EXPECT_EQ(t[1].procs, 2);
  EXPECT_EQ(t[1].steps, 137630);
  EXPECT_EQ(t[1].atoms, 17907);
  ASSERT_EQ(t[1].sections_s.size(), 6u);
  EXPECT_EQ(t[1].sections_s[4].first, "Modify");
  EXPECT_DOUBLE_EQ(t[1].sections_s[4].second, 112.1);
  EXPECT_DOUBLE_EQ(*t[1].section_s("Other"), 25.43);
  // 420.975 s x 2 ranks / (17907 atoms x 137630 steps)
  EXPECT_NEAR(*t[1].core_us_per_atom_step(), 420.975 * 2 / (17907.0 * 137630) * 1e6, 1e-12);
  EXPECT_NEAR(*t[1].core_us_per_atom_step("Pair"), 214.81 * 2 / (17907.0 * 137630) * 1e6, 1e-12);
  EXPECT_FALSE(t[1].core_us_per_atom_step("Kspace"));
}

TEST(CombinedRuns, AJobOfSeveralRunsCostsWhatItsRunsCost)
{
  LoopTiming drop{10.0, 2, 1000, 20000, {{"Pair", 6.0}, {"Modify", 2.0}}};
  LoopTiming settle{3.0, 2, 500, 17000, {{"Pair", 2.0}, {"Comm", 0.5}}};
  const auto job = combined_runs({drop, settle});
  EXPECT_DOUBLE_EQ(job.loop_s, 13.0);
  EXPECT_EQ(job.steps, 1500);
  EXPECT_EQ(job.atoms, 19000); // (20000 x 1000 + 17000 x 500) / 1500
  EXPECT_DOUBLE_EQ(*job.section_s("Pair"), 8.0);
  EXPECT_DOUBLE_EQ(*job.section_s("Comm"), 0.5); // a section of one run only still counts
  // the job's core time per atom-step is its runs' core time over their atom-steps
  EXPECT_NEAR(*job.core_us_per_atom_step(), 13.0 * 2 / (20000.0 * 1000 + 17000.0 * 500) * 1e6,
              1e-9);
  LoopTiming other_ranks = settle;
  other_ranks.procs = 1;
  EXPECT_THROW(combined_runs({drop, other_ranks}), std::invalid_argument);
  EXPECT_THROW(combined_runs({}), std::invalid_argument);
}

TEST_F(TimingFolder, LiggghtsFormAndBadLines)
{
  std::ofstream(dir_ / "log.liggghts") << "Loop time of 2 on 1 procs for 500 steps with 26100 "
                                          "atoms\n\nPair  time (%) = 1.5 (75)\nNeigh time (%) = "
                                          "0.1 (5)\n";
  const auto t = read_loop_timings(dir_ / "log.liggghts");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_DOUBLE_EQ(*t[0].section_s("Pair"), 1.5);
  EXPECT_DOUBLE_EQ(*t[0].section_s("Neigh"), 0.1);
  std::ofstream(dir_ / "bad.log") << "Loop time of many seconds\n";
  try {
    read_loop_timings(dir_ / "bad.log");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error &e) {
    EXPECT_CONTAINS(e.what(), "bad.log:1: a Loop time line of unknown form");
  }
  EXPECT_THROW(read_loop_timings(dir_ / "none.log"), std::runtime_error);
}

} // namespace
