#include "splitbottom/band/erf_profile_fit.hpp"

#include "core/least_squares.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace splitbottom {
namespace {

constexpr double kTwoOverSqrtPi = 1.1283791670955126;
// Normal CDF at -1 and +1 sigma: the 16% and 84% levels of the rise.
constexpr double kLowLevel = 0.15865525393145707;
constexpr double kHighLevel = 0.8413447460685429;

std::vector<RadialSample> sorted_by_radius(std::vector<RadialSample> s)
{
  std::sort(s.begin(), s.end(),
            [](const RadialSample &a, const RadialSample &b) { return a.r_m < b.r_m; });
  return s;
}

// 3-point running mean: enough to keep single noisy bins from setting the levels.
std::vector<double> smoothed_omega(const std::vector<RadialSample> &s)
{
  const std::size_t n = s.size();
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i == 0 ? 0 : i - 1, hi = std::min(n - 1, i + 1);
    double sum = 0.0;
    for (std::size_t j = lo; j <= hi; ++j) sum += s[j].omega;
    out[i] = sum / static_cast<double>(hi - lo + 1);
  }
  return out;
}

double median(std::vector<double> v)
{
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Radius where a non-decreasing sequence m(r) first reaches `level`, linearly interpolated.
double crossing(const std::vector<RadialSample> &s, const std::vector<double> &m, double level)
{
  if (m.front() >= level) return s.front().r_m;
  for (std::size_t i = 1; i < m.size(); ++i) {
    if (m[i] >= level) {
      const double t = (m[i] > m[i - 1]) ? (level - m[i - 1]) / (m[i] - m[i - 1]) : 0.5;
      return s[i - 1].r_m + t * (s[i].r_m - s[i - 1].r_m);
    }
  }
  return s.back().r_m;
}

bool invalid_sample(const RadialSample &s)
{
  return !std::isfinite(s.r_m) || !std::isfinite(s.omega) || !std::isfinite(s.sigma) ||
         s.sigma <= 0.0;
}

// Each plateau must be sampled by this many points outside Rc -+ margin W, or a step sharper than
// the bin spacing right at the edge would pass as a band.
constexpr int kMinPlateauPoints = 2;

// Why a band at (Rc, W) sits against an end of the (sorted) data, or "" if it does not.
std::string wall_problem(const std::vector<RadialSample> &s, double Rc, double W, double margin)
{
  const double r_min = s.front().r_m, r_max = s.back().r_m;
  if (Rc < r_min || Rc > r_max)
    return fmt::format("band centre Rc = {:.5g} m lies outside the data [{:.5g}, {:.5g}] m", Rc,
                       r_min, r_max);
  if (Rc - margin * W < r_min || Rc + margin * W > r_max)
    return fmt::format("band centre Rc = {:.5g} m is within {:g} W (W = {:.4g} m) of the data "
                       "end ([{:.5g}, {:.5g}] m)",
                       Rc, margin, W, r_min, r_max);
  int inner = 0, outer = 0;
  for (const auto &p : s) {
    inner += p.r_m < Rc - margin * W ? 1 : 0;
    outer += p.r_m > Rc + margin * W ? 1 : 0;
  }
  if (inner < kMinPlateauPoints || outer < kMinPlateauPoints)
    return fmt::format("band centre Rc = {:.5g} m (W = {:.4g} m) leaves only {} point(s) on the "
                       "{} plateau",
                       Rc, W, std::min(inner, outer), inner < outer ? "inner" : "outer");
  return {};
}

// F statistic of the 4-parameter erf against the 1-parameter weighted constant.
double f_statistic_against_constant(const std::vector<RadialSample> &s, double chi2_erf, int dof)
{
  double sw = 0.0, swy = 0.0;
  for (const auto &p : s) {
    const double w = 1.0 / (p.sigma * p.sigma);
    sw += w;
    swy += w * p.omega;
  }
  const double mean = swy / sw;
  double chi2_const = 0.0;
  for (const auto &p : s) chi2_const += (p.omega - mean) * (p.omega - mean) / (p.sigma * p.sigma);
  const double gain = (chi2_const - chi2_erf) / 3.0;
  if (chi2_erf <= 0.0 || dof <= 0)
    return gain > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
  return gain / (chi2_erf / dof);
}

} // namespace

