#pragma once

// Moving-block bootstrap of a fit over samples ordered by height. Neighbouring heights of one
// run share grains and are correlated, so the covariance errors of a law fitted to them are too
// small; resampling blocks of consecutive samples keeps the correlation within a block.
// Each resample draws ceil(n / block) block starts uniformly (blocks of `block` consecutive
// samples, not wrapping), keeps the first n samples, and refits; the error of a parameter is the
// standard deviation of its value over the resamples that fitted.

#include "splitbottom/core/fit_result.hpp"
#include "splitbottom/core/samples.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace splitbottom {

struct BootstrapOptions {
  std::size_t block = 3;       // consecutive samples per block, >= 1
  std::size_t resamples = 400; // >= 2
  std::uint64_t seed = 1;
};

struct BootstrapResult {
  FitStatus status = FitStatus::bad_input;
  std::string reason; // empty when ok
  std::size_t block = 0, resamples = 0, resamples_ok = 0;
  std::vector<FitParameter> errors; // name, value (mean over resamples), error (their spread)

  bool ok() const { return status == FitStatus::ok; }
  // nullptr when absent
  const FitParameter *find(const std::string &name) const;
};

using HeightFit = std::function<FitResult(const std::vector<HeightSample> &)>;

// Statuses: too_few_points (fewer than two blocks of samples), no_convergence (fewer than half
// of the resamples fitted), bad_input (block 0 or fewer than 2 resamples).
BootstrapResult block_bootstrap(const std::vector<HeightSample> &samples, const HeightFit &fit,
                                const BootstrapOptions &options);

} // namespace splitbottom
