#include "splitbottom/band/steady_state.hpp"

#include "core/least_squares.hpp"

#include <fmt/format.h>
#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace splitbottom {
namespace {

struct Line {
  double slope = 0.0, slope_error = 0.0;
  double mean = 0.0, sd = 0.0; // sd about the mean
  double residual_sd = 0.0;    // about the line
};

// Unweighted least-squares line; its slope error from the residuals (n >= 3).
Line fit_line(const std::vector<AngleSample> &s)
{
  const double n = static_cast<double>(s.size());
  double mx = 0.0, my = 0.0;
  for (const auto &p : s) mx += p.angle_rad, my += p.value;
  mx /= n, my /= n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (const auto &p : s) {
    sxx += (p.angle_rad - mx) * (p.angle_rad - mx);
    sxy += (p.angle_rad - mx) * (p.value - my);
    syy += (p.value - my) * (p.value - my);
  }
  Line line;
  line.mean = my;
  line.sd = std::sqrt(syy / (n - 1.0));
  line.slope = sxy / sxx;
  const double rss = std::max(0.0, syy - line.slope * sxy);
  line.residual_sd = std::sqrt(rss / (n - 2.0));
  line.slope_error = line.residual_sd / std::sqrt(sxx);
  return line;
}

// The threshold of `sigmas` normal standard errors for an estimate with `dof` degrees of freedom:
// the Student-t quantile of the same one-sided probability.
double threshold(double sigmas, int dof)
{
  return dof > 0 ? gsl_cdf_tdist_Pinv(gsl_cdf_ugaussian_P(sigmas), dof) : HUGE_VAL;
}

} // namespace

double relaxation_value(double angle_rad, double x_inf, double dx, double theta_r_rad,
                        double theta0_rad)
{
  return x_inf + dx * std::exp(-(angle_rad - theta0_rad) / theta_r_rad);
}

const char *to_string(Approach approach)
{
  switch (approach) {
  case Approach::steady:
    return "steady";
  case Approach::relaxing:
    return "relaxing";
  case Approach::drifting:
    return "drifting";
  case Approach::creeping:
    return "creeping";
  }
  return "?";
}

FitResult fit_relaxation(const std::vector<AngleSample> &s, int max_iterations)
{
  if (s.size() < 4)
    return FitResult::failure(
        FitStatus::too_few_points,
        fmt::format("{} windows, a relaxation (3 parameters) needs at least 4", s.size()));
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i].angle_rad) || !std::isfinite(s[i].value))
      return FitResult::failure(FitStatus::bad_input,
                                fmt::format("window {}: angle {} rad, value {} is not finite", i,
                                            s[i].angle_rad, s[i].value));
    if (i > 0 && !(s[i].angle_rad > s[i - 1].angle_rad))
      return FitResult::failure(FitStatus::bad_input,
                                fmt::format("window {}: angle {} rad does not follow {} rad", i,
                                            s[i].angle_rad, s[i - 1].angle_rad));
  }
  const double theta0 = s.front().angle_rad, span = s.back().angle_rad - theta0;

  // theta_r enters as its logarithm, so that the minimiser cannot step to theta_r <= 0.
  detail::LeastSquaresProblem problem;
  problem.n_residuals = s.size();
  problem.n_params = 3;
  problem.residuals = [&](const std::vector<double> &p, std::vector<double> &f) {
    const double tr = std::exp(p[2]);
    for (std::size_t i = 0; i < s.size(); ++i)
      f[i] = relaxation_value(s[i].angle_rad, p[0], p[1], tr, theta0) - s[i].value;
    return std::isfinite(tr);
  };
  problem.jacobian = [&](const std::vector<double> &p, std::vector<double> &J) {
    const double tr = std::exp(p[2]);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double u = (s[i].angle_rad - theta0) / tr, e = std::exp(-u);
      J[3 * i + 0] = 1.0;
      J[3 * i + 1] = e;
      J[3 * i + 2] = p[1] * e * u; // d/d ln(theta_r)
    }
    return true;
  };

  // Starts: the last window as x_inf, the excess over it at the first, theta_r from a tenth of
  // the span to three spans; the best converged one wins.
  detail::LeastSquaresSolution best;
  for (const double tr0 : {0.1 * span, 0.3 * span, span, 3.0 * span}) {
    const double x0 = s.back().value, dx0 = s.front().value - x0;
    auto sol = detail::solve_least_squares(problem, {x0, dx0, std::log(tr0)}, max_iterations);
    if (sol.converged && (!best.converged || sol.chi2 < best.chi2)) best = std::move(sol);
  }
  if (!best.converged)
    return FitResult::failure(FitStatus::no_convergence,
                              "no start converged: the windows do not determine a relaxation");

  // back from ln(theta_r) to theta_r: its row and column of the covariance scale by theta_r
  const double tr = std::exp(best.params[2]);
  best.params[2] = tr;
  for (std::size_t k = 0; k < 3; ++k) {
    best.covariance[3 * 2 + k] *= tr;
    best.covariance[3 * k + 2] *= tr;
  }
  return detail::make_fit_result({"x_inf", "dx", "theta_r"}, best, s.size(), SigmaScale::relative);
}

