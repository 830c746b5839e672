// The tiny split-bottom scene end to end (inputs/run-scene --scene tiny, 2 ranks, about a minute),
// and the decks' checks of bad knobs.
#include "lmp_process.hpp"

#include <splitbottom/contacts/plane_balance.hpp>
#include <splitbottom/fields/axisymmetric_fields.hpp>
#include <splitbottom/fields/stress_field.hpp>
#include <splitbottom/io/chunk_io.hpp>
#include <splitbottom/io/contact_sample.hpp>
#include <splitbottom/io/run_info.hpp>
#include <splitbottom/io/run_snapshots.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <regex>

using namespace splitbottom::test;
namespace fs = std::filesystem;

namespace {

const std::string decks = SPLITBOTTOM_SOURCE_DIR "/inputs/split-bottom";

struct Grain {
  int type;
  double x, y, z;
};

// id -> grain, from a particles dump (columns id type radius mass x y z ...)
std::map<int, Grain> grains(const fs::path &dump)
{
  std::map<int, Grain> out;
  for (const auto &row : last_dump_frame(dump))
    out[static_cast<int>(row[0])] = {static_cast<int>(row[1]), row[4], row[5], row[6]};
  return out;
}

// the output of the ctest fixture tiny_scene_run (run-tiny-scene.sh)
class TinyScene : public ::testing::Test {
 protected:
  void SetUp() override
  {
    if (!fs::exists(run() / "scene.env"))
      FAIL() << "no tiny scene output in " << run() << ": run the fixture tiny_scene_run first";
  }
  static fs::path run() { return fs::path(SPLITBOTTOM_TINY_SCENE_DIR) / "tiny" / "kc0"; }
  static std::string screen()
  {
    std::ifstream in(run() / "screen.txt");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
};

// The packing the fixture tiny_scene_run made (empty when there is none).
fs::path fixture_packing()
{
  fs::path packing;
  for (const auto &e : fs::directory_iterator(fs::path(SPLITBOTTOM_TINY_SCENE_DIR) / "packings"))
    if (e.path().extension() == ".restart") packing = e.path();
  return packing;
}

// A short cohesive shear (kc = 20 N/m) of the fixture's packing with run-scene: the run folder.
fs::path shear_tiny_packing(const fs::path &out, int np, double angle, const std::string &knobs)
{
  const fs::path packing = fixture_packing();
  EXPECT_FALSE(packing.empty()) << "no packing of the fixture";
  const std::string a = std::to_string(angle);
  const std::string cmd = "env LMP=" SPLITBOTTOM_LMP " LAMMPS_PLUGIN_PATH=" SPLITBOTTOM_PLUGIN_DIR
                          " MPIEXEC=" SPLITBOTTOM_MPIEXEC " " SPLITBOTTOM_SOURCE_DIR
                          "/inputs/run-scene --scene tiny --kc 20 --np " +
                          std::to_string(np) + " --var angle=" + a + " --var snapshot_every=" + a +
                          " --var restart_every=0 " + knobs + " --packing '" + packing.string() +
                          "' --out '" + out.string() + "' > '" + out.string() + ".txt' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return out / "tiny" / "kc20";
}

} // namespace

TEST_F(TinyScene, RunsToTheEndWithoutLosingGrains)
{
  const std::string log = screen();
  EXPECT_EQ(log.find("Lost atoms"), std::string::npos);
  EXPECT_NE(log.find("Total wall time"), std::string::npos);
  EXPECT_TRUE(fs::exists(run() / "shear.restart"));
}

TEST_F(TinyScene, GlueAndMobileGrainsBehave)
{
  const std::string log = screen();
  const double rot = number_after(log, "rot"), dt = number_after(log, "dt");
  const double nsteps = number_after(log, "steps for");
  ASSERT_TRUE(std::isfinite(rot) && std::isfinite(dt));
  (void)nsteps;

  // the first and the last snapshot
  std::vector<fs::path> dumps;
  for (const auto &e : fs::directory_iterator(run()))
    if (e.path().filename().string().rfind("particles.", 0) == 0) dumps.push_back(e.path());
  ASSERT_GE(dumps.size(), 2u);
  auto step_of = [](const fs::path &p) {
    return std::stol(p.stem().extension().string().substr(1));
  };
  std::sort(dumps.begin(), dumps.end(), [&](auto &a, auto &b) { return step_of(a) < step_of(b); });
  const auto first = grains(dumps.front()), last = grains(dumps.back());
  const double t = step_of(dumps.back()) * dt;
  ASSERT_GT(t, 0.0);

  const double c = std::cos(rot * t), s = std::sin(rot * t);
  int mobile0 = 0, mobile1 = 0, rotating = 0, resting = 0;
  for (const auto &[id, g] : first) mobile0 += g.type == 1;
  for (const auto &[id, g] : last) {
    mobile1 += g.type == 1;
    const Grain &g0 = first.at(id);
    EXPECT_EQ(g.type, g0.type) << "grain " << id << " changed type";
    if (g.type == 2) { // at rest: exactly where it was
      resting++;
      EXPECT_EQ(g.x, g0.x);
      EXPECT_EQ(g.y, g0.y);
      EXPECT_EQ(g.z, g0.z);
    } else if (g.type == 3) { // rigid rotation about z by rot * t
      rotating++;
      EXPECT_NEAR(g.x, c * g0.x - s * g0.y, 1e-9) << "grain " << id;
      EXPECT_NEAR(g.y, s * g0.x + c * g0.y, 1e-9) << "grain " << id;
      EXPECT_NEAR(g.z, g0.z, 1e-12) << "grain " << id;
    }
  }
  EXPECT_EQ(first.size(), last.size());
  EXPECT_EQ(mobile0, mobile1);
  EXPECT_GT(mobile1, 1000);
  EXPECT_GT(resting, 100);
  EXPECT_GT(rotating, 100);
}

// The deck's time step comes from the plugin's t_c for the lightest grain the fill can make
// (timestep.lmp, luding/collision_time with m_min); the pair style reports t_c again for the
// lightest grain present. The report's t_c is at least the deck's (no grain is lighter than the
// lightest possible) and within a few per cent of it (the fill's smallest grain is close to a_min).
TEST_F(TinyScene, DeckAndPluginAgreeOnTheCollisionTime)
{
  const std::string log = screen();
  const auto shear = splitbottom::read_shear_line(run());
  ASSERT_TRUE(shear.tc_over_dt) << shear.text;
  const double deck = *shear.tc_over_dt, plugin = number_after(log, "dt = t_c/");
  ASSERT_TRUE(std::isfinite(plugin)) << log;
  EXPECT_GE(plugin, deck * (1 - 1e-9));
  EXPECT_LT(plugin, deck * 1.05);
}

TEST_F(TinyScene, SurfaceSpinsUpAcrossTheSplit)
{
  const std::string log = screen();
  const double rot = number_after(log, "rot"), dt = number_after(log, "dt");
  const double scale = 0.25, Ri = 0.0147 * scale, Rs = 0.085 * scale, Ro = 0.11 * scale;

  const auto chunks = splitbottom::read_chunk_file(run() / "omega_rz.txt");
  splitbottom::FieldOptions options;
  options.rotation_rate_rad_per_s = rot;
  options.timestep_s = dt;
  options.skip_time_s = 0.1 / rot; // the profile forms within 0.1 rad
  const auto fields = splitbottom::average_fields(chunks, options);
  ASSERT_TRUE(fields.filling_height.ok()) << fields.filling_height.reason;
  const double H = fields.filling_height.H_m;
  EXPECT_GT(H, 0.8 * 0.0365 * scale);
  EXPECT_LT(H, 1.2 * 0.0365 * scale);

  // surface rows: the two occupied bins below H, averaged over a band of radii at each end
  double inner = 0, outer = 0, mid_lo = 0, mid_hi = 0;
  int n_inner = 0, n_outer = 0, n_lo = 0, n_hi = 0;
  for (const auto &b : fields.bins) {
    if (b.z_m > H || b.z_m < H - 3.0 * 0.0011) continue;
    if (b.r_m < Ri + 0.003) inner += b.omega, n_inner++;
    if (b.r_m > Ro - 0.003) outer += b.omega, n_outer++;
    if (b.r_m > Ri + 0.003 && b.r_m < 0.5 * (Ri + Rs)) mid_lo += b.omega, n_lo++;
    if (b.r_m > Rs && b.r_m < Ro - 0.003) mid_hi += b.omega, n_hi++;
  }
  ASSERT_GT(n_inner * n_outer * n_lo * n_hi, 0);
  inner /= n_inner, outer /= n_outer, mid_lo /= n_lo, mid_hi /= n_hi;
  EXPECT_LT(inner, 0.2) << "omega/rot near the inner wall";
  EXPECT_GT(outer, 0.8) << "omega/rot near the outer wall";
  // the step lies between Ri and Rs: low on the inner half, high beyond the split
  EXPECT_LT(mid_lo, 0.5);
  EXPECT_GT(mid_hi, 0.5);
}

// Momentum balance on the run's own contacts: halfway up, the coarse-grained sigma_zz carries the
// weight of the grains above (less what the walls hold by friction), and the flow is quasi-static
// (kinetic stress a small part of the pressure).
TEST_F(TinyScene, StressFieldCarriesTheWeight)
{
  const auto info = splitbottom::read_run_info(run());
  const splitbottom::RunSnapshots snapshots(run());
  std::vector<splitbottom::ParticleFrame> frames;
  std::vector<splitbottom::ContactSet> contacts;
  const auto particle_steps = snapshots.particle_steps();
  for (const auto step : snapshots.contact_steps()) {
    if (step == 0 || !std::binary_search(particle_steps.begin(), particle_steps.end(), step))
      continue;
    frames.push_back(snapshots.particles(step));
    contacts.push_back(splitbottom::make_contact_set(snapshots.contacts(step), frames.back()));
  }
  ASSERT_GE(frames.size(), 2u);
  double a = 0.0, z_top = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < frames.back().size(); ++i)
    if (frames.back().type[i] == 1) {
      a += frames.back().radius_m[i];
      z_top = std::max(z_top, frames.back().z_m[i]);
      ++n;
    }
  a /= static_cast<double>(n);
  splitbottom::StressFieldOptions options;
  auto &o = options.grid;
  o.r_min_m = info.cell.inner_radius_m;
  o.r_max_m = info.cell.outer_radius_m;
  o.n_r = static_cast<std::size_t>(std::round((o.r_max_m - o.r_min_m) / a));
  o.n_z = static_cast<std::size_t>(std::ceil((z_top + 2 * a) / a));
  o.z_max_m = static_cast<double>(o.n_z) * a;
  o.width_m = a;
  o.fine_cell_m = a / 4;
  const auto field = splitbottom::coarse_grain_stress(frames, contacts, options);
  const auto layers = splitbottom::layer_means(field, 9.81);
  const double H = info.cell.nominal_filling_height_m;
  const auto mid = *std::min_element(layers.begin(), layers.end(), [&](auto &x, auto &y) {
    return std::abs(x.z_m - 0.5 * H) < std::abs(y.z_m - 0.5 * H);
  });
  // measured 1.002 (tiny), 1.03-1.04 at half scale
  EXPECT_GT(mid.sigma_zz_Pa, 0.9 * mid.weight_above_Pa);
  EXPECT_LT(mid.sigma_zz_Pa, 1.1 * mid.weight_above_Pa);
  EXPECT_LT(mid.kinetic_pressure_Pa, 0.02 * mid.pressure_Pa);

