#include "splitbottom/band/erf_profile_fit.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace splitbottom {
namespace {

using test::erf_samples;
using test::expect_clean_failure;

// A mid-height row of the full-size cell: band at 80 mm, 6 mm wide, bins every 2 mm.
const ErfParameters kTruth{0.5, 0.5, 0.080, 0.006};
constexpr double kRmin = 0.020, kRmax = 0.105;
constexpr int kBins = 44;

TEST(ErfProfileFit, RecoversParametersWithinThreeStandardErrors)
{
  std::mt19937_64 rng(12345);
  const auto samples = erf_samples(kTruth, kRmin, kRmax, kBins, 0.01, &rng);
  const auto fit = fit_erf_profile(samples);
  ASSERT_TRUE(fit.ok()) << fit.reason;
  EXPECT_EQ(fit.dof, kBins - 4);
  EXPECT_TRUE(fit.reason.empty());
  const double truth[] = {kTruth.A1, kTruth.A2, kTruth.Rc_m, kTruth.W_m};
  const char *names[] = {"A1", "A2", "Rc", "W"};
  for (int k = 0; k < 4; ++k) {
    const auto &p = fit.at(names[k]);
    EXPECT_GT(p.error, 0.0) << names[k];
    EXPECT_LT(std::abs(p.value - truth[k]), 3.0 * p.error) << names[k] << " = " << p.value;
  }
  // Errors of the right size: a 1% noise on a unit step locates a 6 mm band to well below 1 mm.
  EXPECT_LT(fit.error("Rc"), 2e-4);
  EXPECT_LT(fit.error("W"), 4e-4);
  EXPECT_NEAR(fit.reduced_chi2(), 1.0, 0.5);
}

TEST(ErfProfileFit, NoiseFreeProfileIsRecoveredExactly)
{
  const auto samples = erf_samples(kTruth, kRmin, kRmax, kBins, 0.01, nullptr);
  const auto fit = fit_erf_profile(samples);
  ASSERT_TRUE(fit.ok()) << fit.reason;
  EXPECT_NEAR(fit.value("A1"), kTruth.A1, 1e-9);
  EXPECT_NEAR(fit.value("A2"), kTruth.A2, 1e-9);
  EXPECT_NEAR(fit.value("Rc"), kTruth.Rc_m, 1e-11);
  EXPECT_NEAR(fit.value("W"), kTruth.W_m, 1e-11);
  EXPECT_LT(fit.chi2, 1e-12);
}

TEST(ErfProfileFit, DecreasingStepKeepsWidthPositive)
{
  const ErfParameters falling{0.5, -0.5, 0.060, 0.004};
  std::mt19937_64 rng(7);
  const auto fit = fit_erf_profile(erf_samples(falling, kRmin, kRmax, kBins, 0.01, &rng));
  ASSERT_TRUE(fit.ok()) << fit.reason;
  EXPECT_GT(fit.value("W"), 0.0);
  EXPECT_NEAR(fit.value("A2"), -0.5, 3.0 * fit.error("A2"));
  EXPECT_NEAR(fit.value("W"), falling.W_m, 3.0 * fit.error("W"));
  EXPECT_NEAR(fit.value("Rc"), falling.Rc_m, 3.0 * fit.error("Rc"));
}

TEST(ErfProfileFit, InputOrderDoesNotMatter)
{
  std::mt19937_64 rng(99);
  auto samples = erf_samples(kTruth, kRmin, kRmax, kBins, 0.01, &rng);
  const auto sorted_fit = fit_erf_profile(samples);
  std::shuffle(samples.begin(), samples.end(), rng);
  const auto shuffled_fit = fit_erf_profile(samples);
  ASSERT_TRUE(sorted_fit.ok() && shuffled_fit.ok());
  EXPECT_NEAR(sorted_fit.value("Rc"), shuffled_fit.value("Rc"), 1e-10);
  EXPECT_NEAR(sorted_fit.value("W"), shuffled_fit.value("W"), 1e-10);
}

TEST(ErfProfileFit, InitialGuessIsCloseToTheTruth)
{
  std::mt19937_64 rng(3);
  const auto g = erf_initial_guess(erf_samples(kTruth, kRmin, kRmax, kBins, 0.02, &rng));
  EXPECT_NEAR(g.A1, kTruth.A1, 0.05);
  EXPECT_NEAR(g.A2, kTruth.A2, 0.05);
  EXPECT_NEAR(g.Rc_m, kTruth.Rc_m, 0.5 * kTruth.W_m);
  EXPECT_NEAR(g.W_m, kTruth.W_m, 0.3 * kTruth.W_m);
}

// Over many noise realisations (value - truth)/error must look like a unit normal: errors that are
// too small or too large both fail this.
void check_pulls(SigmaScale scale)
{
  constexpr int kRealisations = 200;
  std::mt19937_64 rng(2024);
  ErfFitOptions options;
  options.sigma_scale = scale;
  const double truth[] = {kTruth.A1, kTruth.A2, kTruth.Rc_m, kTruth.W_m};
  std::vector<std::vector<double>> pulls(4);
  for (int k = 0; k < kRealisations; ++k) {
    const auto fit = fit_erf_profile(erf_samples(kTruth, kRmin, kRmax, kBins, 0.01, &rng), options);
    ASSERT_TRUE(fit.ok()) << "realisation " << k << ": " << fit.reason;
    for (int j = 0; j < 4; ++j)
      pulls[j].push_back((fit.parameters[j].value - truth[j]) / fit.parameters[j].error);
  }
  for (int j = 0; j < 4; ++j) {
    const auto st = test::pull_stats(pulls[j]);
    SCOPED_TRACE(testing::Message()
                 << "parameter " << j << ": pull mean " << st.mean << ", sd " << st.sd);
    EXPECT_GT(st.sd, 0.7);
    EXPECT_LT(st.sd, 1.4);
    EXPECT_LT(std::abs(st.mean), 0.3); // no bias beyond ~4 standard errors of the mean
  }
}

TEST(ErfProfileFit, PullsHaveUnitWidthWithRelativeSigma)
{
  check_pulls(SigmaScale::relative);
}
TEST(ErfProfileFit, PullsHaveUnitWidthWithAbsoluteSigma)
{
  check_pulls(SigmaScale::absolute);
}

TEST(ErfProfileFit, RelativeErrorsFollowTheScatterAbsoluteOnesTheSigma)
{
  // Same data, error bars once right (0.01) and once ten times too large.
  std::mt19937_64 rng(5);
  const auto right = erf_samples(kTruth, kRmin, kRmax, kBins, 0.01, &rng);
  auto inflated = right;
  for (auto &s : inflated) s.sigma = 0.1;
  ErfFitOptions absolute;
  absolute.sigma_scale = SigmaScale::absolute;

  const auto rel_right = fit_erf_profile(right), rel_inflated = fit_erf_profile(inflated);
  const auto abs_right = fit_erf_profile(right, absolute);
  const auto abs_inflated = fit_erf_profile(inflated, absolute);
  ASSERT_TRUE(rel_right.ok() && rel_inflated.ok() && abs_right.ok() && abs_inflated.ok());
  EXPECT_EQ(abs_inflated.sigma_scale, SigmaScale::absolute);
  for (const char *name : {"A1", "A2", "Rc", "W"}) {
    // Relative: a common factor on sigma changes nothing.
    EXPECT_NEAR(rel_inflated.error(name) / rel_right.error(name), 1.0, 1e-6) << name;
    // Absolute: errors scale with sigma.
    EXPECT_NEAR(abs_inflated.error(name) / abs_right.error(name), 10.0, 1e-5) << name;
    // And the two agree up to sqrt(chi2/dof).
    EXPECT_NEAR(rel_right.error(name) / abs_right.error(name), std::sqrt(rel_right.reduced_chi2()),
                1e-6)
        << name;
  }
}

TEST(ErfProfileFit, TooFewPoints)
{
  const auto samples = erf_samples(kTruth, 0.07, 0.09, 4, 0.01, nullptr);
  const auto fit = fit_erf_profile(samples);
  expect_clean_failure(fit, FitStatus::too_few_points);
  EXPECT_NE(fit.reason.find('4'), std::string::npos) << fit.reason;
  EXPECT_THROW(fit.at("Rc"), std::out_of_range);
  EXPECT_EQ(fit.find("Rc"), nullptr);
}

TEST(ErfProfileFit, FlatProfileHasNoBand)
{
  std::vector<RadialSample> flat;
  for (int i = 0; i < kBins; ++i) flat.push_back({kRmin + i * 0.002, 0.3, 0.01});
  const auto fit = fit_erf_profile(flat);
  expect_clean_failure(fit, FitStatus::no_band);
}

TEST(ErfProfileFit, NoisyFlatProfileHasNoBand)
{
  // Pure noise: whatever step the minimiser invents must be rejected, for every seed tried.
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    const auto fit =
        fit_erf_profile(erf_samples({0.5, 0.0, 0.06, 0.005}, kRmin, kRmax, kBins, 0.01, &rng));
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    expect_clean_failure(fit, FitStatus::no_band);
  }
}

