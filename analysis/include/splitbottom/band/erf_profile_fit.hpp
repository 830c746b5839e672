#pragma once

// Shear-band position and width at one height: omega(r) = A1 + A2 erf((r - Rc)/W).

#include "splitbottom/core/fit_result.hpp"
#include "splitbottom/core/samples.hpp"

#include <vector>

namespace splitbottom {

// Parameter names in FitResult: "A1", "A2" (dimensionless), "Rc", "W" (m). W is reported > 0;
// the sign of the step is carried by A2.
struct ErfParameters {
  double A1 = 0.0;
  double A2 = 0.0;
  double Rc_m = 0.0;
  double W_m = 0.0;
};

struct ErfFitOptions {
  SigmaScale sigma_scale = SigmaScale::relative;
  // Before fitting: if the (3-point smoothed) profile varies by less than this many typical
  // sigma, there is no step to fit.
  double min_step_over_noise = 3.0;
  // After fitting: the erf must describe the data much better than a constant. The test statistic
  // is F = [(chi2_const - chi2_erf)/3] / [chi2_erf/dof]: pure noise gives F of order 1-10, a step
  // of 4 sigma over 40 bins about 60. Unlike |A2|/error it stays large for a band half outside
  // the data, where A2 and Rc are degenerate.
  double min_f_statistic = 25.0;
  // The band must lie at least this many widths W inside the data on both sides, with at least
  // two bins beyond that on each plateau; otherwise the status is band_at_wall.
  double wall_margin_widths = 1.0;
  int max_iterations = 200;
};

inline constexpr int kMinErfPoints = 5;

double erf_profile(double r_m, const ErfParameters &p);

// Starting point read off the data: levels from the smoothed extremes, Rc where the profile
// crosses its midpoint, W from the 16-84% rise distance (= sqrt(2) W for an erf).
// Needs at least two samples; order does not matter.
ErfParameters erf_initial_guess(const std::vector<RadialSample> &samples);

// Weighted (1/sigma^2) four-parameter fit with GSL's trust-region least squares and an analytic
// Jacobian. Statuses: too_few_points (< kMinErfPoints), bad_input (non-finite, sigma <= 0),
// no_band (flat profile, insignificant step, or W wider than the data), band_at_wall,
// no_convergence.
FitResult fit_erf_profile(const std::vector<RadialSample> &samples,
                          const ErfFitOptions &options = {});

} // namespace splitbottom
