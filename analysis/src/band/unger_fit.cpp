#include "splitbottom/band/unger_fit.hpp"

#include "core/least_squares.hpp"

#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <limits>
#include <memory>

namespace splitbottom {
namespace {

bool valid_geometry(double beta, double H, double Rs)
{
  return std::isfinite(beta) && std::isfinite(H) && std::isfinite(Rs) && beta > 0.0 && H > 0.0 &&
         Rs > H;
}

// (H/Rs)^beta; the surface band centre is Rs [1 - (H/Rs)^beta].
double depth_fraction(double beta, double H, double Rs)
{
  return std::pow(H / Rs, beta);
}

struct DepthEquation {
  double beta, H, Rs, z, c;
};

// Rc {1 - c Rs/Rc}^(1/beta) - (H - z) as a function of x = Rc - c Rs, i.e.
// x^(1/beta) (x + c Rs)^(1 - 1/beta) - (H - z). Solving for x keeps full relative precision near
// the surface, where x is many orders of magnitude below Rc.
double depth_residual(double x, void *data)
{
  const auto &e = *static_cast<const DepthEquation *>(data);
  x = std::max(x, 0.0);
  return std::pow(x, 1.0 / e.beta) * std::pow(x + e.c * e.Rs, 1.0 - 1.0 / e.beta) - (e.H - e.z);
}

struct RootSolverDeleter {
  void operator()(gsl_root_fsolver *s) const { gsl_root_fsolver_free(s); }
};

// dRc/dbeta at fixed z by implicit differentiation of ln[Rc (1 - c Rs/Rc)^(1/beta)] = ln(H - z),
// with numerator and denominator multiplied by x = Rc - c Rs so the surface (x = 0) is regular.
double dRc_dbeta(double Rc, double x, double beta, double H, double Rs)
{
  const double h = H / Rs;
  const double hb = std::pow(h, beta);
  const double x_log = x > 0.0 ? x * std::log(Rc / x) : 0.0;
  const double num = x_log / (beta * beta) + Rs * hb * std::log(h) / beta;
  const double den = 1.0 / beta + (1.0 - 1.0 / beta) * x / Rc;
  return -num / den;
}

// x = Rc(z) - c Rs for 0 < z < H, the quantity the root finder works with; hb = (H/Rs)^beta and
// c = 1 - hb, passed separately so the bracket [0, hb Rs] does not suffer from 1 - c cancelling.
std::optional<double> band_offset(double z_m, double beta, double H_m, double Rs_m, double hb)
{
  const double c = 1.0 - hb;
  // z(Rc) falls monotonically from H at Rc = c Rs to 0 at Rc = Rs, so x = Rc - c Rs in
  // [0, (1 - c) Rs] brackets the root.
  detail::ScopedGslErrorsAsStatus guard;
  DepthEquation eq{beta, H_m, Rs_m, z_m, c};
  gsl_function F{&depth_residual, &eq};
  std::unique_ptr<gsl_root_fsolver, RootSolverDeleter> solver(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent));
  if (!solver || gsl_root_fsolver_set(solver.get(), &F, 0.0, hb * Rs_m) != GSL_SUCCESS)
    return std::nullopt;
  for (int iter = 0; iter < 200; ++iter) {
    if (gsl_root_fsolver_iterate(solver.get()) != GSL_SUCCESS) return std::nullopt;
    const double lo = gsl_root_fsolver_x_lower(solver.get());
    const double hi = gsl_root_fsolver_x_upper(solver.get());
    if (gsl_root_test_interval(lo, hi, 0.0, 1e-14) == GSL_SUCCESS)
      return gsl_root_fsolver_root(solver.get());
  }
  return std::nullopt;
}

// Rc and x = Rc - c Rs at height z, including the end points.
struct CentreSolution {
  double Rc, x;
};
std::optional<CentreSolution> solve_centre(double z_m, double beta, double H_m, double Rs_m)
{
  if (!valid_geometry(beta, H_m, Rs_m) || !std::isfinite(z_m) || z_m < 0.0 || z_m > H_m)
    return std::nullopt;
  const double hb = depth_fraction(beta, H_m, Rs_m), c = 1.0 - hb;
  if (z_m == 0.0) return CentreSolution{Rs_m, hb * Rs_m};
  if (z_m == H_m) return CentreSolution{c * Rs_m, 0.0};
  // Very large beta: (H/Rs)^beta underflows and the band is vertical at Rs (the limit of the law).
  if (hb * Rs_m <= 0.0) return CentreSolution{Rs_m, 0.0};
  const auto x = band_offset(z_m, beta, H_m, Rs_m, hb);
  if (!x) return std::nullopt;
  return CentreSolution{c * Rs_m + *x, *x};
}

} // namespace

