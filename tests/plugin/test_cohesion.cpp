// Physical sanity check: a plastically compacted packing with adhesion hangs from a floor when
// gravity is turned upwards, where the same packing without adhesion falls away freely.
#include "lmp_process.hpp"

#include <gtest/gtest.h>

using namespace splitbottom::test;

namespace {

const std::string deck = R"deck(
plugin load ${plugin}
units si
atom_style sphere
atom_modify map array
boundary p p m
comm_modify vel yes
region box block 0 0.0154 0 0.0154 0 0.03
create_box 2 box
lattice sc 0.0022
region floor block 0 0.0154 0 0.0154 0 0.0011 units box
create_atoms 2 region floor
region fill block 0 0.0154 0 0.0154 0.0021 0.015 units box
create_atoms 1 region fill
group mobile type 1
variable d atom 0.0016+0.0005*((id*0.6180339887)-floor(id*0.6180339887))
set type 1 diameter v_d
set type 2 diameter 0.0022
set type * density 2000
pair_style granular
pair_coeff * * luding 100 0.002 200 ${kc} 0.05 damping velocity tangential linear_history 28.57 0.25 0.3
neighbor 0.0003 bin
timestep 2e-5
fix int mobile nve/sphere
# compact under 20 g, so that contacts deform plastically, then unload slowly: a sudden release
# of the stored elastic energy would throw the packing off the floor
fix g mobile gravity 196.2 vector 0 0 -1
fix calm mobile viscous 2e-4
thermo 1000
run 4000
unfix g
variable gramp equal 196.2*(1-elapsed/6000)
fix g mobile gravity v_gramp vector 0 0 -1
run 6000
unfix g
unfix calm
velocity mobile set 0 0 0
variable z0 equal xcm(mobile,z)
print "Z_BEFORE $(v_z0:%.10e)"
# 0.05 s with 1 g pulling away from the floor
fix g mobile gravity 9.81 vector 0 0 1
run 2500
print "Z_AFTER $(xcm(mobile,z):%.10e)"
)deck";

double lift(const std::string &kc)
{
  auto run =
      run_lmp("hang-kc" + kc, deck, 1, "", "-var plugin " SPLITBOTTOM_PLUGIN_PATH " -var kc " + kc);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return value_of(run, "Z_AFTER") - value_of(run, "Z_BEFORE");
}

} // namespace

TEST(Cohesion, AdhesivePackingHangsWhereNonAdhesiveOneFalls)
{
  const double free_fall = 0.5 * 9.81 * 0.05 * 0.05; // m, in 0.05 s
  const double without = lift("0");
  const double with = lift("50");
  EXPECT_GT(without, 0.8 * free_fall) << "kc = 0 should fall away freely";
  EXPECT_LT(with, 0.02 * free_fall) << "kc = 50 should hang from the floor";
  EXPECT_GT(with, -1e-4);
}
