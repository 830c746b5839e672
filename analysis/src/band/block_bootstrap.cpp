#include "splitbottom/band/block_bootstrap.hpp"

#include <fmt/format.h>

#include <cmath>
#include <random>

namespace splitbottom {

const FitParameter *BootstrapResult::find(const std::string &name) const
{
  for (const auto &p : errors)
    if (p.name == name) return &p;
  return nullptr;
}

BootstrapResult block_bootstrap(const std::vector<HeightSample> &samples, const HeightFit &fit,
                                const BootstrapOptions &options)
{
  BootstrapResult out;
  out.block = options.block;
  out.resamples = options.resamples;
  if (options.block == 0 || options.resamples < 2) {
    out.reason = fmt::format("block = {} must be >= 1 and resamples = {} >= 2", options.block,
                             options.resamples);
    return out;
  }
  const std::size_t n = samples.size();
  if (n < 2 * options.block) {
    out.status = FitStatus::too_few_points;
    out.reason = fmt::format("{} samples are fewer than two blocks of {}", n, options.block);
    return out;
  }
  std::mt19937_64 rng(options.seed);
  std::uniform_int_distribution<std::size_t> start(0, n - options.block);
  std::vector<std::vector<double>> values; // per parameter, over the resamples that fitted
  std::vector<std::string> names;
  std::vector<HeightSample> resample;
  resample.reserve(n + options.block);
  for (std::size_t k = 0; k < options.resamples; ++k) {
    resample.clear();
    while (resample.size() < n) {
      const std::size_t s = start(rng);
      for (std::size_t j = 0; j < options.block; ++j) resample.push_back(samples[s + j]);
    }
    resample.resize(n);
    const auto result = fit(resample);
    if (!result.ok()) continue;
    if (names.empty())
      for (const auto &p : result.parameters) names.push_back(p.name);
    values.resize(names.size());
    for (std::size_t i = 0; i < names.size(); ++i) values[i].push_back(result.value(names[i]));
    ++out.resamples_ok;
  }
  if (2 * out.resamples_ok < options.resamples) {
    out.status = FitStatus::no_convergence;
    out.reason = fmt::format("only {} of {} resamples fitted", out.resamples_ok, options.resamples);
    return out;
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto &v = values[i];
    const double m = static_cast<double>(v.size());
    double mean = 0.0;
    for (const double x : v) mean += x / m;
    double ss = 0.0;
    for (const double x : v) ss += (x - mean) * (x - mean);
    out.errors.push_back({names[i], mean, std::sqrt(ss / (m - 1.0))});
  }
  out.status = FitStatus::ok;
  return out;
}

} // namespace splitbottom
