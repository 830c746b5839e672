// Runs the built sbtool binary (path from the build system) the way a user or script would.

#include "chunk_file_support.hpp"
#include "dump_file_support.hpp"
#include "sbtool_cli_support.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;

using sbtool_test::run;
using sbtool_test::SbtoolCli;

constexpr const char *kGeometry = "--H 0.0365 --Rs 0.085";

TEST_F(SbtoolCli, HelpExitsZero)
{
  const auto r = run("--help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fit"), std::string::npos);
  EXPECT_NE(r.output.find("synth"), std::string::npos);
  EXPECT_NE(r.output.find("plot"), std::string::npos);
  EXPECT_EQ(run("fit --help").exit_code, 0);
}

TEST_F(SbtoolCli, SynthThenFitRecoversBeta)
{
  const auto profile = path("synth.csv"), json = path("fit.json"), csv = path("rows.csv");
  auto r = run("synth --beta 2.3 --seed 5 --out '" + profile + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(profile));

  r = run("fit --profile '" + profile + "' " + kGeometry + " --json '" + json + "' --csv '" + csv +
          "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Unger: beta = "), std::string::npos) << r.output;

  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("unger").at("status"), "ok") << j.dump(2);
  const double beta = j["unger"]["parameters"]["beta"]["value"].get<double>();
  const double err = j["unger"]["parameters"]["beta"]["error"].get<double>();
  EXPECT_NEAR(beta, 2.3, 0.05);
  EXPECT_LT(std::abs(beta - 2.3), 3.0 * err);
  EXPECT_EQ(j.at("ries").at("status"), "ok");
  EXPECT_TRUE(fs::exists(csv));
}

