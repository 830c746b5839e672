// Per-contact history survives restarts, MPI decompositions and neighbour rebuilds.
//
// A small plastically compacted packing (strong gravity, kp = 2 k1 so that histories matter) is
// made once; the tests continue it under shear in different ways and compare atom by atom.
#include "lmp_process.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace splitbottom::test;

namespace {

const std::string setup = R"deck(
plugin load ${plugin}
units si
atom_style sphere
atom_modify map array
boundary p p f
newton ${newton}
comm_modify vel yes
)deck";

const std::string model = R"deck(
neighbor 0.0003 bin
neigh_modify every 1 delay 0 check yes
fix floor all wall/gran granular hooke 100 0.002 damping velocity tangential linear_history 28.57 0.25 0.3 zplane 0 NULL
fix g all gravity 98.1 vector 0 0 -1
fix int all nve/sphere
compute pl all pair/local p13 p14 p15
thermo 500
)deck";

const std::string make_packing = setup + R"deck(
region box block 0 0.0154 0 0.0154 0 0.03
create_box 1 box
lattice sc 0.0022
region fill block 0 0.0154 0 0.0154 0.001 0.02 units box
create_atoms 1 region fill
variable d atom 0.0016+0.0005*((id*0.6180339887)-floor(id*0.6180339887))
set type 1 diameter v_d
set type 1 density 2000
pair_style granular ${cut}
pair_coeff * * luding 100 0.002 200 50 0.05 damping velocity tangential ${tangential}
timestep 2e-5
)deck" + model + R"deck(
run 3000
write_restart packing.restart
)deck";

// continues the packing from its restart file under shear; dumps forces and contacts
std::string continue_deck(const std::string &restart, int steps, const std::string &extra = "")
{
  return setup + "read_restart " + restart + "\n" + extra + model + R"deck(
velocity all ramp vx 0 0.05 z 0 0.02 sum yes
dump f all custom )deck" +
         std::to_string(steps) + R"deck( forces.dump id x y z fx fy fz tqx tqy tqz
dump_modify f sort id format float %.17g
dump c all local )deck" +
         std::to_string(steps) + R"deck( contacts.dump c_pl[*]
dump_modify c format float %.17g
run )deck" +
         std::to_string(steps) + "\n";
}

const std::string spring = "linear_history 28.57 0.25 0.3";
const std::string viscous = "linear_nohistory 0.25 0.3";

std::string vars(const std::string &newton, const std::string &cut,
                 const std::string &tangential = spring)
{
  return "-var plugin " SPLITBOTTOM_PLUGIN_PATH " -var newton " + newton + " -var cut '" + cut +
         "' -var tangential '" + tangential + "'";
}

class History : public ::testing::Test {
 protected:
  static void SetUpTestSuite()
  {
    for (const char *cut : {"", "0.0025"}) {
      auto run = run_lmp(std::string("packing") + (*cut ? "-cut" : ""), make_packing, 1, "",
                         vars("on", cut));
      ASSERT_EQ(run.exit_code, 0) << run.output;
      packing(cut) = run.dir / "packing.restart";
    }
    // the tangential model sets the history layout, so the viscous one has its own packing
    auto run = run_lmp("packing-viscous", make_packing, 1, "", vars("on", "", viscous));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    packing("", viscous) = run.dir / "packing.restart";
  }

  static std::filesystem::path &packing(const std::string &cut,
                                        const std::string &tangential = spring)
  {
    static std::filesystem::path auto_cut, global_cut, auto_cut_viscous;
    if (tangential == viscous) return auto_cut_viscous;
    return cut.empty() ? auto_cut : global_cut;
  }

  static LmpRun continued(const std::string &name, int nproc, const std::string &newton,
                          const std::string &cut = "", int steps = 200,
                          const std::string &extra = "", const std::string &tangential = spring)
  {
    auto run = run_lmp(name, continue_deck(packing(cut, tangential).string(), steps, extra), nproc,
                       "", vars(newton, cut, tangential));
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return run;
  }
};

} // namespace

