// Cost against accuracy: the cost of the run an analysis needed, and the differences from the
// reference with the cheapest variant within the tolerance.

#include "splitbottom/study/speed_accuracy.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

namespace {

using namespace splitbottom;

std::string error_of(const std::filesystem::path &dir)
{
  try {
    read_analysis_cost(dir, 0.1);
  } catch (const std::runtime_error &e) {
    return e.what();
  }
  return "no error";
}

class CostFolder : public test::TempFolderTest {
 protected:
  CostFolder() : TempFolderTest("splitbottom_cost_") {}

  // a 0.5 rad run on 2 ranks for 100 s; 25 blocks of 0.02 rad at 0.25 rad/s (0.08 s each), of
  // which the first `skipped` were left out
  void write_run(int skipped) const
  {
    std::ofstream(dir_ / "scene.env") << "scene=half\nkc=0\nnp=2\nangle=0.5\n"
                                         "shear_wall_seconds=100\n";
    const int used = 25 - skipped;
    std::ofstream(dir_ / "fields.json")
        << "{\"rotation_rate_rad_per_s\": 0.25, \"blocks\": {\"used\": " << used
        << ", \"skipped\": " << skipped << ", \"first_time_s\": " << 0.08 * (skipped + 1)
        << ", \"last_time_s\": 2.0}}";
  }
};

TEST_F(CostFolder, AWindowIsChargedTheRunItNeeded)
{
  write_run(5); // skipped 0.1 rad: the transient, so the whole run
  auto c = read_analysis_cost(dir_, 0.1);
  EXPECT_DOUBLE_EQ(c.run_core_seconds, 200.0);
  EXPECT_NEAR(c.averaged_rad, 0.4, 1e-12);
  EXPECT_NEAR(c.needed_core_seconds, 200.0, 1e-9);
  write_run(15); // the last 0.2 rad: a run of 0.1 + 0.2 rad, 3/5 of it
  c = read_analysis_cost(dir_, 0.1);
  EXPECT_NEAR(c.averaged_rad, 0.2, 1e-12);
  EXPECT_NEAR(c.needed_core_seconds, 120.0, 1e-9);
  // never more than the run, whatever the transient
  EXPECT_NEAR(read_analysis_cost(dir_, 0.5).needed_core_seconds, 200.0, 1e-9);
  EXPECT_THROW(read_analysis_cost(dir_, -0.1), std::invalid_argument);
}

TEST_F(CostFolder, AMissingEntryIsNamed)
{
  write_run(5);
  std::ofstream(dir_ / "scene.env") << "scene=half\nkc=0\nnp=2\nshear_wall_seconds=100\n";
  EXPECT_CONTAINS(error_of(dir_), "scene.env: no angle");
  write_run(5);
  std::ofstream(dir_ / "fields.json") << "{\"rotation_rate_rad_per_s\": 0.25}";
  EXPECT_CONTAINS(error_of(dir_), "fields.json: no number 'used'");
}

SweepRow row(const std::string &name, std::optional<double> beta, std::optional<double> gamma,
             double W_m)
{
  SweepRow r;
  r.source = "results/" + name;
  if (beta) r.beta = Measured{*beta, 0.05};
  if (gamma) r.gamma = Measured{*gamma, 0.02};
  r.mean_diameter_m = 2e-3;
  r.Rs_m = 0.0425;
  r.Rc_top_m = Measured{0.0405, 1e-4};
  r.W_top_m = Measured{W_m, 1e-4};
  return r;
}

TEST(SpeedAccuracy, DifferencesAndTheCheapestVariantWithinTheTolerance)
{
  const auto t = speed_accuracy(row("reference", 3.4, 0.94, 7e-3), 800.0,
                                {row("dt12.5", 3.39, 0.97, 7.2e-3), row("x8", 3.23, 0.94, 7e-3),
                                 row("window0.3", 3.44, 0.93, 7e-3), row("broken", {}, 0.9, 7e-3)},
                                {425.0, 460.0, 645.0, 10.0});
  ASSERT_EQ(t.rows.size(), 5u);
  EXPECT_EQ(t.rows[0].label, "reference");
  EXPECT_TRUE(t.rows[0].within);
  EXPECT_NEAR(*t.rows[0].shift_over_d, 1.0, 1e-12); // (42.5 - 40.5) mm / 2 mm
  EXPECT_NEAR(*t.rows[1].d_beta, -0.01, 1e-12);
  EXPECT_NEAR(*t.rows[1].d_width_over_d, 0.1, 1e-12);
  EXPECT_TRUE(t.rows[1].within);
  EXPECT_FALSE(t.rows[2].within); // beta 0.17 off
  EXPECT_TRUE(t.rows[3].within);
  // the cheapest is the failed fit, which is never within
  EXPECT_FALSE(t.rows[4].within);
  EXPECT_FALSE(t.rows[4].d_beta);
  ASSERT_TRUE(t.cheapest_within);
  EXPECT_EQ(t.rows[*t.cheapest_within].label, "dt12.5");
  const auto csv = speed_accuracy_csv(t);
  EXPECT_CONTAINS(csv, "within_0.1_0.05\n");
  EXPECT_CONTAINS(csv, "\ndt12.5,425,3.3900,0.9700,1.000,3.600,-0.0100,0.0300,0.000,0.100,yes\n");
  EXPECT_CONTAINS(csv, "\nbroken,10,,0.9000,1.000,3.500,,-0.0400,0.000,0.000,fit failed\n");
  EXPECT_CONTAINS(speed_accuracy_text(t), "the reference: dt12.5");

  // a tighter tolerance leaves none
  EXPECT_FALSE(speed_accuracy(row("reference", 3.4, 0.94, 7e-3), 800.0,
                              {row("dt12.5", 3.39, 0.97, 7e-3)}, {425.0}, {0.1, 0.01})
                   .cheapest_within);
  EXPECT_THROW(speed_accuracy(row("reference", {}, 0.94, 7e-3), 800.0, {}, {}),
               std::invalid_argument);
  EXPECT_THROW(speed_accuracy(row("reference", 3.4, 0.94, 7e-3), 800.0, {row("a", 3, 1, 7e-3)}, {}),
               std::invalid_argument);
}

} // namespace
