#include "splitbottom/band/unger_fit.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace splitbottom {
namespace {

using test::expect_clean_failure;

// The paper's cell: H/Rs = 0.43.
constexpr double kH = 0.0365, kRs = 0.085;

std::vector<HeightSample> unger_samples(double beta, double noise, std::mt19937_64 *rng, int n = 19)
{
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<HeightSample> out;
  for (int i = 0; i < n; ++i) {
    const double z = kH * (0.1 + 0.9 * i / (n - 1)); // z/H from 0.1 to 1, as in Table I
    const double Rc = *unger_band_centre(z, beta, kH, kRs);
    out.push_back({z, Rc + (rng ? noise * gauss(*rng) : 0.0), noise});
  }
  return out;
}

TEST(UngerLaw, EndPointsMatchTheClosedForm)
{
  for (double beta : {1.0, 2.0, 2.5, 4.0}) {
    EXPECT_DOUBLE_EQ(*unger_band_centre(0.0, beta, kH, kRs), kRs);
    EXPECT_NEAR(*unger_band_centre(kH, beta, kH, kRs), kRs * (1.0 - std::pow(kH / kRs, beta)),
                1e-15);
  }
}

TEST(UngerLaw, SolvedCentreSatisfiesTheLaw)
{
  // z(Rc) itself loses precision near the surface, where Rc - c Rs cancels (badly so for large
  // beta); the next test covers that end from the well-conditioned side.
  for (double beta : {0.8, 1.7, 2.5, 3.3}) {
    for (double zh : {1e-6, 0.05, 0.3, 0.5, 0.77, 0.95}) {
      const auto Rc = unger_band_centre(zh * kH, beta, kH, kRs);
      ASSERT_TRUE(Rc.has_value()) << "beta " << beta << " z/H " << zh;
      const auto z = unger_height(*Rc, beta, kH, kRs);
      ASSERT_TRUE(z.has_value());
      EXPECT_NEAR(*z, zh * kH, 1e-12) << "beta " << beta << " z/H " << zh;
    }
  }
}

TEST(UngerLaw, CentreIsAccurateRightUpToTheSurface)
{
  // At the surface z(Rc) has an infinite slope, so compare in Rc, where the problem is well
  // conditioned.
  for (double beta : {1.7, 2.5, 6.0}) {
    const double Rc_top = kRs * (1.0 - std::pow(kH / kRs, beta));
    for (double fraction : {1e-12, 1e-9, 1e-6, 1e-3, 0.1, 0.9}) {
      const double Rc = Rc_top + fraction * (kRs - Rc_top);
      const auto z = unger_height(Rc, beta, kH, kRs);
      ASSERT_TRUE(z.has_value());
      const auto back = unger_band_centre(*z, beta, kH, kRs);
      ASSERT_TRUE(back.has_value());
      EXPECT_NEAR(*back, Rc, 1e-12 * kRs) << "beta " << beta << " fraction " << fraction;
    }
  }
}

TEST(UngerLaw, BandMovesInwardWithHeight)
{
  double previous = kRs;
  for (int i = 1; i <= 50; ++i) {
    const double Rc = *unger_band_centre(i * kH / 50, 2.5, kH, kRs);
    EXPECT_LT(Rc, previous);
    previous = Rc;
  }
}

TEST(UngerLaw, OutsideTheDomainGivesNothing)
{
  EXPECT_FALSE(unger_band_centre(-1e-4, 2.5, kH, kRs));
  EXPECT_FALSE(unger_band_centre(1.01 * kH, 2.5, kH, kRs));
  EXPECT_FALSE(unger_band_centre(0.5 * kH, -1.0, kH, kRs));
  EXPECT_FALSE(unger_band_centre(0.5 * kH, 2.5, kRs, kRs)); // H must be below Rs
  EXPECT_FALSE(unger_height(0.5 * kRs, 2.5, kH, kRs));      // inside the surface position
}

TEST(UngerFit, RecoversBetaWithinItsError)
{
  std::mt19937_64 rng(42);
  // Half a millimetre scatter, about a quarter particle diameter: typical erf-fit errors.
  const auto fit = fit_unger(unger_samples(2.5, 5e-4, &rng), kH, kRs);
  ASSERT_TRUE(fit.ok()) << fit.reason;
  EXPECT_EQ(fit.dof, 18);
  const auto &beta = fit.at("beta");
  EXPECT_GT(beta.error, 0.0);
  EXPECT_LT(beta.error, 0.2);
  EXPECT_LT(std::abs(beta.value - 2.5), 2.0 * beta.error) << beta.value << " +- " << beta.error;
}

TEST(UngerFit, NoiseFreeDataGiveBetaExactly)
{
  for (double beta : {1.5, 2.5, 4.0}) {
    const auto fit = fit_unger(unger_samples(beta, 5e-4, nullptr), kH, kRs);
    ASSERT_TRUE(fit.ok()) << fit.reason;
    EXPECT_NEAR(fit.value("beta"), beta, 1e-7);
  }
}

TEST(UngerFit, PullOfBetaHasUnitWidth)
{
  std::mt19937_64 rng(77);
  std::vector<double> pulls;
  for (int k = 0; k < 200; ++k) {
    const auto fit = fit_unger(unger_samples(2.5, 5e-4, &rng), kH, kRs);
    ASSERT_TRUE(fit.ok()) << fit.reason;
    pulls.push_back((fit.value("beta") - 2.5) / fit.error("beta"));
  }
  const auto st = test::pull_stats(pulls);
  EXPECT_GT(st.sd, 0.7);
  EXPECT_LT(st.sd, 1.4);
  EXPECT_LT(std::abs(st.mean), 0.3);
}

TEST(UngerFit, VerticalBandLeavesBetaUndetermined)
{
  // Rc scattered around Rs at every height: chi2 keeps falling towards beta -> infinity.
  std::mt19937_64 rng(4);
  std::normal_distribution<double> gauss(0.0, 1e-3);
  std::vector<HeightSample> vertical;
  for (int i = 0; i < 5; ++i) vertical.push_back({kH * (0.1 + 0.2 * i), kRs + gauss(rng), 1e-3});
  vertical[2].value_m = kRs + 2e-3; // at least one point beyond Rs, whatever the seed
  const auto fit = fit_unger(vertical, kH, kRs);
  expect_clean_failure(fit, FitStatus::no_convergence);
  EXPECT_NE(fit.reason.find("beta is not determined"), std::string::npos) << fit.reason;
}

TEST(UngerFit, TooFewPoints)
{
  expect_clean_failure(fit_unger({{0.5 * kH, 0.08, 1e-4}}, kH, kRs), FitStatus::too_few_points);
  expect_clean_failure(fit_unger({}, kH, kRs), FitStatus::too_few_points);
}

TEST(UngerFit, BadGeometryAndPointsAreRejected)
{
  const auto good = unger_samples(2.5, 5e-4, nullptr);
  expect_clean_failure(fit_unger(good, kRs, kRs), FitStatus::bad_input);
  auto above = good;
  above.back().z_m = 1.1 * kH;
  expect_clean_failure(fit_unger(above, kH, kRs), FitStatus::bad_input);
  auto no_sigma = good;
  no_sigma[2].sigma_m = 0.0;
  expect_clean_failure(fit_unger(no_sigma, kH, kRs), FitStatus::bad_input);
}

} // namespace
} // namespace splitbottom
