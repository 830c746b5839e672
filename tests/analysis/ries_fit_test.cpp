#include "splitbottom/band/ries_fit.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace splitbottom {
namespace {

using test::expect_clean_failure;

constexpr double kH = 0.0365;
constexpr double kWtop = 0.0117, kGamma = 0.507; // Table I, Bo = 0

std::vector<HeightSample> ries_samples(double noise, std::mt19937_64 *rng, int n = 19)
{
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<HeightSample> out;
  for (int i = 0; i < n; ++i) {
    const double z = kH * (0.1 + 0.9 * i / (n - 1));
    out.push_back({z, ries_width(z, kWtop, kGamma, kH) + (rng ? noise * gauss(*rng) : 0.0), noise});
  }
  return out;
}

TEST(RiesLaw, ShapeAtTheEnds)
{
  EXPECT_DOUBLE_EQ(ries_width(kH, kWtop, kGamma, kH), kWtop);
  EXPECT_DOUBLE_EQ(ries_width(0.0, kWtop, kGamma, kH), 0.0);
  // gamma = 1/2: W = Wtop sqrt(z/H (2 - z/H)).
  EXPECT_NEAR(ries_width(0.25 * kH, kWtop, 0.5, kH), kWtop * std::sqrt(0.25 * 1.75), 1e-15);
}

TEST(RiesFit, RecoversWtopAndGamma)
{
  std::mt19937_64 rng(8);
  const auto fit = fit_ries(ries_samples(1.5e-4, &rng), kH);
  ASSERT_TRUE(fit.ok()) << fit.reason;
  EXPECT_EQ(fit.dof, 17);
  EXPECT_LT(std::abs(fit.value("Wtop") - kWtop), 3.0 * fit.error("Wtop"));
  EXPECT_LT(std::abs(fit.value("gamma") - kGamma), 3.0 * fit.error("gamma"));
  EXPECT_LT(fit.error("gamma"), 0.05);
  EXPECT_LT(fit.error("Wtop"), 3e-4);
  EXPECT_EQ(fit.covariance.size(), 4u);
  EXPECT_DOUBLE_EQ(fit.covariance[1], fit.covariance[2]);
}

TEST(RiesFit, NoiseFreeDataAreRecoveredExactly)
{
  const auto fit = fit_ries(ries_samples(1.5e-4, nullptr), kH);
  ASSERT_TRUE(fit.ok()) << fit.reason;
  EXPECT_NEAR(fit.value("Wtop"), kWtop, 1e-12);
  EXPECT_NEAR(fit.value("gamma"), kGamma, 1e-9);
}

TEST(RiesFit, PullsHaveUnitWidth)
{
  std::mt19937_64 rng(31);
  std::vector<double> wtop_pulls, gamma_pulls;
  for (int k = 0; k < 200; ++k) {
    const auto fit = fit_ries(ries_samples(1.5e-4, &rng), kH);
    ASSERT_TRUE(fit.ok()) << fit.reason;
    wtop_pulls.push_back((fit.value("Wtop") - kWtop) / fit.error("Wtop"));
    gamma_pulls.push_back((fit.value("gamma") - kGamma) / fit.error("gamma"));
  }
  for (const auto &pulls : {wtop_pulls, gamma_pulls}) {
    const auto st = test::pull_stats(pulls);
    EXPECT_GT(st.sd, 0.7);
    EXPECT_LT(st.sd, 1.4);
    EXPECT_LT(std::abs(st.mean), 0.3);
  }
}

TEST(RiesFit, TooFewPoints)
{
  auto two = ries_samples(1.5e-4, nullptr, 2);
  expect_clean_failure(fit_ries(two, kH), FitStatus::too_few_points);
}

TEST(RiesFit, HeightsOutsideTheFillingAreRejected)
{
  auto at_bottom = ries_samples(1.5e-4, nullptr);
  at_bottom[0].z_m = 0.0;
  expect_clean_failure(fit_ries(at_bottom, kH), FitStatus::bad_input);
  auto above = ries_samples(1.5e-4, nullptr);
  above.back().z_m = 1.2 * kH;
  expect_clean_failure(fit_ries(above, kH), FitStatus::bad_input);
  expect_clean_failure(fit_ries(ries_samples(1.5e-4, nullptr), -1.0), FitStatus::bad_input);
}

} // namespace
} // namespace splitbottom