double erf_profile(double r_m, const ErfParameters &p)
{
  return p.A1 + p.A2 * std::erf((r_m - p.Rc_m) / p.W_m);
}

ErfParameters erf_initial_guess(const std::vector<RadialSample> &samples)
{
  ErfParameters g;
  if (samples.size() < 2) return g;
  const auto s = sorted_by_radius(samples);
  const auto y = smoothed_omega(s);
  const double lo = *std::min_element(y.begin(), y.end());
  const double hi = *std::max_element(y.begin(), y.end());
  const bool rising = y.back() >= y.front();
  g.A1 = 0.5 * (hi + lo);
  g.A2 = (rising ? 0.5 : -0.5) * (hi - lo);

  std::vector<double> spacing;
  for (std::size_t i = 1; i < s.size(); ++i) spacing.push_back(s[i].r_m - s[i - 1].r_m);
  const double dr = std::max(median(spacing), 1e-12);
  if (hi <= lo) {
    g.Rc_m = 0.5 * (s.front().r_m + s.back().r_m);
    g.W_m = dr;
    return g;
  }

  // Normalised rise p in [0, 1], made monotone by averaging the running maximum from the left and
  // the running minimum from the right; noise then cannot create spurious crossings.
  const std::size_t n = s.size();
  std::vector<double> p(n), up(n), down(n), m(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double q = (y[i] - lo) / (hi - lo);
    p[i] = rising ? q : 1.0 - q;
  }
  up[0] = p[0];
  for (std::size_t i = 1; i < n; ++i) up[i] = std::max(up[i - 1], p[i]);
  down[n - 1] = p[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) down[i] = std::min(down[i + 1], p[i]);
  for (std::size_t i = 0; i < n; ++i) m[i] = 0.5 * (up[i] + down[i]);

  g.Rc_m = crossing(s, m, 0.5);
  // For omega = A1 + A2 erf((r - Rc)/W) the 16-84% rise spans 2 sigma = sqrt(2) W.
  g.W_m = (crossing(s, m, kHighLevel) - crossing(s, m, kLowLevel)) / std::sqrt(2.0);
  if (!(g.W_m > 0.5 * dr)) g.W_m = dr;
  return g;
}