  // The same plane exactly: the contacts across it and the glued walls hold the weight (a force
  // on the wrong grain of a pair would turn the contacts' share negative). Measured 0.9989.
  const auto b = splitbottom::plane_balance(frames, contacts, mid.z_m, 9.81);
  EXPECT_NEAR(b.ratio(), 1.0, 0.01);
  EXPECT_GT(b.across_N, 0.9 * b.weight_N);
}

// The decks on a cluster's rank counts, oversubscribed here: a short cohesive shear of the tiny
// scene's packing (walls moving, glued grains, floor backstop, per-contact histories crossing
// sub-domains) on 2, 4 and 8 ranks ends where the serial run ends.
TEST_F(TinyScene, TwoFourAndEightRanksShearLikeOne)
{
  const fs::path work = scratch_dir("ranks");
  auto shear = [&](int np, const std::string &knobs = "") {
    const fs::path out = work / ("np" + std::to_string(np) + "-" + std::to_string(knobs.size()));
    const fs::path run = shear_tiny_packing(out, np, 0.004, knobs);
    std::vector<fs::path> dumps;
    for (const auto &e : fs::directory_iterator(run))
      if (e.path().filename().string().rfind("particles.", 0) == 0) dumps.push_back(e.path());
    std::sort(dumps.begin(), dumps.end());
    EXPECT_FALSE(dumps.empty()) << "no snapshot in " << out;
    return dumps.empty() ? std::vector<std::vector<double>>{} : last_dump_frame(dumps.back());
  };
  // columns id type radius mass x y z vx vy vz omegax omegay omegaz, sorted by id
  const auto serial = shear(1);
  ASSERT_GT(serial.size(), 500u);
  // 9: 8 ranks whose grid cuts are shifted to balance the atoms every 100 steps; 10: 8 slabs
  // balanced so
  for (int run : {2, 4, 8, 9, 10}) {
    const int np = std::min(run, 8);
    const auto parallel = shear(np, run == 9    ? "--var balance=100"
                                    : run == 10 ? "--var balance=100 --var decomposition=slabs"
                                                : "");
    const std::string ranks = std::to_string(np) + (run == 9    ? " balanced ranks"
                                                    : run == 10 ? " balanced slabs"
                                                                : " ranks");
    ASSERT_EQ(parallel.size(), serial.size()) << ranks;
    EXPECT_EQ(max_rel_diff(serial, parallel, 0, 1), 0.0) << "ids, " << ranks;
    std::cout << ranks << " against 1: positions " << max_rel_diff(serial, parallel, 4, 7)
              << ", velocities " << max_rel_diff(serial, parallel, 7, 10) << ", spins "
              << max_rel_diff(serial, parallel, 10, 13) << "\n";
    // the dumps hold 10 digits; round-off of the force sums grows little in a few hundred steps
    EXPECT_LT(max_rel_diff(serial, parallel, 4, 7), 1e-9) << "positions, " << ranks;
    EXPECT_LT(max_rel_diff(serial, parallel, 7, 10), 1e-8) << "velocities, " << ranks;
    EXPECT_LT(max_rel_diff(serial, parallel, 10, 13), 1e-8) << "spins, " << ranks;
  }
}

