#include "splitbottom/band/steady_state.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace splitbottom {
namespace {

using test::expect_clean_failure;

// Windows of 0.1 rad over 1.4 rad, as `sbtool windows` gives them: middles 0.05 ... 1.35.
std::vector<AngleSample> windows(double (*law)(double), double noise, std::mt19937_64 *rng)
{
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<AngleSample> out;
  for (int k = 0; k < 14; ++k) {
    const double theta = 0.05 + 0.1 * k;
    out.push_back({theta, law(theta) + (rng ? noise * gauss(*rng) : 0.0)});
  }
  return out;
}

// A mean overlap creeping up to 0.42 of delta^p_max on 0.5 rad, as at kc = 100 full size.
constexpr double kInf = 0.42, kDx = -0.07, kTheta = 0.5, kTheta0 = 0.15;
double creep(double theta)
{
  return relaxation_value(theta, kInf, kDx, kTheta, kTheta0);
}

TEST(Relaxation, NoiseFreeWindowsAreRecoveredExactly)
{
  auto w = windows(creep, 0.0, nullptr);
  w.erase(w.begin()); // from 0.15 rad, theta_0 of the law
  const auto fit = fit_relaxation(w);
  ASSERT_TRUE(fit.ok()) << fit.reason;
  EXPECT_EQ(fit.dof, 10);
  EXPECT_NEAR(fit.value("x_inf"), kInf, 1e-9);
  EXPECT_NEAR(fit.value("dx"), kDx, 1e-9);
  EXPECT_NEAR(fit.value("theta_r"), kTheta, 1e-7);
}

TEST(Relaxation, ErrorsHaveUnitPulls)
{
  std::mt19937_64 rng(5);
  std::vector<double> inf_pulls, theta_pulls;
  for (int k = 0; k < 200; ++k) {
    auto w = windows(creep, 0.003, &rng);
    w.erase(w.begin());
    const auto fit = fit_relaxation(w);
    ASSERT_TRUE(fit.ok()) << fit.reason;
    inf_pulls.push_back((fit.value("x_inf") - kInf) / fit.error("x_inf"));
    theta_pulls.push_back((fit.value("theta_r") - kTheta) / fit.error("theta_r"));
  }
  for (const auto &pulls : {inf_pulls, theta_pulls}) {
    const auto st = test::pull_stats(pulls);
    EXPECT_GT(st.sd, 0.7);
    EXPECT_LT(st.sd, 1.4);
    EXPECT_LT(std::abs(st.mean), 0.3);
  }
}

TEST(SteadyState, ARelaxationSettlesWhereItsDriftMeetsTheScatter)
{
  std::mt19937_64 rng(11);
  const double noise = 0.002;
  const auto s = steady_state(windows(creep, noise, &rng)); // the first window is left out
  ASSERT_EQ(s.approach, Approach::relaxing) << s.relaxation.reason;
  EXPECT_EQ(s.windows, 13u);
  // an exponential's later half follows the fit: its residuals have no trend
  EXPECT_LT(std::abs(s.tail_slope_per_rad), 3.0 * s.tail_slope_error_per_rad);
  EXPECT_DOUBLE_EQ(s.first_rad, 0.15);
  EXPECT_NEAR(s.scatter, noise, 0.6 * noise);
  ASSERT_TRUE(s.steady && s.steady_error);
  EXPECT_LT(std::abs(*s.steady - kInf), 3.0 * *s.steady_error);
  // |dx| e^{-(theta - theta_0)/theta_r} = noise at theta_0 + theta_r ln(|dx|/noise) = 1.93 rad,
  // beyond the run's last window (1.35): the overlap is still creeping there
  ASSERT_TRUE(s.settled_rad);
  EXPECT_NEAR(*s.settled_rad, kTheta0 + kTheta * std::log(-kDx / noise), 0.25);
  EXPECT_FALSE(s.settled_within_run());
  EXPECT_NEAR(s.drift_at_last, kDx * std::exp(-(1.35 - kTheta0) / kTheta), 0.004);
}

TEST(SteadyState, ACreepSlowerThanOneExponentialHasNoSettlingAngle)
{
  // a power-law approach: each later stretch relaxes more slowly than the one before, so a single
  // exponential fitted to all windows would settle it too early
  std::mt19937_64 rng(13);
  const auto power = [](double theta) {
    return 0.45 - 0.1 * std::pow(1.0 + (theta - 0.15) / 0.1, -0.7);
  };
  const auto w = windows(power, 2e-4, &rng);
  const auto s = steady_state(w);
  EXPECT_EQ(s.approach, Approach::creeping) << s.relaxation.reason;
  // a creep by less than the tolerance over the later half does not count
  SteadyStateOptions coarse;
  coarse.tolerance = 0.02;
  EXPECT_EQ(steady_state(w, coarse).approach, Approach::relaxing);
  SteadyStateOptions relative; // 5 % of the windows' mean, about 0.42: the same 0.02
  relative.relative_tolerance = 0.05;
  EXPECT_EQ(steady_state(w, relative).approach, Approach::relaxing);
  ASSERT_TRUE(s.relaxation.ok());
  EXPECT_GT(s.tail_slope_per_rad, 4.0 * s.tail_slope_error_per_rad); // on upwards, as dx < 0
  EXPECT_FALSE(s.steady);
  EXPECT_FALSE(s.settled_rad);
  EXPECT_GT(s.slope_per_rad, 0.0);
}

TEST(SteadyState, AFastRelaxationSettlesWithinTheRun)
{
  std::mt19937_64 rng(3);
  const auto fast = [](double theta) { return relaxation_value(theta, 13.0, 3.0, 0.15, 0.15); };
  const auto s = steady_state(windows(fast, 0.05, &rng));
  ASSERT_EQ(s.approach, Approach::relaxing) << s.relaxation.reason;
  ASSERT_TRUE(s.settled_rad);
  EXPECT_NEAR(*s.settled_rad, 0.15 + 0.15 * std::log(3.0 / 0.05), 0.15);
  EXPECT_TRUE(s.settled_within_run());
  EXPECT_NEAR(*s.steady, 13.0, 0.05);
}

TEST(SteadyState, NoiseAboutAConstantIsSteadyFromTheFirstWindow)
{
  std::mt19937_64 rng(7);
  const auto flat = [](double) { return 13.0; };
  const auto w = windows(flat, 0.4, &rng);
  const auto s = steady_state(w);
  EXPECT_EQ(s.approach, Approach::steady);
  double mean = 0.0;
  for (std::size_t k = 1; k < w.size(); ++k) mean += w[k].value;
  mean /= 13.0;
  ASSERT_TRUE(s.steady && s.steady_error && s.settled_rad);
  EXPECT_NEAR(*s.steady, mean, 1e-12);
  EXPECT_NEAR(*s.steady_error, s.scatter / std::sqrt(13.0), 1e-12);
  EXPECT_NEAR(s.scatter, 0.4, 0.2);
  EXPECT_DOUBLE_EQ(*s.settled_rad, 0.15);
  EXPECT_TRUE(s.settled_within_run());
}

TEST(SteadyState, AStraightTrendIsDriftingWithoutASteadyValue)
{
  std::mt19937_64 rng(9);
  const auto ramp = [](double theta) { return 12.5 + 2.0 * theta; };
  const auto s = steady_state(windows(ramp, 0.1, &rng));
  EXPECT_EQ(s.approach, Approach::drifting);
  EXPECT_NEAR(s.slope_per_rad, 2.0, 4.0 * s.slope_error_per_rad);
  EXPECT_FALSE(s.steady);
  EXPECT_FALSE(s.settled_rad);
  EXPECT_FALSE(s.settled_within_run());
  EXPECT_NEAR(s.scatter, 0.1, 0.05);
}

TEST(SteadyState, AFewWindowsNeedStudentsThreshold)
{
  // five windows: a slope of exactly 3 standard errors (residuals orthogonal to the line), beyond
  // 2 normal sigma but short of Student's t for 3 degrees of freedom (3.3 at the same level)
  const double e = 0.1, slope = 3.0 * e * std::sqrt(100.0 / 3.0);
  const double r[] = {1.0, -2.0, 0.0, 2.0, -1.0};
  std::vector<AngleSample> w;
  for (int k = 0; k < 5; ++k) {
    const double theta = 0.15 + 0.1 * k;
    w.push_back({theta, 13.0 + slope * theta + e * r[k]});
  }
  const auto s = steady_state(w);
  EXPECT_NEAR(s.slope_per_rad / s.slope_error_per_rad, 3.0, 1e-9);
  EXPECT_EQ(s.approach, Approach::steady);
  EXPECT_EQ(s.relaxation.status, FitStatus::too_few_points); // fewer than 6 windows
  SteadyStateOptions loose;
  loose.resolve_sigma = 1.5; // t = 1.9 for 3 dof
  EXPECT_EQ(steady_state(w, loose).approach, Approach::drifting);
}

TEST(SteadyState, BadWindowsAreRefusedByName)
{
  auto w = windows(creep, 0.0, nullptr);
  w[4].value = std::numeric_limits<double>::quiet_NaN();
  try {
    steady_state(w);
    FAIL() << "a NaN window was accepted";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("0.45 rad"), std::string::npos) << e.what();
  }
  w = windows(creep, 0.0, nullptr);
  std::swap(w[3], w[5]);
  EXPECT_THROW(steady_state(w), std::invalid_argument);
  w = windows(creep, 0.0, nullptr);
  w.resize(3); // 0.05, 0.15, 0.25: two from 0.1 rad on
  EXPECT_THROW(steady_state(w), std::invalid_argument);
  SteadyStateOptions negative;
  negative.relative_tolerance = -0.01;
  EXPECT_THROW(steady_state(windows(creep, 0.0, nullptr), negative), std::invalid_argument);
  expect_clean_failure(fit_relaxation({{0.1, 1.0}, {0.2, 2.0}, {0.3, 3.0}}),
                       FitStatus::too_few_points);
  expect_clean_failure(fit_relaxation({{0.1, 1.0}, {0.3, 2.0}, {0.2, 3.0}, {0.4, 1.0}}),
                       FitStatus::bad_input);
}

} // namespace
} // namespace splitbottom