std::optional<double> unger_height(double Rc_m, double beta, double H_m, double Rs_m)
{
  if (!valid_geometry(beta, H_m, Rs_m) || !std::isfinite(Rc_m) || Rc_m <= 0.0) return std::nullopt;
  const double inner = 1.0 - (1.0 - depth_fraction(beta, H_m, Rs_m)) * Rs_m / Rc_m;
  if (inner < 0.0) return std::nullopt;
  return H_m - Rc_m * std::pow(inner, 1.0 / beta);
}

std::optional<double> unger_band_centre(double z_m, double beta, double H_m, double Rs_m)
{
  if (const auto s = solve_centre(z_m, beta, H_m, Rs_m)) return s->Rc;
  return std::nullopt;
}

FitResult fit_unger(const std::vector<HeightSample> &data, double H_m, double Rs_m,
                    const UngerFitOptions &options)
{
  if (!valid_geometry(1.0, H_m, Rs_m))
    return FitResult::failure(
        FitStatus::bad_input,
        fmt::format("Unger's law needs 0 < H < Rs (H = {} m, Rs = {} m)", H_m, Rs_m));
  if (data.size() < 2)
    return FitResult::failure(
        FitStatus::too_few_points,
        fmt::format("{} band centres, the Unger fit needs at least 2", data.size()));
  for (const auto &d : data) {
    if (!std::isfinite(d.z_m) || !std::isfinite(d.value_m) || !std::isfinite(d.sigma_m) ||
        d.sigma_m <= 0.0 || d.value_m <= 0.0)
      return FitResult::failure(
          FitStatus::bad_input,
          fmt::format("point z = {} m, Rc = {} m, sigma = {} m is non-finite or non-positive",
                      d.z_m, d.value_m, d.sigma_m));
    if (d.z_m < 0.0 || d.z_m > H_m)
      return FitResult::failure(
          FitStatus::bad_input,
          fmt::format("height z = {} m is outside the filling [0, H = {}] m", d.z_m, H_m));
  }

  // Fit p = ln(beta): the law only exists for beta > 0, and the trust region cannot step out.
  auto model = [&](double beta, std::size_t i) {
    return solve_centre(data[i].z_m, beta, H_m, Rs_m);
  };
  detail::LeastSquaresProblem problem;
  problem.n_residuals = data.size();
  problem.n_params = 1;
  problem.residuals = [&](const std::vector<double> &p, std::vector<double> &f) {
    const double beta = std::exp(p[0]);
    for (std::size_t i = 0; i < data.size(); ++i) {
      const auto centre = model(beta, i);
      if (!centre) return false;
      f[i] = (centre->Rc - data[i].value_m) / data[i].sigma_m;
    }
    return true;
  };
  problem.jacobian = [&](const std::vector<double> &p, std::vector<double> &J) {
    const double beta = std::exp(p[0]);
    for (std::size_t i = 0; i < data.size(); ++i) {
      const auto centre = model(beta, i);
      if (!centre) return false;
      J[i] = beta * dRc_dbeta(centre->Rc, centre->x, beta, H_m, Rs_m) / data[i].sigma_m;
    }
    return true;
  };

  // The chi^2 landscape in beta is smooth but flat at large beta; start from the best of a coarse
  // logarithmic scan so the minimiser never begins on that plateau.
  constexpr double kScanMin = 0.3, kScanMax = 30.0;
  double best_log_beta = std::log(2.5), best_chi2 = std::numeric_limits<double>::infinity();
  std::vector<double> f(data.size());
  for (int k = 0; k <= 40; ++k) {
    const double log_beta = std::log(kScanMin) + k * (std::log(kScanMax / kScanMin)) / 40.0;
    if (!problem.residuals({log_beta}, f)) continue;
    double chi2 = 0.0;
    for (double fi : f) chi2 += fi * fi;
    if (chi2 < best_chi2) best_chi2 = chi2, best_log_beta = log_beta;
  }

  const auto solution =
      detail::solve_least_squares(problem, {best_log_beta}, options.max_iterations);
  FitResult fit = detail::make_fit_result({"beta"}, solution, data.size(), options.sigma_scale);
  if (!fit.ok()) {
    // The usual cause: Rc does not move inward with height (e.g. noise pushes it past Rs), so
    // chi^2 keeps falling as beta -> infinity, where the band is vertical at Rs.
    if (best_log_beta >= std::log(kScanMax) - 1e-9)
      fit.reason = fmt::format("the band centre hardly moves inward with height, so beta is not "
                               "determined (chi2 still falls at beta = {:g}; {})",
                               kScanMax, fit.reason);
    return fit;
  }
  // Back to beta; the error follows from d(beta) = beta d(ln beta).
  const double beta = std::exp(fit.parameters[0].value);
  fit.parameters[0].value = beta;
  fit.parameters[0].error *= beta;
  fit.covariance[0] *= beta * beta;
  return fit;
}

} // namespace splitbottom
