#pragma once

// The outcome of any fit in this library: either parameters with errors, or a status saying why
// there are none. Failed fits carry no numbers at all, so a NaN can never leak into a table.

#include <string>
#include <string_view>
#include <vector>

namespace splitbottom {

enum class FitStatus {
  ok,
  too_few_points, // fewer points than the fit needs to have degrees of freedom left
  no_band,        // the data show no localised step (flat profile, or a step no larger than noise)
  band_at_wall,   // the band centre is outside the data or within its width of the edge
  no_convergence, // the minimiser failed, or the data do not determine the parameters
  bad_input,      // non-finite values, non-positive sigma, points outside the model's domain
};

// Stable lower-case name ("ok", "band_at_wall", ...) used in tables and JSON.
std::string_view to_string(FitStatus status);

// How the per-point sigma enter the parameter errors.
enum class SigmaScale {
  // sigma are relative weights: the covariance is scaled by chi^2/dof, so the errors reflect the
  // actual scatter (the usual choice when sigma come from time blocks or from an earlier fit).
  relative,
  // sigma are true standard errors: the covariance (J^T W J)^-1 is used as is.
  absolute,
};

struct FitParameter {
  std::string name;
  double value = 0.0;
  double error = 0.0; // one standard error, scaled according to FitResult::sigma_scale
};

struct FitResult {
  FitStatus status = FitStatus::bad_input;
  std::string reason;                   // why the fit failed; empty when ok
  std::vector<FitParameter> parameters; // empty unless ok
  std::vector<double> covariance;       // row-major p x p, scaled like the errors; empty unless ok
  double chi2 = 0.0;                    // sum of ((model - data)/sigma)^2 at the optimum
  int dof = 0;                          // points minus free parameters
  SigmaScale sigma_scale = SigmaScale::relative;
  int iterations = 0; // minimiser iterations used

  bool ok() const { return status == FitStatus::ok; }
  // chi^2/dof, or 0 when there are no degrees of freedom.
  double reduced_chi2() const { return dof > 0 ? chi2 / dof : 0.0; }

  // nullptr when the parameter is absent (always the case for a failed fit).
  const FitParameter *find(std::string_view name) const;
  // Throws std::out_of_range naming the parameter and, for a failed fit, its status and reason.
  const FitParameter &at(std::string_view name) const;
  double value(std::string_view name) const { return at(name).value; }
  double error(std::string_view name) const { return at(name).error; }

  static FitResult failure(FitStatus status, std::string reason);
};

} // namespace splitbottom