TEST_F(SbtoolCli, AccuracyChargesEachAnalysisItsRunAndFindsTheCheapest)
{
  // a reference (beta 2.5) and two variants: beta 2.55 on a 4x cheaper run, beta 2.2 cheaper still
  auto analysis = [&](const std::string &name, const std::string &beta, int wall_s, int skipped) {
    const auto dir = dir_ / name;
    fs::create_directories(dir);
    const auto profile = (dir / "profile.csv").string();
    EXPECT_EQ(run("synth --beta " + beta + " --out '" + profile + "'").exit_code, 0);
    EXPECT_EQ(run("fit --profile '" + profile + "' " + kGeometry + " --json '" +
                  (dir / "fit.json").string() + "'")
                  .exit_code,
              0);
    std::ofstream(dir / "scene.env")
        << "scene=half\nkc=0\nnp=2\nangle=0.5\nshear_wall_seconds=" << wall_s << "\n";
    std::ofstream(dir / "fields.json")
        << R"({"rotation_rate_rad_per_s": 0.25, "blocks": {"used": )" << 25 - skipped
        << R"(, "skipped": )" << skipped << R"(, "first_time_s": )" << 0.08 * (skipped + 1)
        << R"(, "last_time_s": 2.0}})";
    std::ofstream(dir / "bond.json") << R"({"global": {"status": "ok", "bond_number": 0,
      "bond_number_error": 0.1, "mean_radius_m": 0.0011}})";
  };
  analysis("reference", "2.5", 400, 5);
  analysis("dt12.5", "2.55", 100, 5);
  analysis("tiny", "2.2", 30, 5);
  analysis("window0.2", "2.5", 400, 15); // the last 0.2 rad of the reference's run: 0.6 of it
  auto r =
      run("accuracy --reference '" + path("reference") + "' --in '" + path("tiny") + "' --in '" +
          path("dt12.5") + "' --in '" + path("window0.2") + "' --csv '" + path("sa.csv") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "of the reference: dt12.5");
  std::ifstream in(path("sa.csv"));
  const std::string csv((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_CONTAINS(csv, "\nreference,800,");
  EXPECT_CONTAINS(csv, "\ndt12.5,200,");
  EXPECT_CONTAINS(csv, "\nwindow0.2,480,");
  EXPECT_CONTAINS(csv, ",no\n"); // tiny
  // a variant without its fields.json is named
  fs::remove(dir_ / "tiny" / "fields.json");
  r = run("accuracy --reference '" + path("reference") + "' --in '" + path("tiny") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "tiny/fields.json: cannot open");
}

TEST_F(SbtoolCli, TimingSetsLabelsAgainstTheReference)
{
  // two rounds of "fast" (median pair 0.5 s) against one of "slow" (1 s), 2 ranks, 1000 atoms,
  // 100 steps: 1e4 and 5e3 core-us over 1e5 atom-steps
  auto log = [&](const std::string &name, double pair_s) {
    std::ofstream(dir_ / name) << "Loop time of " << 2 * pair_s
                               << " on 2 procs for 100 steps with 1000 atoms\n\nSection |  min "
                                  "time  |  avg time  |  max time  |%varavg| %total\n"
                               << "Pair    | 0 | " << pair_s << " | 0 | 0 | 50\n";
    return name;
  };
  auto r = run("timing --section Pair --log slow=" + path(log("slow.log", 1.0)) +
               " --log fast=" + path(log("fast1.log", 0.4)) +
               " --log fast=" + path(log("fast2.log", 0.6)) + " --out " + path("timing.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(
      r.output,
      "slow                       2      1000         100            20    1.000     1.000");
  EXPECT_CONTAINS(
      r.output,
      "fast                       2      1000         100            10    0.500     2.000");
  r = run("timing --log slow=" + path("slow.log") + " --section Kspace");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_CONTAINS(r.output, "no section 'Kspace'");
  EXPECT_EQ(run("timing --log " + path("slow.log")).exit_code, 2); // no label
}

TEST_F(SbtoolCli, MediansSetsLabelsAgainstTheReference)
{
  // three rounds of "bins" (median 10) and of "gauss" (median 2, the mean of neither 1 nor 7)
  auto r = run("medians --measure 'samples/s' --sample bins=12 --sample gauss=7 --sample bins=10 "
               "--sample gauss=2 --sample bins=9 --sample gauss=1 --out " +
               path("medians.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "# samples/s: median over rounds; vs_ref = that over bins's");
  EXPECT_CONTAINS(r.output, "bins            10    1.000   12 10 9");
  EXPECT_CONTAINS(r.output, "gauss            2    0.200   7 2 1");
  std::ifstream in(path("medians.txt"));
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(file, r.output);
  r = run("medians --sample a=1 --sample 'w = 2 a=4' --reference 'w = 2 a'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "a                  1    0.250");
  EXPECT_CONTAINS(r.output, "w = 2 a            4    1.000");
  // bad samples and references are named
  const std::pair<const char *, const char *> bad[] = {
      {"--sample a=1.5x", "--sample a=1.5x: '1.5x' is not a number"},
      {"--sample a=nan", "'nan' is not a number"},
      {"--sample a=1 --reference c", "--reference c: no such label"},
      {"--sample a=0 --sample b=1", "--reference a: its median is 0"},
  };
  for (const auto &[args, message] : bad) {
    r = run(std::string("medians ") + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_CONTAINS(r.output, message);
  }
  EXPECT_EQ(run("medians --sample 3").exit_code, 2); // no label
}

TEST_F(SbtoolCli, ThermoPrintsTheAskedColumnsOfTheLastRun)
{
  std::ofstream(dir_ / "run.log") << "Step Atoms c_contacts c_fmax\n0 10 4 0.5\n10 10 6 0.25\n"
                                     "Loop time of 1 on 1 procs for 10 steps with 10 atoms\n"
                                     "Total # of neighbors = 77\n";
  auto r =
      run("thermo --log " + path("run.log") + " --column c_fmax --column c_contacts --neighbors");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "0.25 6 77\n");
  r = run("thermo --log " + path("run.log") + " --column c_fmax --max");
  EXPECT_EQ(r.output, "0.5\n");
  r = run("thermo --log " + path("run.log") + " --column c_other");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_CONTAINS(r.output, "no thermo column 'c_other' (the last header has: Step Atoms");
  EXPECT_EQ(run("thermo --log " + path("none.log") + " --column Step").exit_code, 2);
}

// One "run" of a sweep in `dir` as studies/analyse-run leaves it: a synthetic profile with
// Unger's beta, fitted by sbtool fit, its scene.env and a global Bond number.
::testing::AssertionResult fitted_run(const fs::path &dir, const std::string &kc,
                                      const std::string &beta, const std::string &bond)
{
  fs::create_directories(dir);
  const auto profile = (dir / "profile.csv").string();
  if (const auto r = run("synth --beta " + beta + " --out '" + profile + "'"); r.exit_code != 0)
    return ::testing::AssertionFailure() << "synth: " << r.output;
  if (const auto r = run("fit --profile '" + profile + "' " + kGeometry + " --json '" +
                         (dir / "fit.json").string() + "'");
      r.exit_code != 0)
    return ::testing::AssertionFailure() << "fit: " << r.output;
  std::ofstream(dir / "scene.env") << "scene=half\nkc=" << kc << "\nnp=2\n";
  std::ofstream(dir / "bond.json") << R"({"global": {"status": "ok", "bond_number": )" << bond
                                   << R"(, "bond_number_error": 0.1, "mean_radius_m": 0.0011}})";
  return ::testing::AssertionSuccess();
}

TEST_F(SbtoolCli, CompareSetsTableIOverPackings)
{
  // two "packings", each a kc = 0 and a kc = 100 run: synthetic profiles fitted by sbtool fit,
  // beta falling by 0.3 in each
  for (const auto &[packing, beta0, beta100] :
       {std::tuple{"pa", "2.5", "2.2"}, std::tuple{"pb", "2.6", "2.3"}}) {
    ASSERT_TRUE(fitted_run(dir_ / packing / "kc0", "0", beta0, "0"));
    ASSERT_TRUE(fitted_run(dir_ / packing / "kc100", "100", beta100, "2.8"));
  }
  const std::string paper = SPLITBOTTOM_SOURCE_DIR "/studies/paper/table1.csv";
  const std::string refs =
      "compare --reference '" + path("pa") + "' --reference '" + path("pb") + "'";
  // --side-by-side needs the paper's table, and nothing is written without it
  EXPECT_EQ(run(refs + " --side-by-side '" + path("side.md") + "'").exit_code, 2);
  EXPECT_FALSE(fs::exists(path("side.md")));
  const auto r = run(refs + " --paper '" + paper + "' --side-by-side '" + path("side.md") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(path("side.md"));
  const std::string side((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_CONTAINS(side, "Table I over 2 packings (pa, pb)");
  EXPECT_CONTAINS(side,
                  "| | paper | 2.85 | 0.49 | 0.502 | 36.9 | 2.259 | 0.1-0.6 | 16 | 0.713 | | | |");
  // the claim on beta carries the change within each packing, -0.3 on both
  const auto claim = side.find("| above Bo = 1 beta falls and gamma rises (kc = 100, Bo 2.80) |");
  ASSERT_NE(claim, std::string::npos) << side;
  const auto at = side.find("beta ", claim + 60);
  ASSERT_NE(at, std::string::npos) << side;
  EXPECT_NEAR(std::stod(side.substr(at + 5)), -0.3, 0.03) << side.substr(claim, 300);
  // kc = 100 refitted over the paper's z/H range for it: a second table and claims
  EXPECT_CONTAINS(side, "The same with every packing's laws fitted over the paper's z/H range");
  // the effects against Bo as a figure; a format gnuplot is not asked for fails before any output
  EXPECT_EQ(run(refs + " --paper '" + paper + "' --side-by-side '" + path("side2.md") +
                "' --effects-plot '" + path("effects.gif") + "'")
                .exit_code,
            2);
  EXPECT_FALSE(fs::exists(path("side2.md")));
  ASSERT_EQ(
      run(refs + " --paper '" + paper + "' --effects-plot '" + path("effects.svg") + "'").exit_code,
      0);
  std::ifstream svg(path("effects.svg"));
  const std::string plot((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_CONTAINS(plot, "over packings");
}

TEST_F(SbtoolCli, TableCollectsFittedRuns)
{
  // two "runs" of a sweep: synthetic profiles with beta 2.5 and 2.2, fitted by sbtool fit
  ASSERT_TRUE(fitted_run(dir_ / "kc0", "0", "2.5", "0"));
  ASSERT_TRUE(fitted_run(dir_ / "kc100", "100", "2.2", "2.5"));
  // given in the other order: the table sorts by kc
  auto r = run("table --in '" + path("kc100") + "' --in '" + path("kc0") + "' --markdown '" +
               path("table.md") + "' --csv '" + path("table.csv") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(path("table.md"));
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto row0 = md.find("| 0 | - | 0 ± 0.1 |"), row100 = md.find("| 100 | - | 2.5 ± 0.1 |");
  ASSERT_NE(row0, std::string::npos) << md;
  ASSERT_NE(row100, std::string::npos) << md;
  EXPECT_LT(row0, row100);
  // beta, the 13th column of the CSV, recovered in each row
  std::ifstream csv(path("table.csv"));
  std::vector<double> betas;
  std::string line;
  std::getline(csv, line); // header
  while (std::getline(csv, line)) {
    std::istringstream fields(line);
    std::string field;
    for (int k = 0; k < 13; ++k) std::getline(fields, field, ',');
    betas.push_back(std::stod(field));
  }
  ASSERT_EQ(betas.size(), 2u);
  EXPECT_NEAR(betas[0], 2.5, 0.05);
  EXPECT_NEAR(betas[1], 2.2, 0.05);
  // next to the paper's Table I: its kc = 0 and 100 rows, and a verdict per claim
  const std::string paper = SPLITBOTTOM_SOURCE_DIR "/studies/paper/table1.csv";
  r = run("table --in '" + path("kc100") + "' --in '" + path("kc0") + "' --paper '" + paper +
          "' --side-by-side '" + path("side.md") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream side_in(path("side.md"));
  const std::string side((std::istreambuf_iterator<char>(side_in)),
                         std::istreambuf_iterator<char>());
  EXPECT_CONTAINS(side, "| | paper | 2.85 | 0.49 ± 0.005 |");
  EXPECT_CONTAINS(side, "| A1 = A2 = 0.5 at every Bo |");
  // kc = 100 fitted again over the paper's z/H range for it, 0.1-0.6, under its own row: the
  // synthetic beta again (kc = 0 has the paper's range, 0.1-1, already and no such row)
  const auto own = side.find("| 100 | ours |");
  const auto refit = side.find("| | ours, the paper's z/H range |");
  ASSERT_NE(own, std::string::npos) << side;
  ASSERT_NE(refit, std::string::npos) << side;
  EXPECT_GT(refit, own);
  EXPECT_EQ(side.find("| | ours, the paper's z/H range |", refit + 1), std::string::npos) << side;
  std::vector<std::string> cells;
  {
    std::istringstream line(side.substr(refit, side.find('\n', refit) - refit));
    for (std::string c; std::getline(line, c, '|');) cells.push_back(c);
  }
  ASSERT_GE(cells.size(), 10u) << side;
  EXPECT_EQ(cells[7], " 0.1-0.6 ");
  EXPECT_NEAR(std::stod(cells[6]), 2.2, 0.05);
  EXPECT_CONTAINS(side, "The same claims with the laws of every row fitted over the paper's z/H");
  EXPECT_EQ(run("table --in '" + path("kc0") + "' --side-by-side x.md").exit_code, 2);
  EXPECT_EQ(run("table --in '" + path("kc0") + "' --paper '" + paper + "'").exit_code, 2);

  // a failed Unger fit: the table is written, the exit code says so
  std::ofstream(dir_ / "kc100" / "fit.json")
      << R"({"H_m": 0.0365, "Rs_m": 0.085, "z_over_H_range": [0.1, 1], "rows": [],
             "unger": {"status": "too_few_points"}, "ries": {"status": "too_few_points"}})";
  r = run("table --in '" + path("kc100") + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_CONTAINS(r.output, "too_few_points");
  r = run("table --in '" + path("nowhere") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  fs::remove(dir_ / "kc0" / "bond.json");
  r = run("table --in '" + path("kc0") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "bond.json: cannot open");
}

TEST_F(SbtoolCli, MissingProfileIsBadInput)
{
  const auto r = run("fit --profile '" + path("does-not-exist.csv") + "' " + kGeometry);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("does-not-exist.csv"), std::string::npos) << r.output;
}

TEST_F(SbtoolCli, MalformedProfileIsBadInput)
{
  const auto profile = path("broken.csv");
  std::ofstream(profile) << "r,z,omega,sigma\n0.05,0.01,0.5,0.01\n0.06,0.01\n";
  const auto r = run("fit --profile '" + profile + "' " + kGeometry);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("broken.csv:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
}

TEST_F(SbtoolCli, BadUsageExitsTwo)
{
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("frobnicate").exit_code, 2);
  EXPECT_EQ(run("fit --H 0.0365").exit_code, 2);                                // no --profile
  EXPECT_EQ(run("fit --profile x.csv --H -1 --Rs 0.085").exit_code, 2);         // negative H
  EXPECT_EQ(run("synth --out '" + path("x.csv") + "' --noise 0").exit_code, 2); // invalid model
}

TEST_F(SbtoolCli, ProfileWithoutBandFailsWithExitOne)
{
  const auto profile = path("flat.csv"), json = path("flat.json");
  ASSERT_EQ(run("synth --A2 0 --out '" + profile + "'").exit_code, 0);
  const auto r = run("fit --profile '" + profile + "' " + kGeometry + " --json '" + json + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("no_band"), std::string::npos) << r.output;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("unger").at("status"), "too_few_points");
}

TEST_F(SbtoolCli, PlotReportsMissingGnuplot)
{
  const auto profile = path("synth.csv");
  ASSERT_EQ(run("synth --out '" + profile + "'").exit_code, 0);
  const auto r = run("plot --profile '" + profile + "' " + kGeometry + " --out '" +
                     path("bands.png") + "' --gnuplot /nonexistent/gnuplot");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("gnuplot not found"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("bands.png")));
}

TEST_F(SbtoolCli, PlotWritesPng)
{
  if (run("plot --profile /dev/null --out x.png --what omega").output.find("gnuplot not found") !=
      std::string::npos)
    GTEST_SKIP() << "gnuplot is not installed";
  const auto profile = path("synth.csv");
  ASSERT_EQ(run("synth --out '" + profile + "'").exit_code, 0);
  for (const std::string what : {"bands", "omega"}) {
    const auto png = path(what + ".png");
    const auto r = run("plot --profile '" + profile + "' " + kGeometry + " --what " + what +
                       " --out '" + png + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(png, std::ios::binary);
    std::array<char, 8> magic{};
    in.read(magic.data(), magic.size());
    EXPECT_EQ(std::string(magic.data() + 1, 3), "PNG") << what;
  }
}

// windows-plot draws what `sbtool windows --csv` wrote: one data block per run, the window's
// middle against the values in mm, NaN where a window was not measured
TEST_F(SbtoolCli, WindowsPlotDrawsTheCsvOfEachRun)
{
  if (run("plot --profile /dev/null --out x.png --what omega").output.find("gnuplot not found") !=
      std::string::npos)
    GTEST_SKIP() << "gnuplot is not installed";
  const std::string header = "from_rad,to_rad,H_m,Rc_top_m,W_top_m,beta,gamma,"
                             "overlap_over_plastic_limit,snapshots,status\n";
  fs::create_directories(path("kc0"));
  std::ofstream(path("kc0/windows.csv"))
      << header << "0,0.1,0.03,0.0761,0.0131,2.62,0.63,0.25,1,\"ok\"\n"
      << "0.1,0.2,0.03,0.0759,0.0133,2.6,0.61,0.24,1,\"ok\"\n";
  std::ofstream(path("b.csv")) << header << "0,0.1,0.03,0.0754,0.0134,2.54,0.5,0.37,1,\"ok\"\n"
                               << "0.1,0.2,0.03,,,,,0.38,1,\"fit failed, at row 3\"\n";
  const auto keep = path("kept");
  const auto r =
      run("windows-plot --in '" + path("kc0/windows.csv") + "' --in 'kc100=" + path("b.csv") +
          "' --out '" + path("w.png") + "' --keep '" + keep + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(path("w.png")));
  std::ifstream in(fs::path(keep) / "windows.dat");
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    rows.emplace_back(std::istream_iterator<std::string>(words),
                      std::istream_iterator<std::string>());
  }
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"0.05", "76.1", "13.1", "2.62", "0.63", "0.25"}));
  EXPECT_EQ(rows[3], (std::vector<std::string>{"0.15", "NaN", "NaN", "NaN", "NaN", "0.38"}));
  std::ifstream script(fs::path(keep) / "plot.gp");
  const std::string text((std::istreambuf_iterator<char>(script)), {});
  EXPECT_NE(text.find("titles = 'kc0 kc100'"), std::string::npos) << text;

  // a file that is not such a CSV, and a field that is not a number, are named
  std::ofstream(path("bad.csv")) << "from,to\n0,0.1\n";
  auto bad = run("windows-plot --in '" + path("bad.csv") + "' --out '" + path("x.png") + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("bad.csv:1: not a CSV of `sbtool windows --csv`"), std::string::npos)
      << bad.output;
  std::ofstream(path("nan.csv")) << header << "0,0.1,0.03,x7,0.0131,2.62,0.63,0.25,1,ok\n";
  bad = run("windows-plot --in '" + path("nan.csv") + "' --out '" + path("x.png") + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("nan.csv:2: field 4 = 'x7' is not a number"), std::string::npos)
      << bad.output;
  EXPECT_FALSE(fs::exists(path("x.png")));
}

// steady fits each quantity's windows: a fast relaxation settles where its remaining drift meets
// the tolerance (1 % of its mean), a slow one not within the run, a ramp drifts, noise is steady
TEST_F(SbtoolCli, SteadyTellsWhereEachQuantitySettles)
{
  std::ofstream csv(path("windows.csv"));
  csv.precision(10);
  csv << "from_rad,to_rad,H_m,Rc_top_m,W_top_m,beta,gamma,overlap_over_plastic_limit,snapshots,"
         "status\n";
  double w_mean = 0.0;
  for (int k = 0; k < 14; ++k) {
    const double mid = 0.05 + 0.1 * k, sign = k % 2 ? 1.0 : -1.0;
    const double W_mm = 13.0 + 3.0 * std::exp(-(mid - 0.15) / 0.3);
    if (k > 0) w_mean += W_mm / 13.0;
    csv << 0.1 * k << "," << 0.1 * (k + 1) << ",0.036," << 0.0762 + sign * 2e-4 << ","
        << W_mm * 1e-3 << "," << 2.6 - 0.2 * mid + sign * 0.005 << "," << 0.6 + sign * 0.02 << ","
        << 0.42 - 0.07 * std::exp(-(mid - 0.15) / 2.0) << ",1,\"ok\"\n";
  }
  csv.close();
  const auto r =
      run("steady --in 'kc100=" + path("windows.csv") + "' --markdown '" + path("steady.md") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto row = [&](const std::string &name) {
    std::vector<std::string> cells;
    const auto at = r.output.find("| " + name + " |");
    if (at == std::string::npos) return cells;
    std::istringstream line(r.output.substr(at + 1, r.output.find('\n', at) - at - 1));
    for (std::string cell; std::getline(line, cell, '|');)
      cells.push_back(cell.substr(1, cell.size() - 2));
    return cells;
  };
  const auto W = row("W at the top (mm)");
  ASSERT_EQ(W.size(), 9u) << r.output;
  EXPECT_EQ(W[1], "relaxing");
  EXPECT_NEAR(std::stod(W[5]), 0.15 + 0.3 * std::log(3.0 / (0.01 * w_mean)), 2e-3) << W[5];
  EXPECT_NEAR(std::stod(W[2]), 13.0, 1e-3);
  EXPECT_EQ(row("Rc at the top (mm)")[1], "steady");
  EXPECT_EQ(row("Rc at the top (mm)")[5], "0.15");
  EXPECT_EQ(row("beta")[1], "drifting");
  EXPECT_EQ(row("beta")[5], "not within the run");
  EXPECT_EQ(row("gamma")[1], "steady");
  const auto overlap = row("<delta>/delta^p_max");
  ASSERT_EQ(overlap.size(), 9u);
  EXPECT_EQ(overlap[1], "relaxing");
  EXPECT_NE(overlap[5].find("(beyond the run)"), std::string::npos) << overlap[5];
  EXPECT_NE(r.output.find("Not settled within the run (to 1.35 rad): beta, <delta>/delta^p_max."),
            std::string::npos)
      << r.output;
  std::ifstream md(path("steady.md"));
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(md)), {}), r.output);

  // too few windows left after --from is said per quantity, not a crash
  const auto late = run("steady --in '" + path("windows.csv") + "' --from 1.2");
  ASSERT_EQ(late.exit_code, 0) << late.output;
  EXPECT_NE(late.output.find("2 windows from 1.2 rad on: the steady state needs at least 3"),
            std::string::npos)
      << late.output;
  // ... and the run's reach is its last window, even when no quantity could be fitted
  EXPECT_NE(late.output.find("Not settled within the run (to 1.35 rad): Rc at the top (mm), W at "
                             "the top (mm), beta, gamma, <delta>/delta^p_max."),
            std::string::npos)
      << late.output;
}

TEST_F(SbtoolCli, PlotTakesTheGeometryFromTheFit)
{
  if (run("plot --profile /dev/null --out x.png --what omega").output.find("gnuplot not found") !=
      std::string::npos)
    GTEST_SKIP() << "gnuplot is not installed";
  const auto profile = path("synth.csv"), json = path("fit.json"), keep = path("kept");
  ASSERT_EQ(run("synth --out '" + profile + "'").exit_code, 0);
  ASSERT_EQ(run("fit --profile '" + profile + "' " + kGeometry +
                " --base 0.004 --zmin 0.2 --zmax 0.9 --json '" + json + "'")
                .exit_code,
            0);
  const auto r = run("plot --profile '" + profile + "' --fit '" + json + "' --keep '" + keep +
                     "' --out '" + path("bands.png") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // the plotted rows are the fit's: the same z/H, counted from its base, in its range
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  std::vector<double> fitted;
  for (const auto &row : j.at("rows"))
    if (row.at("status") == "ok") fitted.push_back(row.at("z_over_H").get<double>());
  std::vector<double> plotted;
  std::ifstream dat(keep + "/bands.dat");
  for (std::string line; std::getline(dat, line);)
    if (!line.empty() && line[0] != '#') plotted.push_back(std::stod(line));
  ASSERT_EQ(plotted.size(), fitted.size());
  ASSERT_FALSE(fitted.empty());
  for (std::size_t i = 0; i < fitted.size(); ++i) EXPECT_NEAR(plotted[i], fitted[i], 1e-9);
  EXPECT_GE(plotted.front(), 0.2 - 1e-9);
  EXPECT_LE(plotted.back(), 0.9 + 1e-9);

  const auto both = run("plot --profile '" + profile + "' --fit '" + json + "' --H 0.03 --out '" +
                        path("x.png") + "'");
  EXPECT_EQ(both.exit_code, 2) << both.output;
  EXPECT_NE(both.output.find("excludes"), std::string::npos) << both.output;
  const auto missing = run("plot --profile '" + profile + "' --fit '" + path("none.json") +
                           "' --out '" + path("y.png") + "'");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("none.json: cannot open fit JSON"), std::string::npos)
      << missing.output;
  EXPECT_FALSE(fs::exists(path("y.png")));
}

// --- sbtool fields ------------------------------------------------------------------------------

constexpr double kRot = 0.5;    // rad/s
constexpr double kGrain = 4e-6; // kg
constexpr double kRho = 1400.0; // kg/m^3

// The omega(r, z) of a profile CSV written by `sbtool synth`, on its grid.
struct GridProfile {
  splitbottom::test::ChunkGrid grid;
  std::map<std::pair<std::size_t, std::size_t>, double> omega; // (ir, iz)
};

GridProfile read_synth_csv(const std::string &path)
{
  std::ifstream in(path);
  std::vector<std::array<double, 3>> rows; // r, z, omega
  bool header = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      EXPECT_EQ(line, "r,z,omega,sigma");
      header = true;
      continue;
    }
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    std::array<double, 3> v{};
    fields >> v[0] >> v[1] >> v[2];
    rows.push_back(v);
  }
  GridProfile p;
  for (const auto &v : rows) {
    p.grid.r_m.push_back(v[0]);
    p.grid.z_m.push_back(v[1]);
  }
  for (auto *axis : {&p.grid.r_m, &p.grid.z_m}) {
    std::sort(axis->begin(), axis->end());
    axis->erase(std::unique(axis->begin(), axis->end()), axis->end());
  }
  auto index = [](const std::vector<double> &axis, double x) {
    return static_cast<std::size_t>(std::lower_bound(axis.begin(), axis.end(), x) - axis.begin());
  };
  for (const auto &v : rows) p.omega[{index(p.grid.r_m, v[0]), index(p.grid.z_m, v[1])}] = v[2];
  return p;
}

// A chunk file with the synth profile as its velocity field below the synth H, empty rows above
// it, and a first block that is start-up transient (everything still at rest). Blocks k >= 1
// scatter by +-0.01 about the profile. Block k is written at timestep 1000 (k + 1).
std::string chunks_from_synth(const GridProfile &p, int n_blocks, int extra_rows = 6)
{
  auto grid = p.grid;
  const std::size_t n_z = grid.z_m.size();
  const double dz = grid.z_m[1] - grid.z_m[0];
  for (int j = 0; j < extra_rows; ++j) grid.z_m.push_back(grid.z_m.back() + dz);
  return splitbottom::test::chunk_file_text(
      grid, n_blocks, 1000, 1000, [&](int k, std::size_t ir, std::size_t iz) {
        splitbottom::test::ChunkBinValues v;
        if (iz >= n_z) return v;
        const double omega = k == 0 ? 0.0 : p.omega.at({ir, iz}) + (k % 2 ? 0.01 : -0.01);
        v.count = 3.0;
        v.density = kRho;
        v.mass = kGrain;
        v.mvphi = kGrain * omega * kRot * grid.r_m[ir];
        return v;
      });
}

void write_file(const std::string &path, const std::string &text)
{
  std::ofstream(path) << text;
}

TEST_F(SbtoolCli, FieldsThenFitWithAutoH)
{
  const auto synth = path("synth.csv"), chunks = path("omega_rz.txt");
  ASSERT_EQ(run("synth --beta 2.3 --seed 5 --out '" + synth + "'").exit_code, 0);
  write_file(chunks, chunks_from_synth(read_synth_csv(synth), 5));

  const auto profile = path("profile.csv"), fields = path("fields.json");
  auto r = run("fields --chunks '" + chunks + "' --rot 0.5 --skip-blocks 1 --out '" + profile +
               "' --json '" + fields + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("H = 0.0365 m"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("blocks used: 4 (skipped 1)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bins kept: 792 of 1056"), std::string::npos) << r.output;
  std::ifstream fin(fields);
  const auto fj = nlohmann::json::parse(fin);
  EXPECT_EQ(fj["filling_height"]["status"], "ok");
  EXPECT_NEAR(fj["filling_height"]["H_m"].get<double>(), 0.0365, 1e-9);
  EXPECT_EQ(fj["blocks"]["used"], 4);
  EXPECT_EQ(fj["bins"]["kept"], 792);

  const auto fit = path("fit.json");
  r = run("fit --profile '" + profile + "' --H auto --fields '" + fields + "' --Rs 0.085 --json '" +
          fit + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("H = 0.0365"), std::string::npos) << r.output;
  std::ifstream in(fit);
  const auto j = nlohmann::json::parse(in);
  EXPECT_NEAR(j["H_m"].get<double>(), 0.0365, 1e-9);
  EXPECT_NEAR(j["unger"]["parameters"]["beta"]["value"].get<double>(), 2.3, 0.05) << j.dump(2);
  // no glued bottom in these fields: the default base is the floor, and says so; auto refuses
  EXPECT_CONTAINS(r.output, "base z0 = 0 m (the floor: ");
  EXPECT_EQ(j["base_height_m"].get<double>(), 0.0);
  r = run("fit --profile '" + profile + "' --H auto --fields '" + fields +
          "' --Rs 0.085 --base auto");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "no base.height_m for --base auto");
  // with a measured base, auto is the default and fit.json records it; --base floor overrides
  auto with_base = fj;
  with_base["base"] = {{"height_m", 0.002}};
  write_file(path("fields-base.json"), with_base.dump());
  r = run("fit --profile '" + profile + "' --H auto --fields '" + path("fields-base.json") +
          "' --Rs 0.085 --json '" + path("fit-base.json") + "'");
  EXPECT_LE(r.exit_code, 1) << r.output;
  EXPECT_CONTAINS(r.output, "base z0 = 0.002 m (the top of the glued bottom layer");
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(path("fit-base.json")))["base_height_m"], 0.002);
  r = run("fit --profile '" + profile + "' --H auto --fields '" + path("fields-base.json") +
          "' --Rs 0.085 --base floor");
  EXPECT_CONTAINS(r.output, "base z0 = 0 m (the floor)");
  r = run("fit --profile '" + profile + "' --H 0.0365 --Rs 0.085 --base -1");
  EXPECT_EQ(r.exit_code, 2) << r.output;

  // --Rs auto: the chunks alone do not say the cell; a run's fields JSON does
  r = run("fit --profile '" + profile + "' --H auto --fields '" + fields + "' --Rs auto");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no cell.split_radius_m for --Rs auto"), std::string::npos) << r.output;
  auto with_cell = fj;
  with_cell["cell"] = {{"split_radius_m", 0.085}};
  write_file(path("cell.json"), with_cell.dump());
  r = run("fit --profile '" + profile + "' --H auto --fields '" + path("cell.json") +
          "' --Rs auto --json '" + path("fit-auto.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Rs = 0.085 m (from"), std::string::npos) << r.output;
  std::ifstream in_auto(path("fit-auto.json"));
  EXPECT_EQ(nlohmann::json::parse(in_auto)["unger"], j["unger"]);
}

