#pragma once

// Shared helpers for the analysis tests: synthetic data with known parameters and seeded noise.

#include "splitbottom/band/erf_profile_fit.hpp"
#include "splitbottom/core/fit_result.hpp"
#include "splitbottom/core/samples.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace splitbottom::test {

// Evenly spaced bins on [r_min, r_max] with omega = erf profile + N(0, noise).
inline std::vector<RadialSample> erf_samples(const ErfParameters &p, double r_min, double r_max,
                                             int n, double noise, std::mt19937_64 *rng)
{
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<RadialSample> s;
  for (int i = 0; i < n; ++i) {
    const double r = r_min + i * (r_max - r_min) / (n - 1);
    const double dy = rng ? noise * gauss(*rng) : 0.0;
    s.push_back({r, erf_profile(r, p) + dy, noise});
  }
  return s;
}

// A failed fit must explain itself and carry no numbers.
inline void expect_clean_failure(const FitResult &fit, FitStatus expected)
{
  EXPECT_EQ(fit.status, expected) << "reason: " << fit.reason;
  EXPECT_FALSE(fit.ok());
  EXPECT_FALSE(fit.reason.empty());
  EXPECT_TRUE(fit.parameters.empty());
  EXPECT_TRUE(fit.covariance.empty());
  EXPECT_TRUE(std::isfinite(fit.chi2));
}

struct PullStats {
  double mean = 0.0;
  double sd = 0.0;
};

inline PullStats pull_stats(const std::vector<double> &pulls)
{
  PullStats st;
  for (double p : pulls) st.mean += p;
  st.mean /= static_cast<double>(pulls.size());
  for (double p : pulls) st.sd += (p - st.mean) * (p - st.mean);
  st.sd = std::sqrt(st.sd / static_cast<double>(pulls.size() - 1));
  return st;
}

} // namespace splitbottom::test
