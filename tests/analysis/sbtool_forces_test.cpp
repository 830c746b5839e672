// `sbtool bond` and `sbtool forces` end to end on a synthetic run folder: a simple cubic block of
// grains near the bottom, every contact loaded with k1 delta.

#include "dump_file_support.hpp"
#include "sbtool_cli_support.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

namespace fs = std::filesystem;
using sbtool_test::run;
using sbtool_test::SbtoolCli;
using splitbottom::test::full_precision;

constexpr double kA = 1e-3, kDelta = 1e-5, kForce = 1e-3; // radius, overlap, k1 delta

// n x n x n grains from (x0, 0, a) at spacing 2a - delta; contacts between neighbours.
void write_block_run(const fs::path &dir, double x0, double z0 = kA, int n = 5)
{
  fs::create_directories(dir);
  splitbottom::test::write_text(dir / "scene.env", "scene=tiny\nkc=50\nscale=1\nspeedup=4\n"
                                                   "angle=0.3\n");
  splitbottom::test::write_text(dir / "screen.txt",
                                splitbottom::test::shear_line(50, 0.5, 1e-4, 6000, "0.3"));
  splitbottom::test::write_text(
      dir / "parameters.txt", splitbottom::test::run_parameters_text(50, 0.5, 1e-4, 6000, 110, 1));
  const double s = 2 * kA - kDelta;
  auto id = [n](int i, int j, int l) { return 1 + i + n * (j + n * l); };
  std::string particles = splitbottom::test::dump_header(
      1000, static_cast<std::size_t>(n * n * n), "ATOMS", splitbottom::test::kParticleColumns);
  std::string rows;
  std::size_t n_pairs = 0;
  for (int l = 0; l < n; ++l)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        particles += std::to_string(id(i, j, l)) + " 1 " + full_precision(kA) + " 8.4e-6 " +
                     full_precision(x0 + i * s) + " " + full_precision(j * s) + " " +
                     full_precision(z0 + l * s) + " 0 0 0 0 0 0\n";
        for (int axis = 0; axis < 3; ++axis) {
          const int ii = i + (axis == 0), jj = j + (axis == 1), ll = l + (axis == 2);
          if (ii == n || jj == n || ll == n) continue;
          // id1 = (i, j, l), id2 its neighbour: dx = -s along the axis, the force pushes id1 away
          double d[3] = {0, 0, 0};
          d[axis] = -s;
          rows += std::to_string(id(i, j, l)) + " " + std::to_string(id(ii, jj, ll)) + " " +
                  full_precision(s);
          for (double v : d) rows += " " + full_precision(v);
          for (double v : d) rows += " " + full_precision(v / s * kForce);
          rows += " 0 0 0 1 " + full_precision(kDelta) + " -1e-4 \n";
          ++n_pairs;
        }
      }
  splitbottom::test::write_text(dir / "particles.1000.dump", particles);
  splitbottom::test::write_text(
      dir / "contacts.1000.dump",
      splitbottom::test::dump_header(1000, n_pairs, "ENTRIES", splitbottom::test::kContactColumns) +
          rows);
}

void write_fit_json(const fs::path &path)
{
  std::ofstream(path) << R"({"H_m": 0.0365, "Rs_m": 0.085,
    "rows": [{"status": "ok", "parameters": {"A2": {"value": 0.5, "error": 0.01}}}],
    "unger": {"status": "ok", "parameters": {"beta": {"value": 2.52, "error": 0.01}}},
    "ries": {"status": "ok", "parameters": {"Wtop": {"value": 0.0117, "error": 0.0001},
                                            "gamma": {"value": 0.507, "error": 0.01}}}})";
}