TEST(ErfProfileFit, UniformShearHasNoBand)
{
  // A linear ramp across the whole cell is shear everywhere, not a localised band.
  std::vector<RadialSample> ramp;
  for (int i = 0; i < kBins; ++i) {
    const double r = kRmin + i * (kRmax - kRmin) / (kBins - 1);
    ramp.push_back({r, (r - kRmin) / (kRmax - kRmin), 0.01});
  }
  const auto fit = fit_erf_profile(ramp);
  expect_clean_failure(fit, FitStatus::no_band);
}

TEST(ErfProfileFit, BandHalfOutsideTheDataIsAtTheWall)
{
  // Rc half a width inside the outer end of the data.
  std::mt19937_64 rng(11);
  const ErfParameters near_wall{0.5, 0.5, kRmax - 0.5 * 0.006, 0.006};
  const auto fit = fit_erf_profile(erf_samples(near_wall, kRmin, kRmax, kBins, 0.01, &rng));
  expect_clean_failure(fit, FitStatus::band_at_wall);
  EXPECT_NE(fit.reason.find("Rc"), std::string::npos) << fit.reason;
}

TEST(ErfProfileFit, BandAgainstTheInnerWallIsAtTheWall)
{
  // Only the upper part of the step is inside the data: the band sits at the inner cylinder.
  std::mt19937_64 rng(13);
  const ErfParameters inside{0.5, 0.5, kRmin - 0.002, 0.006};
  const auto fit = fit_erf_profile(erf_samples(inside, kRmin, kRmax, kBins, 0.01, &rng));
  expect_clean_failure(fit, FitStatus::band_at_wall);
}

