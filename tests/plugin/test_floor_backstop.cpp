// The split-bottom deck's floor backstop. A glued grain that moves as prescribed sweeps over a
// small mobile grain lying on the floor and wedged against a glued neighbour: the soft floor
// gives way, and without the backstop the grain is pressed through it and leaves the box (what
// stopped the full-size kc = 200 run). The backstop line is taken from inputs/split-bottom/in.shear
// and the floor model from parameters.lmp, so the test follows the deck. Only the floor is kept:
// once the sweeper has passed, the squeezed grain shoots off (at about 4 m/s here; in the cell
// into the packing, which stops it).
#include "lmp_process.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <regex>

using namespace splitbottom::test;

namespace {

// the first line of inputs/split-bottom/in.shear that starts with `start`
std::string shear_deck_line(const std::string &start)
{
  std::ifstream in(std::string(SPLITBOTTOM_SOURCE_DIR) + "/inputs/split-bottom/in.shear");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(start, 0) == 0) return line;
  ADD_FAILURE() << "in.shear has no `" << start << "` line";
  return "";
}

std::string backstop_line()
{
  return shear_deck_line("fix floor_stop ");
}

// a_min = 0.733 mm on the floor, a_max = 1.467 mm glued grains (centres 0.1 mm above touching
// the floor, as the glue step leaves them): one held still just ahead of the small grain, one
// sweeping over it at 2 cm/s (the outer bottom's speed at Rs with the 4x speed-up)
std::string deck(const std::string &backstop)
{
  return R"deck(
plugin load ${plugin}
variable kc index 200
include ${deckdir}/parameters.lmp
units si
atom_style sphere
atom_modify map array
# shrink-wrapped sideways: freed from the squeeze, the grain shoots off at metres per second
boundary m m fm
comm_modify vel yes
region box block -0.006 0.006 -0.004 0.004 0 0.006 units box
create_box 2 box
create_atoms 1 single 0 0 ${amin} units box
create_atoms 2 single $(v_amin+v_amax) 0 $(v_amax+1e-4) units box
create_atoms 2 single -0.003 0 $(v_amax+1e-4) units box
set type 1 diameter $(2*v_amin)
set type 2 diameter $(2*v_amax)
set type * density ${rho}
group mobile type 1
group sweeper id 3
pair_style granular
pair_coeff * * ${normal} ${tangent}
neighbor $(0.3*v_amin) bin
neigh_modify delay 0 every 1 check yes
include ${deckdir}/timestep.lmp
region wall_bot plane 0 0 0 0 0 1 units box
fix wall_bot mobile wall/gran/region ${floormodel} region wall_bot
# the group the backstop acts on, made as walls.lmp makes it for the shear
)deck" + shear_deck_line("variable wall_reach ") +
         R"deck(
region near_bot block INF INF INF INF INF $(v_wall_reach*v_amax) units box
group near_bot dynamic mobile region near_bot every ${wall_every}
)deck" + backstop +
         R"deck(
fix sweep sweeper move linear 0.02 0 0
fix grav mobile gravity ${g} vector 0 0 -1
fix int mobile nve/sphere
variable zlow equal bound(mobile,zmin)
thermo_style custom step atoms v_zlow
thermo_modify lost error format float %.10g
thermo 20
run $(round(0.006/0.02/dt))
print "AMIN $(v_amin:%.10e)"
)deck";
}

LmpRun sweep(const std::string &name, const std::string &backstop, const std::string &knobs = "")
{
  return run_lmp(name, deck(backstop), 1, "",
                 "-var plugin " SPLITBOTTOM_PLUGIN_PATH " -var deckdir " SPLITBOTTOM_SOURCE_DIR
                 "/inputs/split-bottom " +
                     knobs);
}

// lowest grain centre in the thermo rows (step atoms zlow)
double lowest_centre(const LmpRun &run)
{
  const std::regex row(R"(^\s*\d+\s+3\s+([-+0-9.eE]+)\s*$)");
  double low = std::numeric_limits<double>::infinity();
  std::istringstream in(run.output);
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_match(line, m, row)) low = std::min(low, std::stod(m[1]));
  return low;
}

} // namespace

TEST(FloorBackstop, WithoutItTheSweptGrainIsPressedThroughTheFloor)
{
  const auto run = sweep("no-backstop", "", "-var floor_k 0");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_TRUE(run.contains("Lost atoms")) << run.output;
}

TEST(FloorBackstop, TheDecksBackstopKeepsItAboveTheFloor)
{
  const auto line = backstop_line();
  ASSERT_FALSE(line.empty());
  const auto run = sweep("backstop", line, "-var floor_k 0");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const double amin = value_of(run, "AMIN"); // m
  const double low = lowest_centre(run);
  EXPECT_GE(low, 0.0);
  // the floor did give way (the backstop had work to do)
  EXPECT_LT(low, 0.2 * amin);
}

// The deck's default floor, 5000 N/m (50 k1), holds the wedged grain by itself, with its centre
// above half its radius (measured: 0.8 a_min), where a floor as soft as a grain (floor_k 0: k1)
// lets it through (the first test); 2 kp = 1000 N/m still lets it sink to 0.3 a_min.
TEST(FloorBackstop, TheDefaultStiffFloorHoldsTheSweptGrain)
{
  const auto run = sweep("stiff-floor", "");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const double amin = value_of(run, "AMIN"); // m
  EXPECT_GT(lowest_centre(run), 0.5 * amin);
  const auto bad = sweep("bad-floor", "", "-var floor_k -1");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_TRUE(bad.contains("floor_k = -1 must be >= 0")) << bad.output;
}