TEST_F(SbtoolCli, FieldsSkipsByTime)
{
  const auto synth = path("synth.csv"), chunks = path("omega_rz.txt");
  ASSERT_EQ(run("synth --nr 12 --nz 6 --out '" + synth + "'").exit_code, 0);
  write_file(chunks, chunks_from_synth(read_synth_csv(synth), 5));
  const std::string base =
      "fields --chunks '" + chunks + "' --rot 0.5 --out '" + path("p.csv") + "'";
  // Block 1 averages steps 1000-2000: with dt = 1e-4 s it starts at 0.1 s.
  auto r = run(base + " --timestep 1e-4 --skip-time 0.1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("blocks used: 4 (skipped 1), steps 2000-5000 (t = 0.2-0.5 s)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(run(base + " --skip-time 0.1").exit_code, 2); // no --timestep
  EXPECT_EQ(run(base + " --timestep 1e-4 --skip-time 0.1 --skip-blocks 1").exit_code, 2);
  r = run(base + " --timestep 1e-4 --skip-time 9");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("all 5 blocks skipped"), std::string::npos) << r.output;
}

// A run folder: omega_rz.txt and the SHEAR line (rot 0.5 rad/s, dt 1e-4 s). Block k averages
// steps 1000 k to 1000 (k + 1), i.e. starts at 0.05 k rad.
TEST_F(SbtoolCli, FieldsReadsARunFolder)
{
  const auto synth = path("synth.csv");
  ASSERT_EQ(run("synth --nr 12 --nz 6 --out '" + synth + "'").exit_code, 0);
  const auto folder = dir_ / "kc0";
  fs::create_directories(folder);
  write_file((folder / "omega_rz.txt").string(), chunks_from_synth(read_synth_csv(synth), 6));
  splitbottom::test::write_text(folder / "screen.txt",
                                "LAMMPS (4 Feb 2025)\n" +
                                    splitbottom::test::shear_line(0, 0.5, 1e-4, 6000, "0.3"));
  const std::string base = "fields --run '" + folder.string() + "' --out '" + path("p.csv") + "'";

  // the default skips the first 0.1 rad: blocks 0 and 1
  auto r = run(base + " --json '" + path("f.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rot = 0.5 rad/s, dt = 0.0001 s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("screen.txt:2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("skipping the first 0.1 rad of rotation"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("blocks used: 4 (skipped 2), steps 3000-6000 (t = 0.3-0.6 s)"),
            std::string::npos)
      << r.output;
  std::ifstream in(path("f.json"));
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["timestep_s"].get<double>(), 1e-4);
  EXPECT_EQ(j["rotation_rate_rad_per_s"].get<double>(), 0.5);

  r = run(base + " --skip-angle 0.25"); // blocks 5 on
  EXPECT_NE(r.output.find("blocks used: 1 (skipped 5)"), std::string::npos) << r.output;
  r = run(base + " --skip-angle 0");
  EXPECT_NE(r.output.find("blocks used: 6 (skipped 0)"), std::string::npos) << r.output;
  r = run(base + " --skip-blocks 1"); // instead of the default angle
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("blocks used: 5 (skipped 1)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("skipping the first"), std::string::npos) << r.output;

  // --skip-angle works with --chunks too, given the time step
  const std::string chunks = "fields --chunks '" + (folder / "omega_rz.txt").string() +
                             "' --rot 0.5 --out '" + path("p.csv") + "'";
  r = run(chunks + " --timestep 1e-4 --skip-angle 0.1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("blocks used: 4 (skipped 2)"), std::string::npos) << r.output;
  r = run(chunks + " --skip-angle 0.1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--skip-angle needs --timestep"), std::string::npos) << r.output;

  // what --run replaces cannot be given with it
  EXPECT_EQ(run(base + " --rot 0.5").exit_code, 2);
  EXPECT_EQ(run(base + " --timestep 1e-4").exit_code, 2);
  EXPECT_EQ(run(base + " --chunks x.txt").exit_code, 2);
  EXPECT_EQ(run(base + " --skip-angle 0.1 --skip-time 1").exit_code, 2);
  EXPECT_EQ(run("fields --run '" + path("nowhere") + "' --out x.csv").exit_code, 2);
  r = run("fields --out '" + path("p.csv") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--chunks FILE --rot RATE, or --run DIR"), std::string::npos);

  fs::remove(folder / "screen.txt");
  r = run(base);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no SHEAR line"), std::string::npos) << r.output;
  splitbottom::test::write_text(folder / "log.lammps",
                                splitbottom::test::shear_line(0, 0.5, 1e-4, 6000, "0.3"));
  EXPECT_EQ(run(base).exit_code, 0); // log.lammps does as well
  fs::remove(folder / "omega_rz.txt");
  r = run(base);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("omega_rz.txt: cannot open"), std::string::npos) << r.output;
}

TEST_F(SbtoolCli, FieldsRejectsBadInput)
{
  const std::string out = " --rot 0.5 --out '" + path("p.csv") + "'";
  auto r = run("fields --chunks '" + path("missing.txt") + "'" + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("missing.txt: cannot open"), std::string::npos) << r.output;

  const auto synth = path("synth.csv");
  ASSERT_EQ(run("synth --nr 12 --nz 6 --out '" + synth + "'").exit_code, 0);
  r = run("fields --chunks '" + synth + "'" + out); // synth CSV: comments, no chunk header
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("synth.csv:2: not fix ave/chunk output"), std::string::npos) << r.output;

  const auto header_only = path("empty_run.txt");
  write_file(header_only, splitbottom::test::chunk_header());
  r = run("fields --chunks '" + header_only + "'" + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no blocks"), std::string::npos) << r.output;

  EXPECT_EQ(run("fields --chunks x.txt --out p.csv").exit_code, 2);          // no --rot
  EXPECT_EQ(run("fields --chunks x.txt --rot -1 --out p.csv").exit_code, 2); // negative rot
  EXPECT_EQ(run("fields --chunks x.txt --rot 1 --min-blocks 1 --out p.csv").exit_code, 2);
}

TEST_F(SbtoolCli, FieldsTruncatedFileFailsUnlessAllowed)
{
  const auto synth = path("synth.csv"), chunks = path("omega_rz.txt");
  ASSERT_EQ(run("synth --nr 12 --nz 6 --out '" + synth + "'").exit_code, 0);
  auto text = chunks_from_synth(read_synth_csv(synth), 6);
  text.resize(text.size() - 200); // killed while writing the last block
  write_file(chunks, text);
  const std::string base =
      "fields --chunks '" + chunks + "' --rot 0.5 --out '" + path("p.csv") + "'";
  auto r = run(base);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("omega_rz.txt:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("incomplete last block"), std::string::npos) << r.output;
  r = run(base + " --skip-blocks 1 --allow-incomplete --json '" + path("f.json") + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("blocks used: 4 (skipped 1)"), std::string::npos) << r.output;
  std::ifstream in(path("f.json"));
  EXPECT_TRUE(nlohmann::json::parse(in)["blocks"].contains("dropped_incomplete_block"));
}

TEST_F(SbtoolCli, FieldsWithoutSurfaceExitsOneAndFitRefusesAutoH)
{
  const auto synth = path("synth.csv"), chunks = path("omega_rz.txt");
  ASSERT_EQ(run("synth --nr 12 --nz 6 --out '" + synth + "'").exit_code, 0);
  write_file(chunks, chunks_from_synth(read_synth_csv(synth), 4, 0)); // full to the top bin
  const auto profile = path("p.csv"), fields = path("f.json");
  auto r = run("fields --chunks '" + chunks + "' --rot 0.5 --out '" + profile + "' --json '" +
               fields + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("no_surface"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(profile)); // written anyway
  ASSERT_TRUE(fs::exists(fields));

  const std::string fit = "fit --profile '" + profile + "' --Rs 0.085";
  r = run(fit + " --H auto --fields '" + fields + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no filling height"), std::string::npos) << r.output;
  r = run(fit + " --H auto");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--H auto needs --fields"), std::string::npos) << r.output;
  EXPECT_EQ(run(fit + " --H 0.0365 --fields '" + fields + "'").exit_code, 2);
  EXPECT_EQ(run(fit + " --H automatic").exit_code, 2);
}

} // namespace