SteadyState steady_state(const std::vector<AngleSample> &windows, const SteadyStateOptions &options)
{
  std::vector<AngleSample> s;
  for (const auto &w : windows) {
    if (!std::isfinite(w.angle_rad) || !std::isfinite(w.value))
      throw std::invalid_argument(
          fmt::format("window at {} rad: value {} is not a finite number", w.angle_rad, w.value));
    if (w.angle_rad >= options.from_rad) s.push_back(w);
  }
  for (std::size_t i = 1; i < s.size(); ++i)
    if (!(s[i].angle_rad > s[i - 1].angle_rad))
      throw std::invalid_argument(fmt::format("window at {} rad does not follow the one at {} rad",
                                              s[i].angle_rad, s[i - 1].angle_rad));
  if (!(options.tolerance >= 0.0) || !(options.relative_tolerance >= 0.0))
    throw std::invalid_argument(fmt::format("tolerances {} and {} (relative) must be >= 0",
                                            options.tolerance, options.relative_tolerance));
  if (s.size() < 3)
    throw std::invalid_argument(
        fmt::format("{} windows from {} rad on: the steady state needs at least 3", s.size(),
                    options.from_rad));

  SteadyState out;
  out.windows = s.size();
  out.first_rad = s.front().angle_rad;
  out.last_rad = s.back().angle_rad;
  const auto line = fit_line(s);
  const double tolerance =
      std::max(options.tolerance, options.relative_tolerance * std::abs(line.mean));
  out.slope_per_rad = line.slope;
  out.slope_error_per_rad = line.slope_error;
  out.relaxation =
      s.size() >= options.min_relaxation_windows
          ? fit_relaxation(s)
          : FitResult::failure(FitStatus::too_few_points,
                               fmt::format("{} windows, a relaxation is fitted to at least {}",
                                           s.size(), options.min_relaxation_windows));

  const auto &f = out.relaxation;
  const double k_fit = threshold(options.resolve_sigma, f.dof);
  const bool resolved = f.ok() && f.dof > 0 && std::abs(f.value("dx")) > k_fit * f.error("dx") &&
                        f.value("theta_r") > k_fit * f.error("theta_r");
  const double k_line = threshold(options.resolve_sigma, static_cast<int>(s.size()) - 2);
  if (resolved) {
    out.approach = Approach::relaxing;
    const double dx = f.value("dx"), tr = f.value("theta_r");
    out.scatter = std::sqrt(f.reduced_chi2());
    out.steady = f.value("x_inf");
    out.steady_error = f.error("x_inf");
    const double below = std::max(out.scatter, tolerance);
    out.settled_rad =
        out.first_rad + (std::abs(dx) > below ? tr * std::log(std::abs(dx) / below) : 0.0);
    out.drift_at_last = dx * std::exp(-(out.last_rad - out.first_rad) / tr);
    // one exponential describes the tail too only if the later half's residuals have no trend
    std::vector<AngleSample> tail;
    for (std::size_t i = s.size() / 2; i < s.size(); ++i)
      tail.push_back(
          {s[i].angle_rad,
           s[i].value - relaxation_value(s[i].angle_rad, f.value("x_inf"), dx, tr, out.first_rad)});
    if (tail.size() >= 3) {
      const auto t = fit_line(tail);
      out.tail_slope_per_rad = t.slope;
      out.tail_slope_error_per_rad = t.slope_error;
      const bool onwards = t.slope * dx < 0.0; // dx > 0 approaches from above
      const bool resolved_trend =
          std::abs(t.slope) >
          threshold(options.resolve_sigma, static_cast<int>(tail.size()) - 2) * t.slope_error;
      // a creep that moves the quantity less than the tolerance over the tail does not matter
      const bool matters =
          std::abs(t.slope) * (tail.back().angle_rad - tail.front().angle_rad) > tolerance;
      if (onwards && resolved_trend && matters) {
        out.approach = Approach::creeping;
        out.steady.reset();
        out.steady_error.reset();
        out.settled_rad.reset();
      }
    }
  } else if (std::abs(line.slope) > k_line * line.slope_error) {
    out.approach = Approach::drifting;
    out.scatter = line.residual_sd;
  } else {
    out.approach = Approach::steady;
    out.scatter = line.sd;
    out.steady = line.mean;
    out.steady_error = line.sd / std::sqrt(static_cast<double>(s.size()));
    out.settled_rad = out.first_rad;
  }
  return out;
}

} // namespace splitbottom
