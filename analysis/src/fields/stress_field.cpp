#include "splitbottom/fields/stress_field.hpp"

#include "fields/axisymmetric_kernel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splitbottom {
namespace {

using Vec = std::array<double, 3>;

struct Basis {
  Vec er, ephi;
  double r;
};

// On the axis (r = 0) the basis is not defined: callers check r first.
Basis basis_at(double x, double y)
{
  const double r = std::hypot(x, y);
  return {{x / r, y / r, 0.0}, {-y / r, x / r, 0.0}, r};
}

// The symmetric part of a (x) b in the cylindrical basis, in StressComponent order.
void cylindrical(const Vec &a, const Vec &b, const Basis &e, double scale, double *out)
{
  const double ar = a[0] * e.er[0] + a[1] * e.er[1], ap = a[0] * e.ephi[0] + a[1] * e.ephi[1];
  const double br = b[0] * e.er[0] + b[1] * e.er[1], bp = b[0] * e.ephi[0] + b[1] * e.ephi[1];
  const double az = a[2], bz = b[2];
  out[0] = scale * ar * br;
  out[1] = scale * ap * bp;
  out[2] = scale * az * bz;
  out[3] = scale * 0.5 * (ar * bp + ap * br);
  out[4] = scale * 0.5 * (ar * bz + az * br);
  out[5] = scale * 0.5 * (ap * bz + az * bp);
}

// Bilinear interpolation between cell centres over the cells with mass, clamped at the edges.
class CellInterpolator {
 public:
  CellInterpolator(const CoarseGrainOptions &o, const std::vector<double> &mass)
      : o_(o), mass_(mass)
  {
  }
  double operator()(const std::vector<double> &field, double r, double z) const
  {
    std::size_t i0, j0;
    double tr, tz;
    locate((r - o_.r_min_m) / o_.cell_r_m() - 0.5, o_.n_r, i0, tr);
    locate((z - o_.z_min_m) / o_.cell_z_m() - 0.5, o_.n_z, j0, tz);
    double sum = 0.0, weight = 0.0;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const std::size_t i = std::min(i0 + a, o_.n_r - 1), j = std::min(j0 + b, o_.n_z - 1);
        const std::size_t c = i + o_.n_r * j;
        if (!(mass_[c] > 0.0)) continue;
        const double w = (a ? tr : 1.0 - tr) * (b ? tz : 1.0 - tz);
        sum += w * field[c];
        weight += w;
      }
    return weight > 0.0 ? sum / weight : 0.0;
  }

 private:
  static void locate(double k, std::size_t n, std::size_t &i0, double &t)
  {
    const double top = static_cast<double>(n > 1 ? n - 2 : 0);
    const double k0 = std::clamp(std::floor(k), 0.0, top);
    i0 = static_cast<std::size_t>(k0);
    t = n > 1 ? std::clamp(k - k0, 0.0, 1.0) : 0.0;
  }
  const CoarseGrainOptions &o_;
  const std::vector<double> &mass_;
};

// Mean and standard error over snapshots, per cell.
void mean_and_error(const std::vector<std::vector<double>> &per, std::vector<double> &mean,
                    std::vector<double> &error)
{
  const std::size_t cells = per.front().size();
  const double n = static_cast<double>(per.size());
  mean.assign(cells, 0.0);
  error.assign(cells, 0.0);
  for (std::size_t c = 0; c < cells; ++c) {
    double m = 0.0;
    for (const auto &s : per) m += s[c] / n;
    mean[c] = m;
    if (per.size() < 2) continue;
    double ss = 0.0;
    for (const auto &s : per) ss += (s[c] - m) * (s[c] - m);
    error[c] = std::sqrt(ss / (n - 1.0) / n);
  }
}

} // namespace

const char *to_string(StressComponent c)
{
  switch (c) {
  case StressComponent::rr:
    return "rr";
  case StressComponent::phiphi:
    return "phiphi";
  case StressComponent::zz:
    return "zz";
  case StressComponent::rphi:
    return "rphi";
  case StressComponent::rz:
    return "rz";
  case StressComponent::phiz:
    return "phiz";
  }
  return "?";
}