FitResult fit_erf_profile(const std::vector<RadialSample> &samples, const ErfFitOptions &options)
{
  if (samples.size() < static_cast<std::size_t>(kMinErfPoints))
    return FitResult::failure(
        FitStatus::too_few_points,
        fmt::format("{} points, the erf fit needs at least {}", samples.size(), kMinErfPoints));
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (invalid_sample(samples[i]))
      return FitResult::failure(
          FitStatus::bad_input,
          fmt::format("point {} (r = {}, omega = {}, sigma = {}) is non-finite or has sigma <= 0",
                      i, samples[i].r_m, samples[i].omega, samples[i].sigma));

  const auto s = sorted_by_radius(samples);
  const double r_min = s.front().r_m, r_max = s.back().r_m;
  if (!(r_max > r_min))
    return FitResult::failure(FitStatus::bad_input, "all points have the same radius");

  // No step worth fitting: compare the smoothed range with the typical error bar.
  const auto y = smoothed_omega(s);
  const double step = *std::max_element(y.begin(), y.end()) - *std::min_element(y.begin(), y.end());
  std::vector<double> sig;
  for (const auto &p : s) sig.push_back(p.sigma);
  const double noise = median(sig);
  if (step < options.min_step_over_noise * noise)
    return FitResult::failure(
        FitStatus::no_band,
        fmt::format("the profile varies by {:.3g}, only {:.2g} times its typical error {:.3g}",
                    step, step / noise, noise));

  const ErfParameters guess = erf_initial_guess(s);

  detail::LeastSquaresProblem problem;
  problem.n_residuals = s.size();
  problem.n_params = 4;
  problem.residuals = [&s](const std::vector<double> &p, std::vector<double> &f) {
    if (p[3] == 0.0) return false;
    for (std::size_t i = 0; i < s.size(); ++i)
      f[i] = (p[0] + p[1] * std::erf((s[i].r_m - p[2]) / p[3]) - s[i].omega) / s[i].sigma;
    return true;
  };
  problem.jacobian = [&s](const std::vector<double> &p, std::vector<double> &J) {
    if (p[3] == 0.0) return false;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double u = (s[i].r_m - p[2]) / p[3];
      const double bump = p[1] * kTwoOverSqrtPi * std::exp(-u * u) / p[3];
      const double inv = 1.0 / s[i].sigma;
      J[4 * i + 0] = inv;
      J[4 * i + 1] = std::erf(u) * inv;
      J[4 * i + 2] = -bump * inv;
      J[4 * i + 3] = -bump * u * inv;
    }
    return true;
  };

  const auto solution = detail::solve_least_squares(
      problem, {guess.A1, guess.A2, guess.Rc_m, guess.W_m}, options.max_iterations);
  FitResult fit =
      detail::make_fit_result({"A1", "A2", "Rc", "W"}, solution, s.size(), options.sigma_scale);
  if (!fit.ok()) {
    // Classify the failure by what the data show at the initial guess: no significant step, or a
    // band against the wall (the usual reason for an ill-determined fit), else a plain failure.
    double chi2_guess = 0.0;
    for (const auto &p : s) {
      const double d = (erf_profile(p.r_m, guess) - p.omega) / p.sigma;
      chi2_guess += d * d;
    }
    const int dof = static_cast<int>(s.size()) - 4;
    const double F = f_statistic_against_constant(s, chi2_guess, dof);
    if (F < options.min_f_statistic)
      return FitResult::failure(
          FitStatus::no_band, fmt::format("no significant step (F = {:.3g} at the initial guess); "
                                          "the fit failed: {}",
                                          F, fit.reason));
    const auto wall = wall_problem(s, guess.Rc_m, guess.W_m, options.wall_margin_widths);
    if (!wall.empty())
      return FitResult::failure(FitStatus::band_at_wall,
                                wall + " (estimated from the data; the fit failed: " + fit.reason +
                                    ")");
    return fit;
  }

  // (A2, W) and (-A2, -W) describe the same curve; report W > 0.
  if (fit.parameters[3].value < 0.0) {
    fit.parameters[1].value = -fit.parameters[1].value;
    fit.parameters[3].value = -fit.parameters[3].value;
    const double sign[4] = {1.0, -1.0, 1.0, -1.0};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) fit.covariance[4 * i + j] *= sign[i] * sign[j];
  }

  const double Rc = fit.parameters[2].value, W = fit.parameters[3].value;
  const double F = f_statistic_against_constant(s, fit.chi2, fit.dof);
  if (F < options.min_f_statistic)
    return FitResult::failure(
        FitStatus::no_band,
        fmt::format(
            "the erf fits no better than a constant (F = {:.3g} < {:g}): no significant step", F,
            options.min_f_statistic));
  if (W > r_max - r_min)
    return FitResult::failure(
        FitStatus::no_band,
        fmt::format("fitted width W = {:.4g} m exceeds the data range {:.4g} m: no localised band",
                    W, r_max - r_min));
  if (const auto wall = wall_problem(s, Rc, W, options.wall_margin_widths); !wall.empty())
    return FitResult::failure(FitStatus::band_at_wall, wall);
  return fit;
}

} // namespace splitbottom
