#include "splitbottom/band/ries_fit.hpp"

#include "core/least_squares.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace splitbottom {
namespace {

// 1 - (1 - z/H)^2, in (0, 1] for 0 < z <= H.
double height_factor(double z, double H)
{
  const double s = 1.0 - z / H;
  return 1.0 - s * s;
}

} // namespace

double ries_width(double z_m, double Wtop_m, double gamma, double H_m)
{
  return Wtop_m * std::pow(height_factor(z_m, H_m), gamma);
}

FitResult fit_ries(const std::vector<HeightSample> &data, double H_m, const RiesFitOptions &options)
{
  if (!std::isfinite(H_m) || H_m <= 0.0)
    return FitResult::failure(FitStatus::bad_input, fmt::format("H = {} m must be > 0", H_m));
  if (data.size() < 3)
    return FitResult::failure(
        FitStatus::too_few_points,
        fmt::format("{} band widths, the Ries fit needs at least 3", data.size()));
  for (const auto &d : data) {
    if (!std::isfinite(d.z_m) || !std::isfinite(d.value_m) || !std::isfinite(d.sigma_m) ||
        d.sigma_m <= 0.0)
      return FitResult::failure(
          FitStatus::bad_input,
          fmt::format("point z = {} m, W = {} m, sigma = {} m is non-finite or has sigma <= 0",
                      d.z_m, d.value_m, d.sigma_m));
    // At z = 0 the law has W = 0 and an infinite derivative in gamma.
    if (d.z_m <= 0.0 || d.z_m > H_m)
      return FitResult::failure(
          FitStatus::bad_input,
          fmt::format("height z = {} m is outside (0, H = {}] m", d.z_m, H_m));
  }

  detail::LeastSquaresProblem problem;
  problem.n_residuals = data.size();
  problem.n_params = 2;
  problem.residuals = [&](const std::vector<double> &p, std::vector<double> &f) {
    for (std::size_t i = 0; i < data.size(); ++i)
      f[i] = (ries_width(data[i].z_m, p[0], p[1], H_m) - data[i].value_m) / data[i].sigma_m;
    return true;
  };
  problem.jacobian = [&](const std::vector<double> &p, std::vector<double> &J) {
    for (std::size_t i = 0; i < data.size(); ++i) {
      const double u = height_factor(data[i].z_m, H_m);
      const double ug = std::pow(u, p[1]);
      J[2 * i + 0] = ug / data[i].sigma_m;
      J[2 * i + 1] = p[0] * ug * std::log(u) / data[i].sigma_m;
    }
    return true;
  };

  // ln W = ln Wtop + gamma ln u is linear: a weighted straight-line fit gives the start.
  double Wtop0 = 0.0, gamma0 = 0.5;
  {
    double S = 0, Sx = 0, Sy = 0, Sxx = 0, Sxy = 0;
    bool usable = true;
    for (const auto &d : data) {
      if (d.value_m <= 0.0) {
        usable = false;
        break;
      }
      const double x = std::log(height_factor(d.z_m, H_m)), y = std::log(d.value_m);
      const double w = (d.value_m / d.sigma_m) * (d.value_m / d.sigma_m);
      S += w, Sx += w * x, Sy += w * y, Sxx += w * x * x, Sxy += w * x * y;
    }
    const double det = S * Sxx - Sx * Sx;
    if (usable && det > 1e-12 * S * Sxx) {
      gamma0 = (S * Sxy - Sx * Sy) / det;
      Wtop0 = std::exp((Sy - gamma0 * Sx) / S);
    } else {
      for (const auto &d : data) Wtop0 = std::max(Wtop0, d.value_m);
    }
  }

  const auto solution =
      detail::solve_least_squares(problem, {Wtop0, gamma0}, options.max_iterations);
  return detail::make_fit_result({"Wtop", "gamma"}, solution, data.size(), options.sigma_scale);
}

} // namespace splitbottom