StressField coarse_grain_stress(const std::vector<ParticleFrame> &particles,
                                const std::vector<ContactSet> &contacts,
                                const StressFieldOptions &options)
{
  const auto &o = options.grid;
  validate(o);
  if (particles.empty()) throw std::invalid_argument("coarse_grain_stress: no snapshot");
  if (contacts.size() != particles.size())
    throw std::invalid_argument(fmt::format("coarse_grain_stress: {} contact sets for {} "
                                            "particle snapshots",
                                            contacts.size(), particles.size()));
  if (options.branch_points == 0)
    throw std::invalid_argument("coarse_grain_stress: branch_points = 0");
  StressField out;
  out.options = options;
  out.snapshots = particles.size();
  const std::size_t cells = o.n_r * o.n_z;
  auto selected = [&](const ParticleFrame &f, std::size_t i) {
    return o.type == 0 || f.type[i] == o.type;
  };

  // The mean velocity field over all snapshots: sum m, m v_r, m omega, m v_z.
  std::vector<double> m(cells, 0.0), mvr(cells, 0.0), mom(cells, 0.0), mvz(cells, 0.0);
  std::vector<std::vector<double>> density;
  detail::AxisymmetricKernel mean_kernel(o, 4);
  for (const auto &f : particles) {
    std::size_t used = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (!selected(f, i)) continue;
      const auto e = basis_at(f.x_m[i], f.y_m[i]);
      if (!(e.r > 0.0)) continue; // on the axis: no azimuth
      const Vec v{f.vx_m_per_s[i], f.vy_m_per_s[i], f.vz_m_per_s[i]};
      const double vr = v[0] * e.er[0] + v[1] * e.er[1];
      const double vp = v[0] * e.ephi[0] + v[1] * e.ephi[1];
      const double mi = f.mass_kg[i];
      const double q[4] = {mi, mi * vr, mi * vp / e.r, mi * v[2]};
      if (mean_kernel.add(e.r, f.z_m[i], q)) ++used;
    }
    if (used == 0)
      throw std::invalid_argument(fmt::format("coarse_grain_stress: {} (step {}) has no grain of "
                                              "type {} in the domain",
                                              f.source, f.timestep, o.type));
    out.grain_samples += used;
    auto s = mean_kernel.take();
    for (std::size_t c = 0; c < cells; ++c) {
      m[c] += s[0][c];
      mvr[c] += s[1][c];
      mom[c] += s[2][c];
      mvz[c] += s[3][c];
    }
    density.push_back(std::move(s[0]));
  }
  std::vector<double> unused;
  mean_and_error(density, out.density_kg_per_m3, unused);
  out.v_r_m_per_s.assign(cells, 0.0);
  out.omega_rad_per_s.assign(cells, 0.0);
  out.v_z_m_per_s.assign(cells, 0.0);
  for (std::size_t c = 0; c < cells; ++c)
    if (m[c] > 0.0) {
      out.v_r_m_per_s[c] = mvr[c] / m[c];
      out.omega_rad_per_s[c] = mom[c] / m[c];
      out.v_z_m_per_s[c] = mvz[c] / m[c];
    }
  const CellInterpolator mean_at(o, m);

  // Per snapshot: kinetic and contact parts.
  detail::AxisymmetricKernel kinetic_kernel(o, kStressComponents);
  detail::AxisymmetricKernel contact_kernel(o, kStressComponents);
  std::array<std::vector<std::vector<double>>, kStressComponents> kin, con;
  std::vector<std::vector<double>> pressure;
  const double nb = static_cast<double>(options.branch_points);
  double q[kStressComponents];
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const auto &f = particles[k];
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (!selected(f, i)) continue;
      const auto e = basis_at(f.x_m[i], f.y_m[i]);
      if (!(e.r > 0.0)) continue;
      const double z = f.z_m[i];
      const Vec V{mean_at(out.v_r_m_per_s, e.r, z), mean_at(out.omega_rad_per_s, e.r, z) * e.r,
                  mean_at(out.v_z_m_per_s, e.r, z)};
      // the fluctuation in Cartesian components
      const Vec mean{V[0] * e.er[0] + V[1] * e.ephi[0], V[0] * e.er[1] + V[1] * e.ephi[1], V[2]};
      const Vec dv{f.vx_m_per_s[i] - mean[0], f.vy_m_per_s[i] - mean[1], f.vz_m_per_s[i] - mean[2]};
      cylindrical(dv, dv, e, f.mass_kg[i], q);
      kinetic_kernel.add(e.r, z, q);
    }
    out.wall_pairs_left_out += contacts[k].wall_pairs_left_out;
    for (const auto &c : contacts[k].contacts) {
      const Vec x2 = c.centre2_m();
      for (std::size_t j = 0; j < options.branch_points; ++j) {
        const double s = (static_cast<double>(j) + 0.5) / nb;
        const Vec x{x2[0] + s * c.branch_m[0], x2[1] + s * c.branch_m[1],
                    x2[2] + s * c.branch_m[2]};
        const auto e = basis_at(x[0], x[1]);
        if (!(e.r > 0.0)) continue;
        cylindrical(c.force_N, c.branch_m, e, 1.0 / nb, q);
        if (contact_kernel.add(e.r, x[2], q)) ++out.contact_samples;
      }
    }
    auto ks = kinetic_kernel.take();
    auto cs = contact_kernel.take();
    std::vector<double> p(cells, 0.0);
    for (std::size_t c = 0; c < cells; ++c)
      for (std::size_t a = 0; a < 3; ++a) p[c] += (ks[a][c] + cs[a][c]) / 3.0;
    pressure.push_back(std::move(p));
    for (std::size_t a = 0; a < kStressComponents; ++a) {
      kin[a].push_back(std::move(ks[a]));
      con[a].push_back(std::move(cs[a]));
    }
  }
  for (std::size_t a = 0; a < kStressComponents; ++a) {
    mean_and_error(kin[a], out.kinetic_Pa[a], out.kinetic_error_Pa[a]);
    mean_and_error(con[a], out.contact_Pa[a], out.contact_error_Pa[a]);
  }
  mean_and_error(pressure, out.pressure_Pa, out.pressure_error_Pa);
  return out;
}