TEST_F(History, PackingHasPlasticAndAdhesiveContacts)
{
  auto run = continued("branches", 1, "on", "", 1);
  const auto contacts = last_dump_frame(run.dir / "contacts.dump");
  int counts[5] = {0, 0, 0, 0, 0};
  for (const auto &c : contacts) counts[static_cast<int>(c[0])]++;
  // the tests below are only meaningful if histories matter
  EXPECT_GT(counts[1] + counts[2] + counts[3] + counts[4], 300);
  EXPECT_GT(counts[2], 50) << "few contacts on un/reloading branches";

  for (const auto &c : contacts) EXPECT_GE(c[1], 0.0) << "negative maximum overlap";
}

TEST_F(History, OneAndTwoRanksGiveTheSameForces)
{
  auto serial = continued("np1", 1, "on");
  auto parallel = continued("np2", 2, "on");
  const auto a = last_dump_frame(serial.dir / "forces.dump");
  const auto b = last_dump_frame(parallel.dir / "forces.dump");
  ASSERT_GT(a.size(), 300u);
  EXPECT_LT(max_rel_diff(a, b, 1, 4), 1e-12) << "positions";
  EXPECT_LT(max_rel_diff(a, b, 4, 7), 1e-8) << "forces";
  EXPECT_LT(max_rel_diff(a, b, 7, 10), 1e-8) << "torques";
}

// a cluster runs more ranks than this machine has cores: oversubscribed, 4 and 8 ranks (2 x 2 x 1
// and 2 x 2 x 2 sub-domains, so histories cross every face) must give the serial forces, for
// both tangential models the campaign runs
TEST_F(History, FourAndEightRanksGiveTheSameForces)
{
  for (const auto &tangential : {spring, viscous}) {
    const std::string tag = tangential == spring ? "spring" : "viscous";
    auto serial = continued("np1-" + tag, 1, "on", "", 200, "", tangential);
    const auto a = last_dump_frame(serial.dir / "forces.dump");
    ASSERT_GT(a.size(), 300u);
    for (int np : {4, 8}) {
      // processors must precede the box that read_restart makes
      auto parallel = run_lmp("np" + std::to_string(np) + "-" + tag,
                              "processors 2 2 " + std::to_string(np / 4) + "\n" +
                                  continue_deck(packing("", tangential).string(), 200),
                              np, "", vars("on", "", tangential));
      ASSERT_EQ(parallel.exit_code, 0) << parallel.output;
      ASSERT_TRUE(parallel.contains(np == 4 ? "2 by 2 by 1 MPI processor grid"
                                            : "2 by 2 by 2 MPI processor grid"))
          << parallel.output;
      const auto b = last_dump_frame(parallel.dir / "forces.dump");
      EXPECT_LT(max_rel_diff(a, b, 1, 4), 1e-12) << "positions, " << np << " ranks, " << tag;
      EXPECT_LT(max_rel_diff(a, b, 4, 7), 1e-8) << "forces, " << np << " ranks, " << tag;
      EXPECT_LT(max_rel_diff(a, b, 7, 10), 1e-8) << "torques, " << np << " ranks, " << tag;
    }
  }
}

TEST_F(History, NewtonOffGivesTheSameForces)
{
  auto on = continued("newton-on", 2, "on");
  auto off = continued("newton-off", 2, "off");
  const auto a = last_dump_frame(on.dir / "forces.dump");
  const auto b = last_dump_frame(off.dir / "forces.dump");
  EXPECT_LT(max_rel_diff(a, b, 4, 7), 1e-8) << "forces";
}

