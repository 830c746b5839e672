#include "splitbottom/strain_rate_directions.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace splitbottom {

const char *to_string(EigenDirection direction)
{
  switch (direction) {
  case EigenDirection::compressive:
    return "compressive";
  case EigenDirection::tensile:
    return "tensile";
  case EigenDirection::neutral:
    return "neutral";
  }
  return "?";
}

const std::array<double, 3> &StrainRateDirections::operator[](EigenDirection d) const
{
  switch (d) {
  case EigenDirection::compressive:
    return compressive;
  case EigenDirection::tensile:
    return tensile;
  case EigenDirection::neutral:
    break;
  }
  return neutral;
}

OmegaGradient band_omega_gradient(const BandGeometry &band)
{
  return [band](double r_m, double z_m) -> std::optional<std::array<double, 2>> {
    const double h = 1e-4 * band.H_m;
    if (!(z_m - h > 0.0 && z_m + h < band.H_m)) return std::nullopt;
    const auto Rc = band.centre_m(z_m), Rc_lo = band.centre_m(z_m - h),
               Rc_hi = band.centre_m(z_m + h);
    const auto W = band.width_m(z_m), W_lo = band.width_m(z_m - h), W_hi = band.width_m(z_m + h);
    if (!Rc || !Rc_lo || !Rc_hi || !W || !W_lo || !W_hi || !(*W > 0.0)) return std::nullopt;
    const double dRc = (*Rc_hi - *Rc_lo) / (2.0 * h), dW = (*W_hi - *W_lo) / (2.0 * h);
    const double u = (r_m - *Rc) / *W;
    const double pi = std::acos(-1.0);
    // d omega/dr = A2 2/sqrt(pi) exp(-u^2) / W; d omega/dz = that times (-Rc' - u W')
    const double dr = band.step_sign * 0.5 * 2.0 / std::sqrt(pi) * std::exp(-u * u) / *W;
    return std::array<double, 2>{dr, dr * (-dRc - u * dW)};
  };
}

std::optional<StrainRateDirections> strain_rate_directions(const std::array<double, 3> &p,
                                                           double dr, double dz)
{
  const double r = std::hypot(p[0], p[1]);
  const double g = std::hypot(dr, dz);
  if (!(r > 0.0) || !(g > 0.0) || !std::isfinite(g)) return std::nullopt;
  const std::array<double, 3> e_r{p[0] / r, p[1] / r, 0.0};
  const std::array<double, 3> e_phi{-p[1] / r, p[0] / r, 0.0};
  const double nr = dr / g, nz = dz / g;
  const std::array<double, 3> n{nr * e_r[0], nr * e_r[1], nz};
  const double s = 1.0 / std::sqrt(2.0);
  StrainRateDirections d;
  for (int i = 0; i < 3; ++i) {
    d.compressive[i] = s * (e_phi[i] - n[i]);
    d.tensile[i] = s * (e_phi[i] + n[i]);
  }
  d.neutral = {e_phi[1] * n[2] - e_phi[2] * n[1], e_phi[2] * n[0] - e_phi[0] * n[2],
               e_phi[0] * n[1] - e_phi[1] * n[0]};
  return d;
}

std::optional<EigenDirection> classify_contact(const std::array<double, 3> &n,
                                               const StrainRateDirections &d, double threshold)
{
  for (const auto dir :
       {EigenDirection::compressive, EigenDirection::tensile, EigenDirection::neutral}) {
    const auto &v = d[dir];
    if (std::abs(n[0] * v[0] + n[1] * v[1] + n[2] * v[2]) >= threshold) return dir;
  }
  return std::nullopt;
}

DirectionSplit split_by_direction(const std::vector<ContactSample> &contacts,
                                  const OmegaGradient &gradient, double overall_mean_force_N,
                                  double threshold, const ForcePdfOptions &pdf_options)
{
  if (!(threshold > 1.0 / std::sqrt(2.0) && threshold <= 1.0))
    throw std::invalid_argument(fmt::format(
        "direction threshold {} must be in (1/sqrt(2), 1] so that the directions do not overlap",
        threshold));
  if (!(overall_mean_force_N > 0.0))
    throw std::invalid_argument(
        fmt::format("direction split: overall mean force {} N must be > 0", overall_mean_force_N));
  DirectionSplit split;
  split.threshold = threshold;
  split.overall_mean_force_N = overall_mean_force_N;
  split.n_contacts = contacts.size();
  for (int i = 0; i < 3; ++i) split.directions[i].direction = static_cast<EigenDirection>(i);
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const auto &c = contacts[k];
    const auto g = gradient(c.r_m(), c.z_m());
    const auto d = g ? strain_rate_directions(c.point_m, (*g)[0], (*g)[1]) : std::nullopt;
    if (!d) {
      ++split.n_without_gradient;
      continue;
    }
    if (const auto dir = classify_contact(c.unit_normal(), *d, threshold))
      split.directions[static_cast<int>(*dir)].contacts.push_back(k);
  }
  for (auto &dir : split.directions) {
    std::vector<double> x;
    double sum = 0.0;
    for (const auto k : dir.contacts) {
      sum += contacts[k].normal_force_N;
      x.push_back(contacts[k].normal_force_N / overall_mean_force_N);
    }
    if (!dir.contacts.empty()) {
      dir.mean_force_N = sum / static_cast<double>(dir.contacts.size());
      dir.relative_mean_force_N = dir.mean_force_N - overall_mean_force_N;
    }
    dir.pdf = make_force_pdf(x, pdf_options);
  }
  return split;
}

} // namespace splitbottom