std::vector<StressLayer> layer_means(const StressField &f, double g)
{
  if (!(g > 0.0)) throw std::invalid_argument(fmt::format("layer_means: g = {} m/s^2", g));
  const auto &o = f.options.grid;
  const double hz = o.cell_z_m();
  std::vector<StressLayer> out(o.n_z);
  for (std::size_t iz = 0; iz < o.n_z; ++iz) {
    StressLayer &l = out[iz];
    l.z_m = f.z_m(iz);
    double volume = 0.0, var = 0.0;
    for (std::size_t ir = 0; ir < o.n_r; ++ir) {
      const std::size_t c = f.index(ir, iz);
      const double v = f.r_m(ir); // the ring's volume, up to 2 pi h_r h_z
      volume += v;
      l.density_kg_per_m3 += v * f.density_kg_per_m3[c];
      l.pressure_Pa += v * f.pressure_Pa[c];
      var += v * v * f.pressure_error_Pa[c] * f.pressure_error_Pa[c];
      for (std::size_t a = 0; a < 3; ++a) {
        l.contact_pressure_Pa += v * f.contact_Pa[a][c] / 3.0;
        l.kinetic_pressure_Pa += v * f.kinetic_Pa[a][c] / 3.0;
      }
      l.sigma_zz_Pa += v * (f.contact_Pa[2][c] + f.kinetic_Pa[2][c]);
    }
    l.density_kg_per_m3 /= volume;
    l.pressure_Pa /= volume;
    l.pressure_error_Pa = std::sqrt(var) / volume;
    l.contact_pressure_Pa /= volume;
    l.kinetic_pressure_Pa /= volume;
    l.sigma_zz_Pa /= volume;
  }
  double above = 0.0;
  for (std::size_t k = o.n_z; k-- > 0;) {
    out[k].weight_above_Pa = above + 0.5 * g * out[k].density_kg_per_m3 * hz;
    above += g * out[k].density_kg_per_m3 * hz;
  }
  return out;
}

} // namespace splitbottom
