#pragma once

// The probability density of normalised forces f* = f / <f> as a histogram, and the fit of its
// tail to a stretched exponential (Eq. (6) of the paper, van Eerd et al. 2007):
//   P(f*) = A exp(-(f*/f0)^alpha)   for f* above `x_min` (1 in the paper).
//
// Tail fit: maximum likelihood on the binned counts (each bin's count is Poisson with mean
// mu_i = N w A exp(-(x_i/f0)^alpha), x_i the bin centre, N all samples, w the bin width), i.e.
// least squares on the Poisson deviance residuals sign(mu - n) sqrt(2 [mu - n + n ln(n/mu)]).
// Unlike least squares on ln P it needs no cut on small counts (empty bins count, as they must),
// so the far tail does not bias alpha. Errors: the inverse of the Poisson (Fisher) information
// at the optimum, sum_i grad mu_i grad mu_i^T / mu_i (SigmaScale::absolute: the counts are
// Poisson). Parameters "alpha", "f0", "log_A" (ln A).

#include "splitbottom/core/fit_result.hpp"

#include <cstddef>
#include <vector>

namespace splitbottom {

struct ForcePdfOptions {
  double bin_width = 0.1; // in f* (> 0); bin edges at integer multiples of it
};

struct PdfBin {
  double lo = 0.0, hi = 0.0; // [lo, hi)
  std::size_t count = 0;
  double density = 0.0; // count / (N w)
  double error = 0.0;   // sqrt(count) / (N w)

  double centre() const { return 0.5 * (lo + hi); }
};

struct ForcePdf {
  std::size_t n_samples = 0;
  double bin_width = 0.0;
  std::vector<PdfBin> bins; // contiguous, from the bin of the smallest sample to the largest's

  // sum of density * width: 1 for a non-empty histogram.
  double integral() const;
};

// Throws std::invalid_argument for bin_width <= 0 or non-finite samples. No samples: no bins.
ForcePdf make_force_pdf(const std::vector<double> &normalised_forces,
                        const ForcePdfOptions &options = {});

struct TailFitOptions {
  double x_min = 1.0;           // bins with lo >= x_min (bins straddling it are left out)
  std::size_t min_samples = 50; // in those bins
  std::size_t min_nonempty_bins = 5;
  int max_iterations = 200;
};

// Statuses: too_few_points (fewer samples or non-empty bins above x_min than required),
// no_convergence. alpha and f0 are kept > 0.
FitResult fit_stretched_exponential_tail(const ForcePdf &pdf, const TailFitOptions &options = {});

// A exp(-(x/f0)^alpha).
double stretched_exponential(double x, double log_A, double f0, double alpha);

} // namespace splitbottom