TEST_F(SbtoolCli, BondPrintsTheGlobalBondNumber)
{
  write_block_run(dir_ / "kc50", 0.05);
  const auto r =
      run("bond --run '" + (dir_ / "kc50").string() + "' --json '" + path("bo.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // f_m = -50 * 10 / 160 * 5.5e-4 N, <f> = 1 mN
  const double bo = 50.0 * 10.0 / 160.0 * 5.5e-4 / kForce;
  EXPECT_CONTAINS(r.output, "global Bond number Bo = 1.719");
  const auto j = nlohmann::json::parse(std::ifstream(path("bo.json")));
  EXPECT_NEAR(j["global"]["bond_number"].get<double>(), bo, 1e-9);
  EXPECT_EQ(j["local"].size(), 5u);
}

TEST_F(SbtoolCli, BondTakesTheLawFromTheRun)
{
  // kp = 500 in parameters.txt: delta* = 500/400 * 0.05 * 1 mm, f_m = -50 * 400/550 delta*
  const auto dir = dir_ / "kc50";
  write_block_run(dir, 0.05);
  splitbottom::test::write_text(
      dir / "parameters.txt", splitbottom::test::run_parameters_text(50, 0.5, 1e-4, 6000, 500, 1));
  auto r = run("bond --run '" + dir.string() + "' --json '" + path("bo.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "kp = 500 N/m");
  EXPECT_NEAR(
      nlohmann::json::parse(std::ifstream(path("bo.json")))["global"]["bond_number"].get<double>(),
      50.0 * 400.0 / 550.0 * 1.25 * 0.05e-3 / kForce, 1e-9);
  // a flag overrides the run's value and says so
  r = run("bond --run '" + dir.string() + "' --kp 110");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "override: kp = 110 instead of the run's 500");
  EXPECT_CONTAINS(r.output, "global Bond number Bo = 1.719");
  // without parameters.txt the law must be given in full: no default kp
  fs::remove(dir / "parameters.txt");
  r = run("bond --run '" + dir.string() + "' --kp 110");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "no parameters.txt");
  r = run("bond --run '" + dir.string() + "' --k1 100 --kp 110 --phi-f 0.05");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "global Bond number Bo = 1.719");
  // a parameters.txt of another run (its kc contradicts the SHEAR line) is refused
  splitbottom::test::write_text(
      dir / "parameters.txt", splitbottom::test::run_parameters_text(10, 0.5, 1e-4, 6000, 500, 1));
  r = run("bond --run '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "law.kc_N_per_m = 10 contradicts");
}

TEST_F(SbtoolCli, BondSkipsEarlySnapshots)
{
  // rot 0.5 rad/s, dt 1e-4 s: step 1000 is 0.05 rad, step 5000 0.25 rad
  const auto dir = dir_ / "kc50";
  write_block_run(dir, 0.05);
  for (const std::string kind : {"particles", "contacts"}) {
    std::ifstream in(dir / (kind + ".1000.dump"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("TIMESTEP\n1000\n"), 14, "TIMESTEP\n5000\n");
    splitbottom::test::write_text(dir / (kind + ".5000.dump"), text);
  }
  auto r = run("bond --run '" + dir.string() + "' --all --json '" + path("all.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "2 steps 1000-5000");
  const auto j = nlohmann::json::parse(std::ifstream(path("all.json")));
  EXPECT_EQ(j["global"]["frames"].get<int>(), 2);
  EXPECT_EQ(j["global"]["bond_number_error"].get<double>(), 0.0); // identical snapshots
  r = run("bond --run '" + dir.string() + "' --all --skip-angle 0.1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "(step 5000)");
  r = run("bond --run '" + dir.string() + "' --all --skip-angle 0.3");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "no snapshot after 0.3 rad");
  r = run("bond --run '" + dir.string() + "' --skip-angle 0.1"); // needs --all
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST_F(SbtoolCli, BondExitCodes)
{
  // nothing within two diameters of the bottom: the measure fails
  write_block_run(dir_ / "high", 0.05, 0.02);
  auto r = run("bond --run '" + (dir_ / "high").string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_CONTAINS(r.output, "no_contacts");
  r = run("bond --run '" + (dir_ / "high").string() + "' --step 5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "no particle and contact dumps at step 5");
  r = run("bond --run '" + (dir_ / "missing").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run("bond");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST_F(SbtoolCli, ForcesPerLayerAndExitCodes)
{
  write_block_run(dir_ / "kc50", 0.05);
  write_fit_json(dir_ / "fit.json");
  const std::string base =
      "forces --run '" + (dir_ / "kc50").string() + "' --fit '" + path("fit.json") + "'";
  // the block sits at r = 0.05-0.06 m, far inside the band at 0.08 m: nothing inside it
  auto r = run(base);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_CONTAINS(r.output, "no_contacts");
  r = run(base + " --select all --layers 3 --csv '" + path("f.csv") + "' --json '" +
          path("f.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "<f> = 0.001 N");
  EXPECT_CONTAINS(r.output, "tail fit: too_few_points");
  const auto j = nlohmann::json::parse(std::ifstream(path("f.json")));
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[0]["status"], "ok");
  EXPECT_NEAR(j[0]["mean_force_N"].get<double>(), kForce, 1e-12);
  EXPECT_TRUE(fs::exists(path("f.csv")));

  EXPECT_EQ(run(base + " --select sideways").exit_code, 2);
  EXPECT_EQ(run("forces --run '" + (dir_ / "kc50").string() + "'").exit_code, 2); // no band
  std::ofstream(path("bad.json")) << R"({"H_m": 0.0365, "Rs_m": 0.085, "unger": {"status":
    "no_band", "reason": "flat"}, "ries": {"status": "ok"}})";
  r = run("forces --run '" + (dir_ / "kc50").string() + "' --fit '" + path("bad.json") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "the unger fit failed (no_band): flat");
}

// The block's 300 contacts in a slab that holds them all; an empty slab exits 1; the overlap
// figure without a band, or a slab upside down, is bad usage.
TEST_F(SbtoolCli, ContactsPlotsChainsAndOverlaps)
{
  write_block_run(dir_ / "kc50", 0.05);
  write_fit_json(dir_ / "fit.json");
  const std::string base = "contacts --run '" + (dir_ / "kc50").string() + "'";
  auto r = run(base + " --what chains --z-min 0 --z-max 0.02 --out '" + path("c.png") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "300 contacts");
  EXPECT_GT(fs::file_size(path("c.png")), 1000u);
  r = run(base + " --what chains --z-min 0.5 --z-max 0.6 --out '" + path("e.png") + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_CONTAINS(r.output, "no contact in the slabs");
  r = run(base + " --what chains --z-min 0.02 --z-max 0.01 --out '" + path("e.png") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run(base + " --what overlap --out '" + path("o.png") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "needs the band");
  // the block (r = 0.05-0.06 m, z up to 9 mm) is outside the band; slabs at H/5 = 7.3 mm
  r = run(base + " --what overlap --fit '" + path("fit.json") + "' --out '" + path("o.png") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(path("o.png")));
}

// The block's 125 grains from above and from the front; a step that is not there is bad usage.
TEST_F(SbtoolCli, SnapshotPlotsTopAndFront)
{
  write_block_run(dir_ / "kc50", 0.05);
  const std::string base = "snapshot --run '" + (dir_ / "kc50").string() + "'";
  auto r = run(base + " --out '" + path("s.png") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // top layer: z > z_top - 4a holds three planes (spacing 2a - delta, so 2 spacings < 4a); front
  // slab: |y| < 2a holds the rows y = 0 and y = 2a - delta
  EXPECT_CONTAINS(r.output, "step 1000: 75 grains in the top layer, 50 in the front slab");
  EXPECT_GT(fs::file_size(path("s.png")), 1000u);
  r = run(base + " --step 7 --out '" + path("t.png") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(path("t.png")));
}

// The block twice (two snapshots): plain bins give back the virial sum f . l = n_pairs f s as
// the pressure integrated over the cell, and the JSON's layers carry it.
TEST_F(SbtoolCli, StressIntegratesToTheVirial)
{
  const auto run_dir = dir_ / "kc50";
  write_block_run(run_dir, 0.05);
  std::ifstream p(run_dir / "particles.1000.dump"), c(run_dir / "contacts.1000.dump");
  std::string ps{std::istreambuf_iterator<char>(p), {}}, cs{std::istreambuf_iterator<char>(c), {}};
  for (auto *text : {&ps, &cs}) text->replace(text->find("\n1000\n"), 6, "\n2000\n");
  splitbottom::test::write_text(run_dir / "particles.2000.dump", ps);
  splitbottom::test::write_text(run_dir / "contacts.2000.dump", cs);
  const std::string base = "stress --run '" + run_dir.string() + "'";
  auto r = run(base + " --skip-angle 0 --width 0 --out '" + path("s.csv") + "' --json '" +
               path("s.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "2 snapshots");
  const auto j = nlohmann::json::parse(std::ifstream(path("s.json")));
  const auto &layers = j["layers"];
  ASSERT_GE(layers.size(), 2u);
  const double hz = layers[1]["z_m"].get<double>() - layers[0]["z_m"].get<double>();
  const double Ri = 0.0147, Ro = 0.11, pi = std::acos(-1.0); // the paper's cell, scale 1
  double trace_volume = 0.0;
  for (const auto &l : layers)
    trace_volume += 3.0 * l["pressure_Pa"].get<double>() * pi * (Ro * Ro - Ri * Ri) * hz;
  const int n = 5;
  const double virial = 3.0 * n * n * (n - 1) * kForce * (2 * kA - kDelta);
  EXPECT_NEAR(trace_volume / virial, 1.0, 1e-6);
  EXPECT_TRUE(fs::exists(path("s.csv")));
  EXPECT_FALSE(fs::exists(path("s.csv.part")));

  // one snapshot (steps 1000 and 2000 are 0.05 and 0.1 rad) is not enough for errors; a fine
  // cell beyond half the width is refused
  r = run(base + " --skip-angle 0.08 --out '" + path("t.csv") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "1 snapshot(s) after 0.08 rad");
  EXPECT_FALSE(fs::exists(path("t.csv")));
  EXPECT_EQ(run(base + " --fine 0.7 --out '" + path("t.csv") + "'").exit_code, 2);
}

} // namespace

namespace {

double bond_number_of(const nlohmann::json &j)
{
  return j["global"]["bond_number"].get<double>();
}

} // namespace

TEST_F(SbtoolCli, SnapshotCommandsReadTheHdf5File)
{
  const auto folder = dir_ / "kc50", h5 = dir_ / "run.h5";
  write_block_run(folder, 0.05);
  auto r = run("bond --run '" + folder.string() + "' --json '" + path("dumps.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run("convert --run '" + folder.string() + "' --out '" + h5.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // the file in place of the folder: the run's information (kp = 110 in its parameters) from its
  // attributes, the same Bond number
  r = run("bond --run '" + h5.string() + "' --json '" + path("h5.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "kp = 110 N/m");
  const auto from_dumps = nlohmann::json::parse(std::ifstream(path("dumps.json")));
  const auto from_h5 = nlohmann::json::parse(std::ifstream(path("h5.json")));
  EXPECT_EQ(bond_number_of(from_h5), bond_number_of(from_dumps));
  // stress reads it as far as its own need of two snapshots after 0.1 rad (this run has one at
  // 0.05 rad): the rotation and time step came from the file
  r = run("stress --run '" + h5.string() + "' --out '" + path("stress.csv") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "run.h5: 0 snapshot(s) after 0.1 rad");
  // a run folder whose dumps were deleted after the conversion reads its HDF5 file
  for (const auto &e : fs::directory_iterator(folder))
    if (e.path().extension() == ".dump") fs::remove(e.path());
  fs::copy_file(h5, folder / "snapshots.h5");
  r = run("bond --run '" + folder.string() + "' --json '" + path("folder.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(bond_number_of(nlohmann::json::parse(std::ifstream(path("folder.json")))),
            bond_number_of(from_dumps));
  // a truncated and a corrupted file: exit 2, naming the file
  const auto size = fs::file_size(h5);
  fs::copy_file(h5, dir_ / "cut.h5");
  fs::resize_file(dir_ / "cut.h5", size / 2);
  r = run("bond --run '" + (dir_ / "cut.h5").string() + "' --json '" + path("cut.json") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "cut.h5");
  splitbottom::test::write_text(dir_ / "junk.h5", std::string(4096, 'x'));
  const std::string out = " --out '" + path("x.csv") + "'";
  for (const std::string cmd : {std::string("bond"), "stress" + out, "coarse" + out}) {
    r = run(cmd + " --run '" + (dir_ / "junk.h5").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << cmd << ": " << r.output;
    EXPECT_CONTAINS(r.output, "junk.h5");
    EXPECT_FALSE(fs::exists(path("x.csv"))) << cmd << ": something was written";
  }
}

TEST_F(SbtoolCli, FloorCountsGrainsPressedIntoTheFloor)
{
  // a block whose bottom layer (25 grains) sits half a radius deep, from 1 mm outside the split
  const double Rs = 0.085, x0 = Rs + 1e-3, s = 2 * kA - kDelta;
  write_block_run(dir_ / "run", x0, 0.5 * kA);
  auto r = run("floor --run '" + path("run") + "/' --out '" + path("floor.txt") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double r_max = std::hypot(x0 + 4 * s, 4 * s) - Rs;
  char row[400];
  const std::string name = path("run");
  const int width = std::max<int>(22, static_cast<int>(name.size()));
  std::snprintf(row, sizeof row, "%-*s %8d %7d %9.3f %14.1f %12.1f", width, name.c_str(), 1000, 25,
                0.5, 1.0, 1e3 * r_max);
  EXPECT_CONTAINS(r.output, row);
  std::ifstream in(path("floor.txt"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_CONTAINS(text, row);
  // past 0.6 of a radius none count
  r = run("floor --run '" + path("run") + "' --threshold 0.6");
  std::snprintf(row, sizeof row, "%-*s %8d %7d %9.3f", width, name.c_str(), 1000, 0, 0.5);
  EXPECT_CONTAINS(r.output, row);
  r = run("floor --run '" + path("run") + "' --threshold 1.5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "threshold = 1.5 must be in [0, 1)");
  EXPECT_EQ(run("floor --run '" + path("nowhere") + "'").exit_code, 2);
}
