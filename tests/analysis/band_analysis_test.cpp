#include "splitbottom/band/band_analysis.hpp"
#include "splitbottom/band/synthetic_profile.hpp"
#include "splitbottom/reports/band_report.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace splitbottom {
namespace {

BandAnalysisOptions options_for(const SyntheticBand &band)
{
  BandAnalysisOptions o;
  o.H_m = band.H_m;
  o.Rs_m = band.Rs_m;
  return o;
}

TEST(SyntheticProfile, IsDeterministicPerSeed)
{
  SyntheticBand band;
  const auto a = make_synthetic_profile(band);
  const auto b = make_synthetic_profile(band);
  band.seed = 2;
  const auto c = make_synthetic_profile(band);
  ASSERT_EQ(a.size(), 44u * 18u);
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].omega, b[i].omega);
    differs = differs || a[i].omega != c[i].omega;
  }
  EXPECT_TRUE(differs);
}

TEST(SyntheticProfile, RejectsInconsistentSettings)
{
  SyntheticBand band;
  band.noise = 0.0;
  EXPECT_THROW(make_synthetic_profile(band), std::invalid_argument);
  band = SyntheticBand{};
  band.H_m = band.Rs_m;
  EXPECT_THROW(make_synthetic_profile(band), std::invalid_argument);
}

TEST(BandAnalysis, RecoversTheSyntheticBand)
{
  SyntheticBand band; // the paper's Bo = 0 case
  const auto a = analyse_band(make_synthetic_profile(band), options_for(band));
  EXPECT_DOUBLE_EQ(a.zmin_over_H, 0.1);
  EXPECT_DOUBLE_EQ(a.zmax_over_H, 1.0);
  // Rows at z/H = (j + 1/2)/18: the two lowest lie below 0.1.
  EXPECT_EQ(a.rows_outside_range, 2u);
  ASSERT_EQ(a.rows.size(), 16u);
  EXPECT_EQ(a.rows_ok(), 16u);
  for (std::size_t i = 1; i < a.rows.size(); ++i) EXPECT_GT(a.rows[i].z_m, a.rows[i - 1].z_m);
  ASSERT_TRUE(a.ok()) << a.unger.reason << " / " << a.ries.reason;
  EXPECT_LT(std::abs(a.unger.value("beta") - band.beta), 3.0 * a.unger.error("beta"));
  EXPECT_LT(std::abs(a.ries.value("Wtop") - band.Wtop_m), 3.0 * a.ries.error("Wtop"));
  EXPECT_LT(std::abs(a.ries.value("gamma") - band.gamma), 3.0 * a.ries.error("gamma"));
}

TEST(BandAnalysis, RangeSelectsRows)
{
  SyntheticBand band;
  auto o = options_for(band);
  o.zmin_over_H = 0.1;
  o.zmax_over_H = 0.6;
  const auto a = analyse_band(make_synthetic_profile(band), o);
  for (const auto &row : a.rows) {
    EXPECT_GE(row.z_m / band.H_m, 0.1);
    EXPECT_LE(row.z_m / band.H_m, 0.6);
  }
  EXPECT_EQ(a.rows.size() + a.rows_outside_range, 18u);
  EXPECT_TRUE(a.ok());
}

TEST(BandAnalysis, RowsAgainstTheWallAreReportedAndSkipped)
{
  // Radial data from 70 mm: above z/H ~ 0.35 the band (Rc down to 75 mm, W up to 12 mm) reaches
  // the inner end of the data.
  SyntheticBand band;
  band.r_min_m = 0.070;
  band.n_r = 18;
  const auto a = analyse_band(make_synthetic_profile(band), options_for(band));
  std::size_t at_wall = 0;
  for (const auto &row : a.rows) {
    if (row.erf.status == FitStatus::band_at_wall) {
      ++at_wall;
      EXPECT_FALSE(row.erf.reason.empty());
      EXPECT_TRUE(row.erf.parameters.empty());
    }
  }
  EXPECT_GT(at_wall, 3u);
  EXPECT_LT(a.rows_ok(), a.rows.size());
  EXPECT_GE(a.rows_ok(), 2u);
  // The global fits use only the rows that fitted.
  ASSERT_TRUE(a.unger.ok()) << a.unger.reason;
  EXPECT_EQ(a.unger.dof, static_cast<int>(a.rows_ok()) - 1);
}

TEST(BandAnalysis, NoBandAnywhereFailsWithReasons)
{
  SyntheticBand band;
  band.A2 = 0.0;
  const auto a = analyse_band(make_synthetic_profile(band), options_for(band));
  EXPECT_EQ(a.rows_ok(), 0u);
  for (const auto &row : a.rows) EXPECT_EQ(row.erf.status, FitStatus::no_band) << row.erf.reason;
  EXPECT_FALSE(a.ok());
  EXPECT_EQ(a.unger.status, FitStatus::too_few_points);
  EXPECT_NE(a.unger.reason.find("0 of 16 rows"), std::string::npos) << a.unger.reason;
  EXPECT_EQ(a.ries.status, FitStatus::too_few_points);
}

