#pragma once

// Internal: a thin, exception-free wrapper around GSL's trust-region non-linear least squares
// (gsl_multifit_nlinear), shared by the erf, Unger and Ries fits.

#include "splitbottom/core/fit_result.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace splitbottom::detail {

struct LeastSquaresProblem {
  std::size_t n_residuals = 0;
  std::size_t n_params = 0;
  // Writes the weighted residuals (model_i - y_i)/sigma_i into f (size n_residuals).
  // Returns false when p is outside the model's domain.
  std::function<bool(const std::vector<double> &p, std::vector<double> &f)> residuals;
  // Writes d f_i / d p_j into J[i * n_params + j].
  std::function<bool(const std::vector<double> &p, std::vector<double> &J)> jacobian;
};

struct LeastSquaresSolution {
  bool converged = false;
  std::string failure;            // why not, when !converged
  std::vector<double> params;     // the optimum
  std::vector<double> covariance; // (J^T J)^-1 at the optimum, row-major, unscaled
  double chi2 = 0.0;
  int iterations = 0;
};

LeastSquaresSolution solve_least_squares(const LeastSquaresProblem &problem,
                                         const std::vector<double> &start, int max_iterations);

// Packs a converged solution into a FitResult: errors from the covariance, scaled by chi2/dof for
// relative sigma; anything non-finite or a singular covariance becomes no_convergence.
FitResult make_fit_result(const std::vector<std::string> &names,
                          const LeastSquaresSolution &solution, std::size_t n_points,
                          SigmaScale scale);

// GSL's default error handler aborts the process; while one of these lives, errors are
// returned as status codes instead. (GSL's handler is process-wide, so this is not thread-safe.)
class ScopedGslErrorsAsStatus {
 public:
  ScopedGslErrorsAsStatus();
  ~ScopedGslErrorsAsStatus();
  ScopedGslErrorsAsStatus(const ScopedGslErrorsAsStatus &) = delete;
  ScopedGslErrorsAsStatus &operator=(const ScopedGslErrorsAsStatus &) = delete;

 private:
  void (*previous_)(const char *, const char *, int, int);
};

} // namespace splitbottom::detail