TEST_F(History, RestartContinuesLikeAnUninterruptedRun)
{
  // LAMMPS itself does not continue bit for bit across a run boundary (the setup step re-evaluates
  // the tangential history without updating it; stock hooke shows the same), so the reference is
  // the same two runs of 100 steps in one deck, and the restart file is the only difference.
  for (const std::string cut : {"", "0.0025"}) {
    const std::string first = continue_deck(packing(cut).string(), 100);
    auto straight = run_lmp("straight" + cut, first + "run 100\n", 1, "", vars("on", cut));
    ASSERT_EQ(straight.exit_code, 0) << straight.output;
    auto part1 =
        run_lmp("part1" + cut, first + "write_restart half.restart\n", 1, "", vars("on", cut));
    ASSERT_EQ(part1.exit_code, 0) << part1.output;
    auto part2 =
        run_lmp("part2" + cut,
                setup + "read_restart " + (part1.dir / "half.restart").string() + "\n" + model +
                    "dump f all custom 100 forces.dump id x y z fx fy fz tqx tqy tqz\n"
                    "dump_modify f sort id format float %.17g\nrun 100\n",
                1, "", vars("on", cut));
    ASSERT_EQ(part2.exit_code, 0) << part2.output;

    const auto a = last_dump_frame(straight.dir / "forces.dump");
    const auto b = last_dump_frame(part2.dir / "forces.dump");
    ASSERT_GT(a.size(), 300u);
    EXPECT_LT(max_rel_diff(a, b, 1, 4), 1e-13) << "positions, cutoff '" << cut << "'";
    EXPECT_LT(max_rel_diff(a, b, 4, 7), 1e-10) << "forces, cutoff '" << cut << "'";
    EXPECT_LT(max_rel_diff(a, b, 7, 10), 1e-10) << "torques, cutoff '" << cut << "'";
    // the global cutoff came back from the restart file (0.0025 + skin 0.0003)
    if (!cut.empty())
      EXPECT_TRUE(part2.contains("master list distance cutoff = 0.0028")) << part2.output;
  }
}

// A plugin built for one CPU (CMake's LUDING_PLUGIN_MARCH) fuses multiply-adds that the generic
// path in liblammps does not: the two then agree to rounding grown over the compared steps (up to
// 1e-14 in positions and 1e-11 in forces and torques after 200 steps, measured), not bit for bit,
// and a contact at the edge of a branch may land on the other side of it.
const bool fused_build = std::string(SPLITBOTTOM_PLUGIN_MARCH) != "";
const double same_positions = fused_build ? 1e-13 : 1e-15;
const double same_forces = fused_build ? 1e-10 : 1e-13;

// the sheared packing with a smaller plastic limit (phi_f = 0.005), so that every branch of the
// law is present, 200 steps each way, on the fast kernel and on pair granular's generic path
void expect_fast_kernel_matches_generic_path(const LmpRun &fast, const LmpRun &generic)
{
  const auto a = last_dump_frame(fast.dir / "forces.dump");
  const auto b = last_dump_frame(generic.dir / "forces.dump");
  ASSERT_GT(a.size(), 300u);
  EXPECT_LT(max_rel_diff(a, b, 1, 4), same_positions) << "positions";
  EXPECT_LT(max_rel_diff(a, b, 4, 7), same_forces) << "forces";
  EXPECT_LT(max_rel_diff(a, b, 7, 10), same_forces) << "torques";
  // and the histories: branch, maximum overlap and pull-off force of every contact
  const auto ca = last_dump_frame(fast.dir / "contacts.dump");
  const auto cb = last_dump_frame(generic.dir / "contacts.dump");
  ASSERT_EQ(ca.size(), cb.size());
  int counts[5] = {0, 0, 0, 0, 0};
  for (const auto &c : cb) counts[static_cast<int>(c[0])]++;
  for (int branch = 1; branch <= 4; branch++)
    EXPECT_GT(counts[branch], 0) << "no contact on branch " << branch << " in the compared state";
  std::size_t other_branch = 0;
  for (std::size_t k = 0; k < ca.size(); k++) other_branch += ca[k][0] != cb[k][0];
  EXPECT_LE(other_branch, fused_build ? ca.size() / 100 : 0) << "contacts on another branch";
  EXPECT_LT(max_rel_diff(ca, cb, 1, 3), same_forces) << "maximum overlaps, pull-off forces";
}

