#include "splitbottom/band/band_analysis.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace splitbottom {

std::size_t BandAnalysis::rows_ok() const
{
  std::size_t n = 0;
  for (const auto &row : rows) n += row.erf.ok() ? 1 : 0;
  return n;
}

BandAnalysis analyse_band(const Profile &profile, const BandAnalysisOptions &options)
{
  const double H = options.H_m, Rs = options.Rs_m;
  if (!(std::isfinite(H) && H > 0.0))
    throw std::invalid_argument(fmt::format("filling height H = {} m must be > 0", H));
  if (!(std::isfinite(Rs) && Rs > H))
    throw std::invalid_argument(
        fmt::format("split radius Rs = {} m must exceed the filling height H = {} m", Rs, H));
  const double z0 = options.base_height_m;
  if (!(std::isfinite(z0) && z0 >= 0.0 && z0 < H))
    throw std::invalid_argument(
        fmt::format("base height z0 = {} m must lie in [0, H) with H = {} m", z0, H));
  if (!(options.zmin_over_H >= 0.0 && options.zmin_over_H < options.zmax_over_H &&
        options.zmax_over_H <= 1.0))
    throw std::invalid_argument(fmt::format("z/H range [{}, {}] must satisfy 0 <= zmin < zmax <= 1",
                                            options.zmin_over_H, options.zmax_over_H));

  BandAnalysis out;
  out.H_m = H;
  out.Rs_m = Rs;
  out.base_height_m = z0;
  const double D = H - z0; // the depth of the flow the laws see
  out.zmin_over_H = options.zmin_over_H;
  out.zmax_over_H = options.zmax_over_H;

  // Slack so that a row written at exactly z/H = zmax is not lost to round-off.
  constexpr double kRangeSlack = 1e-9;
  std::vector<HeightSample> centres, widths;
  for (const auto &row : rows_by_height(profile)) {
    const double zh = out.z_over_H(row.z_m);
    if (zh < options.zmin_over_H - kRangeSlack || zh > options.zmax_over_H + kRangeSlack) {
      ++out.rows_outside_range;
      continue;
    }
    BandRow band_row{row.z_m, row.samples.size(), fit_erf_profile(row.samples, options.erf)};
    if (band_row.erf.ok()) {
      const double z = std::min(std::max(row.z_m - z0, 0.0), D);
      const auto &Rc = band_row.erf.at("Rc");
      const auto &W = band_row.erf.at("W");
      centres.push_back({z, Rc.value, Rc.error});
      if (z > 0.0) widths.push_back({z, W.value, W.error});
    }
    out.rows.push_back(std::move(band_row));
  }

  out.unger = fit_unger(centres, D, Rs, options.unger);
  out.ries = fit_ries(widths, D, options.ries);
  if (options.bootstrap_resamples > 0) {
    BootstrapOptions b;
    b.block = options.bootstrap_block;
    b.resamples = options.bootstrap_resamples;
    if (out.unger.ok())
      out.unger_bootstrap = block_bootstrap(
          centres, [&](const auto &s) { return fit_unger(s, D, Rs, options.unger); }, b);
    if (out.ries.ok())
      out.ries_bootstrap = block_bootstrap(
          widths, [&](const auto &s) { return fit_ries(s, D, options.ries); }, b);
  }
  // Too few points here means too few rows fitted: say how many, so the cause is visible.
  const std::string rows_note =
      fmt::format(" ({} of {} rows in z/H range [{}, {}] fitted)", out.rows_ok(), out.rows.size(),
                  options.zmin_over_H, options.zmax_over_H);
  for (FitResult *fit : {&out.unger, &out.ries})
    if (fit->status == FitStatus::too_few_points) fit->reason += rows_note;
  return out;
}

} // namespace splitbottom
