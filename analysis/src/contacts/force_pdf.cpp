#include "splitbottom/contacts/force_pdf.hpp"

#include "core/least_squares.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splitbottom {

double ForcePdf::integral() const
{
  double s = 0.0;
  for (const auto &b : bins) s += b.density * (b.hi - b.lo);
  return s;
}

ForcePdf make_force_pdf(const std::vector<double> &x, const ForcePdfOptions &options)
{
  const double w = options.bin_width;
  if (!(w > 0.0) || !std::isfinite(w))
    throw std::invalid_argument(fmt::format("force PDF: bin width {} must be > 0", w));
  ForcePdf pdf;
  pdf.n_samples = x.size();
  pdf.bin_width = w;
  if (x.empty()) return pdf;
  for (double v : x)
    if (!std::isfinite(v)) throw std::invalid_argument("force PDF: non-finite sample");
  const auto [lo_it, hi_it] = std::minmax_element(x.begin(), x.end());
  const auto first = static_cast<long long>(std::floor(*lo_it / w));
  const auto last = static_cast<long long>(std::floor(*hi_it / w));
  pdf.bins.resize(static_cast<std::size_t>(last - first + 1));
  for (std::size_t i = 0; i < pdf.bins.size(); ++i) {
    pdf.bins[i].lo = static_cast<double>(first + static_cast<long long>(i)) * w;
    pdf.bins[i].hi = pdf.bins[i].lo + w;
  }
  for (double v : x) {
    auto i = static_cast<long long>(std::floor(v / w)) - first;
    i = std::clamp<long long>(i, 0, static_cast<long long>(pdf.bins.size()) - 1);
    ++pdf.bins[static_cast<std::size_t>(i)].count;
  }
  const double norm = static_cast<double>(x.size()) * w;
  for (auto &b : pdf.bins) {
    b.density = static_cast<double>(b.count) / norm;
    b.error = std::sqrt(static_cast<double>(b.count)) / norm;
  }
  return pdf;
}

double stretched_exponential(double x, double log_A, double f0, double alpha)
{
  return std::exp(log_A - std::pow(x / f0, alpha));
}

