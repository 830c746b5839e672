// A stock lmp of the pinned build finds the luding model only through the plugin.
#include "lmp_process.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

using namespace splitbottom::test;

namespace {

const std::string deck_body = R"deck(
units si
atom_style sphere
boundary f f f
comm_modify vel yes
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single 0.0021 0 0
set type 1 diameter 0.0022 density 2000
pair_style granular
pair_coeff * * luding 100 0.002 110 50 0.05 damping velocity tangential linear_history 28.57 0.25 0.01
compute pl all pair/local p13 p14 p15
compute s all reduce sum c_pl[2] inputs local
thermo_style custom step c_s
run 0
print "DMAX_SUM $(c_s:%.10e)"
)deck";

} // namespace

TEST(PluginLoading, StockLmpDoesNotKnowLuding)
{
  auto run = run_lmp("stock", deck_body);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_TRUE(run.contains("luding")) << run.output;
}

TEST(PluginLoading, ExplicitPluginLoad)
{
  auto run = run_lmp("explicit", "plugin load " SPLITBOTTOM_PLUGIN_PATH "\n" + deck_body);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(run.contains("Loading plugin: pair granular with the luding")) << run.output;
  // the contact of the two spheres (overlap 0.1 mm) is on virgin loading: dm = overlap
  EXPECT_TRUE(run.contains("DMAX_SUM 1.0000000000e-04")) << run.output;
  EXPECT_TRUE(run.contains("Luding contact: stiffest branch")) << run.output;
}

TEST(PluginLoading, AutomaticThroughLammpsPluginPath)
{
  auto run = run_lmp("auto", deck_body, 1, "LAMMPS_PLUGIN_PATH=" SPLITBOTTOM_PLUGIN_DIR);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(run.contains("DMAX_SUM 1.0000000000e-04")) << run.output;
}

#ifdef SPLITBOTTOM_UPSTREAM_LMP
// The sub model's two files dropped into LAMMPS's src/GRANULAR (no plugin) give the same run.
TEST(PluginLoading, BuiltIntoLammpsMatchesThePlugin)
{
  const std::string collision = R"deck(
units si
atom_style sphere
atom_modify map array
boundary f f f
comm_modify vel yes
region box block -0.05 0.05 -0.05 0.05 -0.05 0.05
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single 0.0023 0.0003 0
set type 1 diameter 0.0022 density 2000
velocity all set 0 0 0
group two id 2
velocity two set -0.05 0 0
pair_style granular
pair_coeff * * luding 100 0.0005 110 200 0.05 damping velocity tangential linear_history 28.57 0.25 0.3
compute pl all pair/local p13 p14 p15
compute s all reduce sum c_pl[2] inputs local
fix int all nve/sphere
timestep 2e-6
thermo_style custom step c_s
thermo 50
thermo_modify format float %.15e
run 3000
print "STATE $(x[2]:%.15e) $(vx[2]:%.15e) $(y[2]:%.15e) $(c_s:%.15e)"
)deck";
  auto plugin = run_lmp("collide-plugin", "plugin load " SPLITBOTTOM_PLUGIN_PATH "\n" + collision);
  ASSERT_EQ(plugin.exit_code, 0) << plugin.output;
  auto builtin = run_lmp("collide-builtin", collision, 1, "", "", SPLITBOTTOM_UPSTREAM_LMP);
  ASSERT_EQ(builtin.exit_code, 0) << builtin.output;
  EXPECT_FALSE(builtin.contains("Loading plugin")) << builtin.output;
  // the thermo table (sum of maximum overlaps every 50 steps through the collision) and the end
  const auto table = [](const LmpRun &run) {
    const auto from = run.output.find("Step"), to = run.output.find("Loop time");
    return from == std::string::npos ? std::string() : run.output.substr(from, to - from);
  };
  const auto state = [](const LmpRun &run) {
    const auto at = run.output.find("STATE ");
    return at == std::string::npos ? std::string()
                                   : run.output.substr(at, run.output.find('\n', at) - at);
  };
  ASSERT_FALSE(state(plugin).empty()) << plugin.output;
  double dmax = 0.0; // the largest sum of maximum overlaps: the spheres did collide
  std::istringstream rows(table(plugin));
  for (std::string line; std::getline(rows, line);) {
    long step;
    double value;
    if (std::istringstream(line) >> step >> value) dmax = std::max(dmax, value);
  }
  EXPECT_GT(dmax, 1e-6) << table(plugin);
  EXPECT_EQ(table(plugin), table(builtin));
  EXPECT_EQ(state(plugin), state(builtin));
}
#endif

TEST(PluginLoading, TooLargeTimeStepIsReported)
{
  // t_c = pi / sqrt(kp / m_eff) for two 2.2 mm grains of 2000 kg/m^3: about 0.7 ms
  auto with_dt = [](const std::string &dt) {
    std::string deck = "plugin load " SPLITBOTTOM_PLUGIN_PATH "\n" + deck_body;
    return deck.replace(deck.find("run 0"), 5, "timestep " + dt + "\nrun 0");
  };
  auto fine = run_lmp("dt-fine", with_dt("1e-5"));
  ASSERT_EQ(fine.exit_code, 0) << fine.output;
  EXPECT_TRUE(fine.contains("dt = t_c/7")) << fine.output;
  EXPECT_FALSE(fine.contains("WARNING: Luding contact")) << fine.output;
  // t_c/3.5: inside the validated stable range (to t_c/2), not warned about
  auto inside = run_lmp("dt-inside", with_dt("2e-4"));
  ASSERT_EQ(inside.exit_code, 0) << inside.output;
  EXPECT_TRUE(inside.contains("dt = t_c/3.5")) << inside.output;
  EXPECT_FALSE(inside.contains("WARNING: Luding contact")) << inside.output;
  // t_c/1.4: beyond it, the warning names dt, t_c and their ratio
  auto coarse = run_lmp("dt-coarse", with_dt("5e-4"));
  ASSERT_EQ(coarse.exit_code, 0) << coarse.output;
  EXPECT_TRUE(coarse.contains("WARNING: Luding contact: time step dt = 0.0005 is t_c/1.4"))
      << coarse.output;
  EXPECT_TRUE(coarse.contains("collision time t_c = 0.000707")) << coarse.output;
  EXPECT_TRUE(coarse.contains("above t_c/2")) << coarse.output;
}
