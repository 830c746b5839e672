#include "splitbottom/contacts/strain_rate_directions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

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
    if (!(z_m - h > band.base_height_m && z_m + h < band.H_m)) return std::nullopt;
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

namespace {

// Distinct values, merging those closer than tol.
std::vector<double> distinct(std::vector<double> v, double tol)
{
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (const double x : v)
    if (out.empty() || x - out.back() > tol) out.push_back(x);
  return out;
}

std::size_t nearest(const std::vector<double> &grid, double x)
{
  const auto it = std::lower_bound(grid.begin(), grid.end(), x);
  if (it == grid.begin()) return 0;
  if (it == grid.end()) return grid.size() - 1;
  const auto i = static_cast<std::size_t>(it - grid.begin());
  return x - grid[i - 1] < grid[i] - x ? i - 1 : i;
}

// The derivative along one axis at node i from the known neighbours.
std::optional<double> derivative(const std::vector<double> &x, const std::vector<double> &f,
                                 const std::vector<bool> &known, std::size_t i, std::size_t stride,
                                 std::size_t n, std::size_t k)
{
  const bool lo = k > 0 && known[i - stride], hi = k + 1 < n && known[i + stride];
  if (lo && hi) return (f[i + stride] - f[i - stride]) / (x[k + 1] - x[k - 1]);
  if (hi) return (f[i + stride] - f[i]) / (x[k + 1] - x[k]);
  if (lo) return (f[i] - f[i - stride]) / (x[k] - x[k - 1]);
  return std::nullopt;
}

} // namespace

OmegaGradient measured_omega_gradient(const Profile &profile)
{
  std::vector<double> rs, zs;
  for (const auto &s : profile) {
    rs.push_back(s.r_m);
    zs.push_back(s.z_m);
  }
  auto extent = [](const std::vector<double> &v) {
    return v.empty()
               ? 0.0
               : *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
  };
  const auto r = distinct(rs, 1e-6 * extent(rs)), z = distinct(zs, 1e-6 * extent(zs));
  if (r.size() < 2 || z.size() < 2)
    throw std::invalid_argument(fmt::format("measured_omega_gradient: the profile has {} radii "
                                            "and {} heights; a gradient needs two of each",
                                            r.size(), z.size()));
  const std::size_t nr = r.size(), nz = z.size();
  std::vector<double> omega(nr * nz, 0.0);
  std::vector<bool> known(nr * nz, false);
  for (const auto &s : profile) {
    const std::size_t c = nearest(r, s.r_m) + nr * nearest(z, s.z_m);
    omega[c] = s.omega;
    known[c] = true;
  }
  struct Node {
    bool ok = false;
    double dr = 0.0, dz = 0.0;
  };
  std::vector<Node> nodes(nr * nz);
  for (std::size_t iz = 0; iz < nz; ++iz)
    for (std::size_t ir = 0; ir < nr; ++ir) {
      const std::size_t c = ir + nr * iz;
      if (!known[c]) continue;
      const auto dr = derivative(r, omega, known, c, 1, nr, ir);
      const auto dz = derivative(z, omega, known, c, nr, nz, iz);
      if (dr && dz) nodes[c] = {true, *dr, *dz};
    }
  const double half_r = 0.5 * (r[1] - r[0]), half_z = 0.5 * (z[1] - z[0]);
  const double half_r_top = 0.5 * (r[nr - 1] - r[nr - 2]),
               half_z_top = 0.5 * (z[nz - 1] - z[nz - 2]);
  return [r, z, nodes, nr, half_r, half_z, half_r_top,
          half_z_top](double r_m, double z_m) -> std::optional<std::array<double, 2>> {
    if (r_m < r.front() - half_r || r_m > r.back() + half_r_top || z_m < z.front() - half_z ||
        z_m > z.back() + half_z_top)
      return std::nullopt;
    auto bracket = [](const std::vector<double> &g, double x, std::size_t &i0, double &t) {
      const auto it = std::upper_bound(g.begin(), g.end(), x);
      std::size_t i = it == g.begin() ? 0 : static_cast<std::size_t>(it - g.begin()) - 1;
      i = std::min(i, g.size() - 2);
      i0 = i;
      t = std::clamp((x - g[i]) / (g[i + 1] - g[i]), 0.0, 1.0);
    };
    std::size_t i0, j0;
    double tr, tz;
    bracket(r, r_m, i0, tr);
    bracket(z, z_m, j0, tz);
    double dr = 0.0, dz = 0.0, weight = 0.0;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const Node &node = nodes[(i0 + a) + nr * (j0 + b)];
        if (!node.ok) continue;
        const double w = (a ? tr : 1.0 - tr) * (b ? tz : 1.0 - tz);
        dr += w * node.dr;
        dz += w * node.dz;
        weight += w;
      }
    if (!(weight > 0.0)) return std::nullopt;
    return std::array<double, 2>{dr / weight, dz / weight};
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