std::string plastic_coeffs(const std::string &tangential)
{
  return "pair_coeff * * luding 100 0.002 200 50 0.005 damping velocity tangential " + tangential +
         "\n";
}

TEST_F(History, FastKernelMatchesTheGenericPath)
{
  const std::string plastic = plastic_coeffs(spring);
  auto fast = continued("fast", 1, "on", "", 200, plastic);
  auto generic = continued("generic", 1, "on", "", 200, plastic + "pair_style granular fast no\n");
  EXPECT_TRUE(fast.contains("specialised luding/velocity/linear_history kernel")) << fast.output;
  EXPECT_FALSE(generic.contains("specialised")) << generic.output;
  expect_fast_kernel_matches_generic_path(fast, generic);
  // a run can switch paths: generic then fast equals generic then generic (same history layout)
  const std::string first =
      continue_deck(packing("").string(), 100, "pair_style granular fast no\n");
  auto mixed =
      run_lmp("mixed", first + "pair_style granular fast yes\nrun 100\n", 1, "", vars("on", ""));
  auto plain = run_lmp("plain", first + "run 100\n", 1, "", vars("on", ""));
  ASSERT_EQ(mixed.exit_code, 0) << mixed.output;
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const auto m = last_dump_frame(mixed.dir / "forces.dump");
  const auto g = last_dump_frame(plain.dir / "forces.dump");
  EXPECT_LT(max_rel_diff(m, g, 4, 7), same_forces) << "forces after switching to the fast kernel";
}

TEST_F(History, ViscousTangentialFastKernelMatchesTheGenericPath)
{
  // linear_nohistory: a viscous tangential force capped at the Coulomb limit; mu |f_n| and
  // mu |f_n + kc delta| (luding/fn and luding) both, with mu = 0.3 (few contacts slide) and the
  // paper's 0.01 (many do), so that the kernel's two branches, below the limit and on it, are
  // both compared. The normal and tangential force of every contact count the branches.
  const std::string viscous_paper_mu = "linear_nohistory 0.25 0.01";
  const std::string forces = "compute nt all pair/local fx fy fz p1 p2 p3\n"
                             "dump nt all local 200 tangential.dump c_nt[*]\n"
                             "dump_modify nt format float %.17g\n";
  for (const std::string model : {"luding", "luding/fn"}) {
    for (const std::string &tangential : {viscous, viscous_paper_mu}) {
      const bool paper_mu = tangential == viscous_paper_mu;
      std::string plastic = plastic_coeffs(tangential);
      plastic.replace(plastic.find("luding"), 6, model);
      const std::string tag = std::string(model == "luding" ? "" : "-fn") + (paper_mu ? "-mu" : "");
      auto fast = continued("fast-viscous" + tag, 1, "on", "", 200, plastic + forces, viscous);
      auto generic = continued("generic-viscous" + tag, 1, "on", "", 200,
                               plastic + forces + "pair_style granular fast no\n", viscous);
      EXPECT_TRUE(fast.contains("specialised luding/velocity/linear_nohistory kernel"))
          << fast.output;
      EXPECT_FALSE(generic.contains("specialised")) << generic.output;
      expect_fast_kernel_matches_generic_path(fast, generic);
      if (model == "luding/fn" && paper_mu) {
        // the limit is mu |f_n| here (mu = 0.01), damping included in f_n as in the kernel
        const double mu = 0.01;
        int sliding = 0, sticking = 0;
        for (const auto &c : last_dump_frame(generic.dir / "tangential.dump")) {
          const double fn = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
          const double ft = std::sqrt(c[3] * c[3] + c[4] * c[4] + c[5] * c[5]);
          if (ft == 0.0) continue;
          (ft >= mu * fn * (1.0 - 1e-9) ? sliding : sticking)++;
        }
        EXPECT_GT(sliding, 10) << "few contacts on the Coulomb limit";
        EXPECT_GT(sticking, 10) << "few contacts below the Coulomb limit";
      }
    }
  }
}
