// The block bootstrap against the covariance errors: the same for independent noise, larger
// when neighbouring heights share their noise.

#include "splitbottom/band/block_bootstrap.hpp"
#include "splitbottom/band/unger_fit.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace splitbottom;
constexpr double kH = 0.0365, kRs = 0.085, kBeta = 2.5;

// Rc(z) from Unger's law at n heights, with noise: independent (`shared` = 1) or one draw per
// `shared` consecutive heights.
std::vector<HeightSample> unger_rows(std::size_t n, double noise_m, std::size_t shared,
                                     std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, noise_m);
  std::vector<HeightSample> rows;
  double draw = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double z = kH * (0.1 + 0.85 * static_cast<double>(i) / static_cast<double>(n - 1));
    if (i % shared == 0) draw = gauss(rng);
    rows.push_back({z, *unger_band_centre(z, kBeta, kH, kRs) + draw, noise_m});
  }
  return rows;
}

FitResult unger(const std::vector<HeightSample> &rows)
{
  return fit_unger(rows, kH, kRs);
}

TEST(BlockBootstrap, MatchesTheCovarianceForIndependentNoise)
{
  const auto rows = unger_rows(30, 2e-4, 1, 7);
  const auto fit = unger(rows);
  ASSERT_TRUE(fit.ok()) << fit.reason;
  BootstrapOptions o;
  o.block = 1;
  const auto b = block_bootstrap(rows, unger, o);
  ASSERT_TRUE(b.ok()) << b.reason;
  EXPECT_EQ(b.resamples_ok, o.resamples);
  ASSERT_NE(b.find("beta"), nullptr);
  const double ratio = b.find("beta")->error / fit.error("beta");
  EXPECT_GT(ratio, 0.6);
  EXPECT_LT(ratio, 1.6);
}

TEST(BlockBootstrap, SeesNoiseSharedByNeighbours)
{
  // noise shared by 5 heights: the covariance error thinks there are 30 independent points
  double covariance = 0.0, blocks = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto rows = unger_rows(30, 2e-4, 5, seed);
    const auto fit = unger(rows);
    ASSERT_TRUE(fit.ok()) << fit.reason;
    BootstrapOptions o;
    o.block = 5;
    o.resamples = 200;
    o.seed = seed;
    const auto b = block_bootstrap(rows, unger, o);
    ASSERT_TRUE(b.ok()) << b.reason;
    covariance += fit.error("beta");
    blocks += b.find("beta")->error;
  }
  EXPECT_GT(blocks, 1.3 * covariance);
}

TEST(BlockBootstrap, FailuresHaveAStatus)
{
  const auto rows = unger_rows(5, 2e-4, 1, 1);
  BootstrapOptions o;
  o.block = 3;
  auto b = block_bootstrap(rows, unger, o);
  EXPECT_EQ(b.status, FitStatus::too_few_points);
  EXPECT_CONTAINS(b.reason, "fewer than two blocks");
  EXPECT_TRUE(b.errors.empty());
  o.block = 0;
  EXPECT_EQ(block_bootstrap(rows, unger, o).status, FitStatus::bad_input);
  // a fit that never succeeds
  o.block = 1;
  b = block_bootstrap(
      rows, [](const auto &) { return FitResult::failure(FitStatus::no_band, "x"); }, o);
  EXPECT_EQ(b.status, FitStatus::no_convergence);
  EXPECT_CONTAINS(b.reason, "only 0 of 400 resamples fitted");
}

} // namespace
