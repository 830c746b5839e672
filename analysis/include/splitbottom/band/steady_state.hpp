#pragma once

// A run's approach to its steady state, from one quantity measured per window of rotation (the
// band at the top, the laws, the mean overlap): is it still drifting, where will it settle, and
// from which angle on may a window be averaged. The drift is modelled as one relaxation,
//
//   x(theta) = x_inf + dx exp(-(theta - theta_0) / theta_r),
//
// theta_0 the first fitted window's middle, so dx is the excess there. A quantity whose windows
// show no resolved drift is steady from the first fitted window, at its mean.

#include "splitbottom/core/fit_result.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace splitbottom {

// One window of rotation and the quantity measured over it.
struct AngleSample {
  double angle_rad = 0.0; // the window's middle [rad of the rotating part]
  double value = 0.0;     // in the quantity's own unit
};

// x(theta) of the relaxation law above.
double relaxation_value(double angle_rad, double x_inf, double dx, double theta_r_rad,
                        double theta0_rad);

// Fits "x_inf", "dx" and "theta_r" [rad] with theta_0 = the first sample's angle, the window-to-
// window scatter taken from the residuals (relative sigma). Needs >= 4 samples at distinct,
// ascending angles; no_convergence when the data do not determine a relaxation (no drift, or a
// drift too slow to show its curvature over the run).
FitResult fit_relaxation(const std::vector<AngleSample> &samples, int max_iterations = 200);

struct SteadyStateOptions {
  double from_rad = 0.1; // windows whose middle is below this are the band forming: not fitted
  // A drift counts when it exceeds this many standard errors, read as the normal quantile it
  // stands for and taken from Student's t for the fit's degrees of freedom (a few windows' scatter
  // is itself uncertain).
  double resolve_sigma = 2.0;
  std::size_t min_relaxation_windows = 6; // fewer: only the straight-line trend is tested
  // A drift left below this [the quantity's unit], or below relative_tolerance times the mean of
  // the fitted windows, counts as settled even where it exceeds the windows' scatter (a smooth
  // mean, such as the overlap's, has almost none); both 0: the scatter alone.
  double tolerance = 0.0;
  double relative_tolerance = 0.0; // not for a position, whose origin is arbitrary
};

enum class Approach {
  steady,   // no drift resolved: steady from the first fitted window, at the windows' mean
  relaxing, // a relaxation resolved (|dx| and theta_r each beyond the threshold)
  drifting, // a significant straight-line trend whose curvature the run does not resolve
  // relaxing, but the later half of the windows still moves away from the fit, on in the
  // direction of the approach (their residuals' trend beyond the threshold, and by more than the
  // tolerance over the later half): slower than one exponential (a creep), so neither x_inf nor a
  // settling angle follows
  creeping,
};
const char *to_string(Approach approach);

struct SteadyState {
  Approach approach = Approach::steady;
  std::size_t windows = 0;                               // fitted
  double first_rad = 0.0, last_rad = 0.0;                // their middles
  double slope_per_rad = 0.0, slope_error_per_rad = 0.0; // a straight line through them
  FitResult relaxation; // the relaxation fit, also when not resolved (its reason or errors)
  // relaxing or creeping: the trend of the later half's residuals about the fit (0 for one
  // exponential, of the approach's sign for a slower creep) [unit per rad]
  double tail_slope_per_rad = 0.0, tail_slope_error_per_rad = 0.0;
  double scatter = 0.0; // rms window-to-window scatter about the model (relaxing) or the mean
  // x_inf (relaxing) or the mean (steady), with its standard error; none when drifting or creeping
  std::optional<double> steady, steady_error;
  // From here on the remaining drift |dx| exp(-(theta - theta_0)/theta_r) is below one window's
  // scatter or the tolerance (first_rad when steady; none when drifting or creeping); beyond
  // last_rad: not within the run.
  std::optional<double> settled_rad;
  double drift_at_last = 0.0; // the remaining drift at the last window (relaxing), signed
  bool settled_within_run() const { return settled_rad && *settled_rad <= last_rad; }
};

// Throws std::invalid_argument when fewer than 3 windows are at or beyond from_rad, or for angles
// that are not ascending and finite.
SteadyState steady_state(const std::vector<AngleSample> &windows,
                         const SteadyStateOptions &options = {});

} // namespace splitbottom