TEST(ErfProfileFit, WallMarginIsConfigurable)
{
  std::mt19937_64 rng(17);
  const ErfParameters near_wall{0.5, 0.5, kRmax - 1.5 * 0.006, 0.006};
  const auto samples = erf_samples(near_wall, kRmin, kRmax, kBins, 0.01, &rng);
  EXPECT_TRUE(fit_erf_profile(samples).ok());
  ErfFitOptions strict;
  strict.wall_margin_widths = 2.0;
  expect_clean_failure(fit_erf_profile(samples, strict), FitStatus::band_at_wall);
}

TEST(ErfProfileFit, NonFiniteOrNonPositiveSigmaIsBadInput)
{
  auto samples = erf_samples(kTruth, kRmin, kRmax, kBins, 0.01, nullptr);
  auto with_nan = samples;
  with_nan[10].omega = std::numeric_limits<double>::quiet_NaN();
  expect_clean_failure(fit_erf_profile(with_nan), FitStatus::bad_input);
  auto zero_sigma = samples;
  zero_sigma[3].sigma = 0.0;
  expect_clean_failure(fit_erf_profile(zero_sigma), FitStatus::bad_input);
}

TEST(FitStatus, NamesAreStable)
{
  EXPECT_EQ(to_string(FitStatus::ok), "ok");
  EXPECT_EQ(to_string(FitStatus::too_few_points), "too_few_points");
  EXPECT_EQ(to_string(FitStatus::no_band), "no_band");
  EXPECT_EQ(to_string(FitStatus::band_at_wall), "band_at_wall");
  EXPECT_EQ(to_string(FitStatus::no_convergence), "no_convergence");
  EXPECT_EQ(to_string(FitStatus::bad_input), "bad_input");
}

} // namespace
} // namespace splitbottom