TEST(BandAnalysis, InvalidOptionsThrow)
{
  const auto profile = make_synthetic_profile(SyntheticBand{});
  BandAnalysisOptions o;
  o.H_m = 0.0365;
  o.Rs_m = 0.085;
  o.zmin_over_H = 0.8;
  o.zmax_over_H = 0.2;
  EXPECT_THROW(analyse_band(profile, o), std::invalid_argument);
  o.zmin_over_H = 0.1;
  o.zmax_over_H = 1.0;
  o.Rs_m = 0.03;
  EXPECT_THROW(analyse_band(profile, o), std::invalid_argument);
  o.Rs_m = 0.085;
  o.H_m = -1.0;
  EXPECT_THROW(analyse_band(profile, o), std::invalid_argument);
}

TEST(BandReport, JsonCarriesFitsAndFailures)
{
  SyntheticBand band;
  band.r_min_m = 0.070;
  band.n_r = 18;
  const auto a = analyse_band(make_synthetic_profile(band), options_for(band));
  const auto j = nlohmann::json::parse(band_analysis_json(a));
  EXPECT_DOUBLE_EQ(j.at("H_m").get<double>(), band.H_m);
  EXPECT_DOUBLE_EQ(j.at("z_over_H_range").at(1).get<double>(), 1.0);
  EXPECT_EQ(j.at("unger").at("status"), "ok");
  EXPECT_NEAR(j.at("unger").at("parameters").at("beta").at("value").get<double>(),
              a.unger.value("beta"), 1e-12);
  bool saw_failure = false;
  for (const auto &row : j.at("rows")) {
    if (row.at("status") == "ok") {
      EXPECT_TRUE(row.at("parameters").contains("Rc"));
    } else {
      saw_failure = true;
      EXPECT_FALSE(row.contains("parameters"));
      EXPECT_FALSE(row.at("reason").get<std::string>().empty());
    }
  }
  EXPECT_TRUE(saw_failure);
}

TEST(BandReport, OptionsComeBackFromTheJson)
{
  SyntheticBand band;
  auto o = options_for(band);
  o.base_height_m = 0.0022;
  o.zmin_over_H = 0.15;
  o.zmax_over_H = 0.8;
  std::istringstream json(band_analysis_json(analyse_band(make_synthetic_profile(band), o)));
  const auto back = parse_band_options_json(json, "fit.json");
  EXPECT_EQ(back.H_m, o.H_m);
  EXPECT_EQ(back.Rs_m, o.Rs_m);
  EXPECT_EQ(back.base_height_m, o.base_height_m);
  EXPECT_EQ(back.zmin_over_H, o.zmin_over_H);
  EXPECT_EQ(back.zmax_over_H, o.zmax_over_H);
}

TEST(BandReport, OptionsReaderNamesTheFileAndTheMissingEntry)
{
  auto message = [](const std::string &text) {
    std::istringstream in(text);
    try {
      parse_band_options_json(in, "run/fit.json");
    } catch (const std::runtime_error &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{\"H_m\": 0.03").find("run/fit.json: not a JSON object"), std::string::npos);
  const auto no_base = message(R"({"H_m": 0.03, "Rs_m": 0.085, "z_over_H_range": [0.1, 1]})");
  EXPECT_NE(no_base.find("run/fit.json: no number 'base_height_m'"), std::string::npos) << no_base;
  const auto bad_range =
      message(R"({"H_m": 0.03, "Rs_m": 0.085, "base_height_m": 0, "z_over_H_range": [0.1]})");
  EXPECT_NE(bad_range.find("z_over_H_range"), std::string::npos) << bad_range;
  EXPECT_THROW(read_band_options_json("/nonexistent/fit.json"), std::runtime_error);
}

TEST(BandReport, CsvHasOneLinePerRowAndNoNaN)
{
  SyntheticBand band;
  band.r_min_m = 0.070;
  band.n_r = 18;
  const auto a = analyse_band(make_synthetic_profile(band), options_for(band));
  std::ostringstream out;
  write_band_rows_csv(out, a);
  const std::string csv = out.str();
  EXPECT_EQ(
      csv.rfind("z,z_over_H,status,A1,A1_err,A2,A2_err,Rc,Rc_err,W,W_err,chi2,dof,reason\n", 0),
      0u);
  std::size_t lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, a.rows.size() + 1);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_NE(csv.find("band_at_wall"), std::string::npos);
}

TEST(BandReport, SummaryNamesTheResults)
{
  SyntheticBand band;
  const auto a = analyse_band(make_synthetic_profile(band), options_for(band));
  const auto s = band_analysis_summary(a);
  EXPECT_NE(s.find("Unger: beta = "), std::string::npos) << s;
  EXPECT_NE(s.find("Ries:  Wtop = "), std::string::npos) << s;
  EXPECT_NE(s.find("16 of 16 rows fitted"), std::string::npos) << s;
}

} // namespace
} // namespace splitbottom