FitResult fit_stretched_exponential_tail(const ForcePdf &pdf, const TailFitOptions &options)
{
  std::vector<const PdfBin *> bins;
  std::size_t samples = 0, nonempty = 0;
  for (const auto &b : pdf.bins)
    if (b.lo >= options.x_min - 1e-9 * pdf.bin_width) {
      bins.push_back(&b);
      samples += b.count;
      nonempty += b.count > 0;
    }
  if (samples < options.min_samples || nonempty < options.min_nonempty_bins)
    return FitResult::failure(
        FitStatus::too_few_points,
        fmt::format("{} forces in {} non-empty bins above f/<f> = {:g}; the tail fit needs at "
                    "least {} in {} bins",
                    samples, nonempty, options.x_min, options.min_samples,
                    options.min_nonempty_bins));

  const double Nw = static_cast<double>(pdf.n_samples) * pdf.bin_width;
  // p = (alpha, f0, log_A)
  auto mean_count = [&](const std::vector<double> &p, std::size_t i) {
    return Nw * stretched_exponential(bins[i]->centre(), p[2], p[1], p[0]);
  };
  auto residual = [&](double mu, double n) {
    const double d = n > 0.0 ? 2.0 * (mu - n + n * std::log(n / mu)) : 2.0 * mu;
    return (mu >= n ? 1.0 : -1.0) * std::sqrt(std::max(d, 0.0));
  };
  detail::LeastSquaresProblem problem;
  problem.n_residuals = bins.size();
  problem.n_params = 3;
  problem.residuals = [&](const std::vector<double> &p, std::vector<double> &f) {
    if (!(p[0] > 0.0) || !(p[1] > 0.0) || p[0] > 50.0) return false;
    for (std::size_t i = 0; i < bins.size(); ++i) {
      const double mu = mean_count(p, i);
      if (!std::isfinite(mu) || !(mu > 0.0)) return false;
      f[i] = residual(mu, static_cast<double>(bins[i]->count));
    }
    return true;
  };
  problem.jacobian = [&](const std::vector<double> &p, std::vector<double> &J) {
    if (!(p[0] > 0.0) || !(p[1] > 0.0)) return false;
    for (std::size_t i = 0; i < bins.size(); ++i) {
      const double mu = mean_count(p, i);
      const double n = static_cast<double>(bins[i]->count);
      const double r = residual(mu, n);
      // dr/dmu = (1 - n/mu) / r, -> 1/sqrt(mu) as mu -> n
      const double drdmu = std::abs(r) > 1e-8 ? (1.0 - n / mu) / r : 1.0 / std::sqrt(mu);
      const double u = bins[i]->centre() / p[1];
      const double ua = std::pow(u, p[0]);
      // d ln mu / d alpha = -ua ln u, d/d f0 = alpha ua / f0, d/d log_A = 1
      J[3 * i + 0] = drdmu * mu * (-ua * std::log(u));
      J[3 * i + 1] = drdmu * mu * (p[0] * ua / p[1]);
      J[3 * i + 2] = drdmu * mu;
    }
    return true;
  };

  // Start from an exponential tail: f0 = mean excess over x_min, A from the tail's count.
  double excess = 0.0;
  for (const auto *b : bins)
    excess += static_cast<double>(b->count) * (b->centre() - options.x_min);
  const double f00 = std::max(excess / static_cast<double>(samples), 0.1 * pdf.bin_width);
  const double log_A0 =
      std::log(static_cast<double>(samples) / (static_cast<double>(pdf.n_samples) * f00)) +
      options.x_min / f00;

  const auto solution =
      detail::solve_least_squares(problem, {1.0, f00, log_A0}, options.max_iterations);
  auto fit = detail::make_fit_result({"alpha", "f0", "log_A"}, solution, bins.size(),
                                     SigmaScale::absolute);
  if (!fit.ok()) return fit;
  // The covariance is the inverse of the expected (Fisher) information of the Poisson counts,
  // I_ab = sum_i (d mu_i/d a)(d mu_i/d b) / mu_i, rather than the deviance's Gauss-Newton matrix
  // (which undercounts the information of empty and near-empty bins).
  const auto &p = solution.params;
  double I[3][3] = {};
  for (std::size_t i = 0; i < bins.size(); ++i) {
    const double mu = mean_count(p, i);
    const double u = bins[i]->centre() / p[1];
    const double ua = std::pow(u, p[0]);
    const double d[3] = {-mu * ua * std::log(u), mu * p[0] * ua / p[1], mu};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) I[a][b] += d[a] * d[b] / mu;
  }
  const double det = I[0][0] * (I[1][1] * I[2][2] - I[1][2] * I[2][1]) -
                     I[0][1] * (I[1][0] * I[2][2] - I[1][2] * I[2][0]) +
                     I[0][2] * (I[1][0] * I[2][1] - I[1][1] * I[2][0]);
  if (!(std::abs(det) > 0.0) || !std::isfinite(det))
    return FitResult::failure(FitStatus::no_convergence,
                              "the tail does not determine alpha, f0 and A (singular information)");
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const int a1 = (a + 1) % 3, a2 = (a + 2) % 3, b1 = (b + 1) % 3, b2 = (b + 2) % 3;
      // inverse = adjugate / det: entry (b, a) is the cofactor of (a, b)
      fit.covariance[3 * b + a] = (I[a1][b1] * I[a2][b2] - I[a1][b2] * I[a2][b1]) / det;
    }
  for (int j = 0; j < 3; ++j) {
    const double var = fit.covariance[3 * j + j];
    if (!(var > 0.0) || !std::isfinite(var))
      return FitResult::failure(FitStatus::no_convergence,
                                "the tail does not determine " + fit.parameters[j].name);
    fit.parameters[j].error = std::sqrt(var);
  }
  return fit;
}

} // namespace splitbottom