// The shear's shortcuts, all on by default: pairs of two glued grains leave the neighbour list
// (exclude_glued: the force between them acts on nothing), the walls act on a group of the
// grains near them renewed every 10 steps (wall_every), not on every mobile grain, and the
// velocity profile samples about 100 times per block instead of every 10 steps (profile_nevery).
// Every mobile grain moves exactly as without them, and the contact dump no longer holds glued
// pairs.
TEST_F(TinyScene, ShortcutsMoveNoGrain)
{
  const fs::path work = scratch_dir("shortcuts");
  auto shear = [&](int shortcuts) {
    return shear_tiny_packing(work / ("shortcuts" + std::to_string(shortcuts)), 2, 0.02,
                              shortcuts ? ""
                                        : "--var exclude_glued=0 --var wall_every=0 "
                                          "--var profile_nevery=10");
  };
  const fs::path kept = shear(0), left_out = shear(1);
  {
    std::ifstream in(left_out / "log.0.lammps");
    const std::string log{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    EXPECT_NE(log.find("dynamic mobile region near_bot"), std::string::npos); // the shortcut ran
    EXPECT_EQ(log.find("ave/chunk 10 "), std::string::npos); // the profile's sparse samples
  }
  {
    std::ifstream in(kept / "log.0.lammps");
    const std::string log{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    EXPECT_NE(log.find("ave/chunk 10 "), std::string::npos); // every 10 steps
  }
  std::vector<std::string> dumps;
  for (const auto &e : fs::directory_iterator(kept))
    if (e.path().filename().string().rfind("particles.", 0) == 0)
      dumps.push_back(e.path().filename().string());
  std::sort(dumps.begin(), dumps.end()); // particles.0.dump, then the one at 0.02 rad
  ASSERT_EQ(dumps.size(), 2u);
  for (const auto &name : dumps) {
    const auto a = last_dump_frame(kept / name), b = last_dump_frame(left_out / name);
    ASSERT_EQ(a.size(), b.size()) << name;
    ASSERT_GT(a.size(), 500u);
    // positions, velocities and spins to every digit the dump holds
    EXPECT_EQ(max_rel_diff(a, b, 0, 13), 0.0) << name;
  }
  // glued-glued pairs in the last contact dump: some when kept, none when left out
  auto glued_pairs = [&](const fs::path &dir) {
    std::string last;
    for (const auto &e : fs::directory_iterator(dir))
      if (e.path().filename().string().rfind("contacts.", 0) == 0 &&
          e.path().filename().string() != "contacts.0.dump")
        last = e.path().string();
    std::map<int, int> type;
    for (const auto &row : last_dump_frame(dir / dumps.back()))
      type[static_cast<int>(row[0])] = static_cast<int>(row[1]);
    int n = 0;
    for (const auto &row : last_dump_frame(last))
      n += type[static_cast<int>(row[0])] != 1 && type[static_cast<int>(row[1])] != 1;
    return n;
  };
  EXPECT_GT(glued_pairs(kept), 100);
  EXPECT_EQ(glued_pairs(left_out), 0);
}

TEST(SceneDecks, BadKnobsStopBeforeRunning)
{
  const std::string args = "-var deckdir " + decks + " -var plugin none";
  auto fill = [&](const std::string &name, const std::string &knobs) {
    return run_lmp(name, "include " + decks + "/in.fill\n", 1,
                   "LAMMPS_PLUGIN_PATH=" SPLITBOTTOM_PLUGIN_DIR, args + " " + knobs);
  };
  // each bad knob, and what the message names
  const std::vector<std::array<std::string, 3>> cases = {
      {"bad-kc", "-var kc -5", "kc = -5 must be >= 0"},
      {"bad-scale", "-var scale 0.05", "scale = 0.05 leaves Ro - Ri"},
      {"bad-count", "-var n_mobile -3", "n_mobile = -3 must be a whole number >= 0"},
      {"bad-drag", "-var settle_drag -1", "settle_drag = -1 must be >= 0"},
      {"bad-fill-dt", "-var fill_dt_frac 0.5", "fill_dt_frac = 0.5 must be > 1"},
      {"bad-fill-damping", "-var fill_damping -2", "fill_damping = -2 must be > 0"},
      {"bad-drop", "-var drop_time 0", "drop_time = 0 must be > 0"},
      {"bad-drop-skin", "-var drop_skin -1", "drop_skin = -1 must be > 0"},
      {"bad-excess", "-var fill_excess 0.9", "fill_excess = 0.9 must be > 1"},
      {"bad-settle-tol", "-var settle_tol 0", "settle_tol = 0 must be > 0"},
      {"bad-cut-tol", "-var cut_tol 1e-4", "cut_tol = 1e-4 must be >= settle_tol"},
      {"bad-fill-walls", "-var wall_every 2.5", "wall_every = 2.5 must be a whole number >= 0"},
      {"bad-glue-gap", "-var glue_gap 0", "glue_gap = 0 must be > 0"},
      {"bad-split-gap", "-var split_gap -1", "split_gap = -1 must be >= 0"},
      {"bad-glue-keep", "-var glue_keep 0", "glue_keep = 0 must be in (0, 1]"},
      {"wide-split-gap", "-var scale 0.25 -var split_gap 3", "split_gap = 3 leaves less than"},
      {"bad-depth", "-var H0 0.05", "deep_ok 1"},
  };
  for (const auto &[name, knobs, message] : cases) {
    const auto run = fill(name, knobs);
    EXPECT_NE(run.exit_code, 0) << name;
    EXPECT_TRUE(run.contains(message)) << name << ": " << run.output;
    // nothing was created: the checks come before the box
    EXPECT_EQ(run.output.find("Created orthogonal box"), std::string::npos) << name;
    EXPECT_FALSE(fs::exists(run.dir / "packing.restart")) << name;
  }
}

// The fill's walls act on the grains near them (walls.lmp, wall_every), through the drop at up
// to a metre per second as well as the settling: a short fill of the tiny cell (the drop, then
// 0.01 s of each settling) writes the same packing, byte for byte, as with the walls on every
// grain at every step.
TEST(SceneDecks, FillWallsOnNearGrainsMakeTheSamePacking)
{
  auto fill = [&](const std::string &name, int wall_every) {
    return run_lmp(name, "include " + decks + "/in.fill\n", 1,
                   "LAMMPS_PLUGIN_PATH=" SPLITBOTTOM_PLUGIN_DIR,
                   "-var deckdir " + decks + " -var scale 0.25 -var seed 3 -var settle_max 0.01" +
                       " -var packing p.restart -var wall_every " + std::to_string(wall_every));
  };
  const auto all = fill("fill-walls-all", 0);
  const auto near = fill("fill-walls-near", 10);
  ASSERT_EQ(all.exit_code, 0) << all.output;
  ASSERT_EQ(near.exit_code, 0) << near.output;
  auto bytes = [](const fs::path &file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string a = bytes(all.dir / "p.restart"), b = bytes(near.dir / "p.restart");
  ASSERT_GT(a.size(), 100000u) << "no packing written";
  EXPECT_TRUE(a == b) << "the packings differ";
  // the drop did happen: the grains were still moving when the short settling ended
  EXPECT_TRUE(near.contains("not settled after 0.01 s")) << near.output;
}

// A bad knob of the shear stops it before its first step, and the message names the value.
TEST(SceneDecks, BadShearKnobStopsTheShear)
{
  const fs::path packing = fixture_packing();
  ASSERT_FALSE(packing.empty()) << "no packing of the fixture";
  const std::vector<std::array<std::string, 3>> cases = {
      {"bad-profile-nevery", "-var profile_nevery -2",
       "profile_nevery = -2 must be a whole number"},
      {"long-profile-nevery", "-var profile_nevery 100000000", "exceeds the profile block"},
      {"bad-wall-every", "-var wall_every -1", "wall_every = -1 must be a whole number >= 0"},
      {"bad-wall-reach", "-var wall_reach 1", "wall_reach = 1 must be > 1"},
      {"bad-skin", "-var skin 0", "skin = 0 must be > 0"},
  };
  for (const auto &[name, knobs, message] : cases) {
    const auto run = run_lmp(name, "include " + decks + "/in.shear\n", 1,
                             "LAMMPS_PLUGIN_PATH=" SPLITBOTTOM_PLUGIN_DIR,
                             "-var deckdir " + decks + " -var packing '" + packing.string() +
                                 "' -var scale 0.25 -var kc 0 " + knobs);
    EXPECT_NE(run.exit_code, 0) << name;
    EXPECT_TRUE(run.contains(message)) << name << ": " << run.output;
    EXPECT_EQ(run.output.find("Setting up Verlet run"), std::string::npos) << name;
  }
}

// The fill's cut to a grain count (cut-to-count.lmp), on grains scattered at random in the ring:
// the cut leaves exactly n_mobile of the grains the glue will not take below it, and the lowest
// such height; a count the packing cannot give stops with an error naming it.
TEST(SceneDecks, CutToCountLeavesTheRequestedMobileGrains)
{
  auto cut = [&](const std::string &name, int n_mobile) {
    const std::string deck = "include " + decks + R"deck(/parameters.lmp
units si
atom_style sphere
boundary f f fm
region box block -0.12 0.12 -0.12 0.12 0 0.05 units box
create_box 3 box
region ring cylinder z 0 0 0.105 0.0 0.04 units box
create_atoms 1 random 3000 12345 ring
set group all diameter 0.002
variable gap equal 0.2*${a0}
variable glue_static atom (z-radius)<${gap}
variable glue_rot atom 0
include )deck" + decks + R"deck(/cut-to-count.lmp
region kept block INF INF INF INF INF ${zcut} units box
region lower block INF INF INF INF INF $(v_zcut*(1.0-1e-6)) units box
variable free atom !v_glue_static
group free variable free
print "KEPT $(count(free,kept)) BELOW $(count(free,lower)) GLUED $(count(all)-count(free))"
)deck";
    return run_lmp(name, deck, 1, "",
                   "-var deckdir " + decks + " -var n_mobile " + std::to_string(n_mobile));
  };
  for (const int n : {1, 777, 2500}) {
    const auto run = cut("cut-" + std::to_string(n), n);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    std::smatch m;
    ASSERT_TRUE(
        std::regex_search(run.output, m, std::regex(R"(KEPT (\d+) BELOW (\d+) GLUED (\d+))")))
        << run.output;
    EXPECT_EQ(std::stoi(m[1]), n);
    EXPECT_LT(std::stoi(m[2]), n); // a little lower holds fewer: the cut is the lowest one
    EXPECT_GT(std::stoi(m[3]), 0); // the glued grains are not counted
  }
  const auto too_many = cut("cut-too-many", 3000);
  EXPECT_NE(too_many.exit_code, 0);
  EXPECT_TRUE(too_many.contains("n_mobile = 3000 exceeds the")) << too_many.output;
}

// in.reglue glues the fixture's packing again by glue.lmp's rule: with split_gap = 0 exactly as the
// fill did, the contacts' histories kept (the same forces); with split_gap = 1 a strip of floor one
// largest diameter wide stays free at Rs, and only the bottom grains that reach into it are let go;
// with glue_keep = 0.355 about that fraction of the glued grains stays glued, on the bottom and on
// both cylinders alike, and the rest become mobile; no grain moves. A packing of another scale
// stops with an error naming it, and writes nothing.
TEST(SceneDecks, ReglueLeavesTheFloorFreeAtTheSplit)
{
  const fs::path packing = fixture_packing();
  ASSERT_FALSE(packing.empty()) << "no packing of the fixture";
  const std::string env = "LAMMPS_PLUGIN_PATH=" SPLITBOTTOM_PLUGIN_DIR;
  auto reglue = [&](const std::string &name, const std::string &knobs) {
    return run_lmp(name, "include " + decks + "/in.reglue\n", 1, env,
                   "-var deckdir " + decks + " -var packing_in '" + packing.string() +
                       "' -var packing rg.restart " + knobs);
  };
  // id -> {type, r, z, radius} of a packing, and the cell's a_max and Rs
  struct Row {
    int type;
    double r, z, radius, x, y, fx, fy, fz;
  };
  double amax = 0, Rs = 0;
  auto read = [&](const std::string &name, const fs::path &restart) {
    const auto run = run_lmp(name,
                             "include " + decks + R"deck(/parameters.lmp
read_restart )deck" + restart.string() +
                                 R"deck(
print "CELL ${amax} ${Rs}"
comm_modify vel yes
neighbor 0.0002 bin
run 0 post no
write_dump all custom atoms.dump id type x y z radius fx fy fz modify format float %.17g
)deck",
                             1, env, "-var deckdir " + decks + " -var scale 0.25");
    EXPECT_EQ(run.exit_code, 0) << run.output;
    std::smatch m;
    EXPECT_TRUE(std::regex_search(run.output, m, std::regex(R"(CELL (\S+) (\S+))"))) << run.output;
    amax = std::stod(m[1]);
    Rs = std::stod(m[2]);
    std::map<int, Row> rows;
    for (const auto &c : last_dump_frame(run.dir / "atoms.dump"))
      rows[static_cast<int>(c[0])] = {
          static_cast<int>(c[1]), std::hypot(c[2], c[3]), c[4], c[5], c[2], c[3], c[6], c[7], c[8]};
    return rows;
  };
  auto glued = [](const std::string &output, const std::string &what) {
    std::smatch m;
    EXPECT_TRUE(
        std::regex_search(output, m, std::regex(what + R"(: static (\d+), rotating (\d+))")))
        << output;
    return std::make_pair(std::stoi(m[1]), std::stoi(m[2]));
  };

  const auto same = reglue("reglue-0", "-var scale 0.25 -var split_gap 0");
  ASSERT_EQ(same.exit_code, 0) << same.output;
  EXPECT_EQ(glued(same.output, "BEFORE"), glued(same.output, "GLUED"));
  const auto strip = reglue("reglue-1", "-var scale 0.25 -var split_gap 1");
  ASSERT_EQ(strip.exit_code, 0) << strip.output;

  const auto before = read("reglue-read-fill", packing);
  const auto rows0 = read("reglue-read-0", same.dir / "rg.restart");
  const auto rows1 = read("reglue-read-1", strip.dir / "rg.restart");
  ASSERT_GT(before.size(), 1000u);
  ASSERT_EQ(rows0.size(), before.size());
  ASSERT_EQ(rows1.size(), before.size());
  double static_outer = -1, rotating_inner = 1;
  int freed = 0;
  for (const auto &[id, g] : before) {
    const Row &a = rows0.at(id), &b = rows1.at(id);
    EXPECT_EQ(a.type, g.type) << "grain " << id << ": split_gap 0 is the fill's rule";
    // the contacts' histories came along: the same forces as on the fill's packing
    EXPECT_TRUE(a.fx == g.fx && a.fy == g.fy && a.fz == g.fz) << "grain " << id << ": its force";
    EXPECT_TRUE(b.x == g.x && b.y == g.y && b.z == g.z) << "grain " << id << " moved";
    if (b.type != g.type) {
      // let go only if mobile now, on the bottom and reaching into the strip
      EXPECT_EQ(b.type, 1) << "grain " << id;
      EXPECT_LT(std::fabs(g.r - Rs) - g.radius, amax) << "grain " << id;
      EXPECT_LT(g.z, 2 * g.radius) << "grain " << id;
      ++freed;
    }
    if (b.z < 2 * b.radius && b.type == 2) static_outer = std::max(static_outer, b.r + b.radius);
    if (b.z < 2 * b.radius && b.type == 3)
      rotating_inner = std::min(rotating_inner, b.r - b.radius);
  }
  EXPECT_GT(freed, 20);
  EXPECT_GE(rotating_inner - static_outer, 2 * amax * (1 - 1e-12)) << "the free floor at Rs";
  EXPECT_LT(rotating_inner - static_outer, 2 * amax + 2 * 2 * amax) << "more let go than needed";

  const auto sparse = reglue("reglue-keep", "-var scale 0.25 -var glue_keep 0.355");
  ASSERT_EQ(sparse.exit_code, 0) << sparse.output;
  const auto rows_k = read("reglue-read-keep", sparse.dir / "rg.restart");
  ASSERT_EQ(rows_k.size(), before.size());
  // glued before / still glued, on the bottom and on the cylinders
  std::array<int, 2> was{}, kept{};
  for (const auto &[id, g] : before) {
    const Row &k = rows_k.at(id);
    EXPECT_TRUE(k.x == g.x && k.y == g.y && k.z == g.z) << "grain " << id << " moved";
    if (g.type == 1) {
      EXPECT_EQ(k.type, 1) << "grain " << id << ": glue_keep only lets go";
      continue;
    }
    EXPECT_TRUE(k.type == g.type || k.type == 1) << "grain " << id << ": type " << k.type;
    const int where = g.z < 2 * g.radius ? 0 : 1;
    ++was[where];
    kept[where] += k.type != 1;
  }
  for (int where : {0, 1}) {
    ASSERT_GT(was[where], 100) << where;
    EXPECT_NEAR(static_cast<double>(kept[where]) / was[where], 0.355, 0.05)
        << (where == 0 ? "the bottom" : "the cylinders") << ": " << kept[where] << " of "
        << was[where];
  }

  const auto other_scale = reglue("reglue-scale", "-var scale 0.5");
  EXPECT_NE(other_scale.exit_code, 0);
  EXPECT_TRUE(other_scale.contains("grain centres lie outside the ring")) << other_scale.output;
  EXPECT_FALSE(fs::exists(other_scale.dir / "rg.restart"));
  EXPECT_FALSE(fs::exists(other_scale.dir / "rg.restart.part"));
}
