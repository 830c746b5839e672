// The base of the flow (the top of the glued bottom layer) and the band laws measured from it.

#include "splitbottom/band/band_analysis.hpp"
#include "splitbottom/band/synthetic_profile.hpp"
#include "splitbottom/fields/base_height.hpp"
#include "splitbottom/io/run_parameters.hpp"

#include "dump_file_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace splitbottom {
namespace {

void add_grain(ParticleFrame &f, std::int64_t type, double radius, double z)
{
  f.id.push_back(static_cast<std::int64_t>(f.id.size()) + 1);
  f.type.push_back(type);
  f.radius_m.push_back(radius);
  f.z_m.push_back(z);
}

TEST(BaseHeight, IsTheMeanTopOfTheGluedGrainsOnTheFloor)
{
  ParticleFrame f;
  f.source = "synthetic";
  add_grain(f, 2, 1.0e-3, 1.0e-3);  // static glued, on the floor: top 2.0 mm
  add_grain(f, 3, 1.2e-3, 1.25e-3); // rotating glued, 0.05 mm above the floor: top 2.45 mm
  add_grain(f, 3, 0.8e-3, 4.0e-3);  // glued to the outer wall, higher up: not the bottom
  add_grain(f, 1, 0.8e-3, 0.8e-3);  // a mobile grain on the floor: not glued
  const auto b = measure_base_height(f, 0.4e-3);
  EXPECT_EQ(b.grains, 2u);
  EXPECT_NEAR(b.height_m, 0.5 * (2.0e-3 + 2.45e-3), 1e-15);
  EXPECT_NEAR(b.spread_m, 0.225e-3, 1e-12);
  // a gap too small for the raised grain leaves it out
  EXPECT_NEAR(measure_base_height(f, 0.01e-3).height_m, 2.0e-3, 1e-15);
  EXPECT_THROW(measure_base_height(f, 0.0), std::invalid_argument);
  ParticleFrame mobile_only;
  mobile_only.source = "mobile.dump";
  add_grain(mobile_only, 1, 1e-3, 1e-3);
  try {
    measure_base_height(mobile_only, 0.4e-3);
    FAIL() << "no glued bottom, no base";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("mobile.dump"), std::string::npos) << e.what();
  }
}

TEST(BandAnalysis, MeasuresHeightsFromTheBase)
{
  // a band whose laws hold in z - z0 over the depth H - z0 (a flow on a layer 2.2 mm thick)
  constexpr double z0 = 2.2e-3;
  SyntheticBand band;
  band.H_m = 0.0365 - z0;
  band.noise = 0.002;
  auto profile = make_synthetic_profile(band);
  for (auto &s : profile) s.z_m += z0;
  BandAnalysisOptions o;
  o.H_m = 0.0365;
  o.Rs_m = band.Rs_m;
  o.base_height_m = z0;
  const auto a = analyse_band(profile, o);
  ASSERT_TRUE(a.ok()) << a.unger.reason << a.ries.reason;
  EXPECT_NEAR(a.unger.value("beta"), band.beta, 0.05);
  EXPECT_NEAR(a.ries.value("gamma"), band.gamma, 0.05);
  EXPECT_NEAR(a.ries.value("Wtop"), band.Wtop_m, 3e-4);
  EXPECT_DOUBLE_EQ(a.depth_m(), 0.0365 - z0);
  // from the floor, the same band reads as another one: the offset is what the fits see
  o.base_height_m = 0.0;
  const auto floor = analyse_band(profile, o);
  ASSERT_TRUE(floor.ok());
  EXPECT_GT(std::abs(floor.unger.value("beta") - band.beta), 0.1);
  EXPECT_GT(std::abs(floor.ries.value("gamma") - band.gamma), 0.05);
  // a base at or above the surface is refused
  o.base_height_m = 0.0365;
  EXPECT_THROW(analyse_band(profile, o), std::invalid_argument);
  o.base_height_m = -1e-3;
  EXPECT_THROW(analyse_band(profile, o), std::invalid_argument);
}

TEST(RunParameters, ReadsTheDecksParameterFile)
{
  std::istringstream in(test::run_parameters_text(50, 0.5, 1e-4, 6000, 500));
  const auto p = parse_run_parameters(in, "parameters.txt");
  EXPECT_EQ(p.law.k1_N_per_m, 100.0);
  EXPECT_EQ(p.law.kp_N_per_m, 500.0);
  EXPECT_EQ(p.law.kc_N_per_m, 50.0);
  EXPECT_EQ(p.law.phi_f, 0.05);
  EXPECT_EQ(p.normal_model, "luding/fn");
  EXPECT_EQ(p.tangential, "viscous");
  EXPECT_FALSE(p.kt_N_per_m);
  EXPECT_EQ(p.mobile_grains, 1439);
  EXPECT_NEAR(p.glued_fraction(), 691.0 / 2130.0, 1e-12);
  EXPECT_EQ(p.steps, 6000);
  EXPECT_EQ(p.label(), "kp500 viscous luding/fn");
}

constexpr double kPi = 3.14159265358979323846;

TEST(RunParameters, ReadsTheSectorsOfTheCell)
{
  const std::string ring = test::run_parameters_text(50, 0.5, 1e-4, 6000, 500);
  {
    std::istringstream in(ring); // runs made before the decks had sectors: the whole ring
    EXPECT_EQ(parse_run_parameters(in, "parameters.txt").cell.sectors, 1);
  }
  const auto at = ring.find("cell.scale=");
  ASSERT_NE(at, std::string::npos);
  auto with = [&](const std::string &line) {
    std::string text = ring;
    text.insert(at, line);
    return text;
  };
  {
    std::istringstream in(with("cell.sectors=4\n"));
    const auto p = parse_run_parameters(in, "parameters.txt");
    EXPECT_EQ(p.cell.sectors, 4);
    EXPECT_NEAR(p.cell.azimuth_rad(), 0.5 * kPi, 1e-15);
  }
  for (const char *bad : {"cell.sectors=0\n", "cell.sectors=two\n"}) {
    std::istringstream in(with(bad));
    try {
      parse_run_parameters(in, "run/parameters.txt");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::runtime_error &e) {
      EXPECT_NE(std::string(e.what()).find("cell.sectors"), std::string::npos) << e.what();
    }
  }
}

TEST(RunParameters, NamesTheBadEntry)
{
  const std::string good = test::run_parameters_text(50, 0.5, 1e-4, 6000, 500);
  auto message = [&](const std::string &from, const std::string &to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::istringstream in(text);
    try {
      parse_run_parameters(in, "run/parameters.txt");
    } catch (const std::runtime_error &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("law.kp_N_per_m=500", "law.kp_N_per_m=90"),
            "run/parameters.txt: contact law: need 0 < k1 < kp, got k1 = 100 N/m, kp = 90 N/m");
  EXPECT_EQ(message("law.phi_f=0.05\n", ""), "run/parameters.txt: no entry 'law.phi_f'");
  EXPECT_EQ(message("law.tangential=viscous", "law.tangential=sticky"),
            "run/parameters.txt: law.tangential = 'sticky' is not viscous or spring");
  EXPECT_EQ(message("time.timestep_s=", "time.timestep_s=-"),
            "run/parameters.txt: time.timestep_s = -0.0001 must be > 0");
  EXPECT_EQ(message("grains.mobile=1439", "grains.mobile=1439.5"),
            "run/parameters.txt: grains.mobile = '1439.5' is not a count");
}

} // namespace
} // namespace splitbottom
