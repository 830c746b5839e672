#include "splitbottom/fields/coarse_graining.hpp"

#include "fields/axisymmetric_kernel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splitbottom {

void validate(const CoarseGrainOptions &o)
{
  auto bad = [](const std::string &what) { throw std::invalid_argument("coarse_grain: " + what); };
  if (!(o.r_min_m >= 0.0) || !(o.r_max_m > o.r_min_m))
    bad(fmt::format("r range [{}, {}] m must have 0 <= r_min < r_max", o.r_min_m, o.r_max_m));
  if (!(o.z_max_m > o.z_min_m))
    bad(fmt::format("z range [{}, {}] m is empty", o.z_min_m, o.z_max_m));
  if (o.n_r == 0 || o.n_z == 0) bad(fmt::format("{} x {} cells", o.n_r, o.n_z));
  if (o.sectors < 1) bad(fmt::format("sectors = {} must be >= 1", o.sectors));
  if (!(o.width_m >= 0.0) || !std::isfinite(o.width_m))
    bad(fmt::format("width = {} m must be >= 0", o.width_m));
  if (o.width_m > 0.0 && !(o.cutoff > 0.0))
    bad(fmt::format("cutoff = {} widths must be > 0", o.cutoff));
  if (!(o.fine_cell_m >= 0.0) || !std::isfinite(o.fine_cell_m))
    bad(fmt::format("fine cell = {} m must be >= 0", o.fine_cell_m));
  if (o.width_m > 0.0 && o.fine_cell_m > 0.5 * o.width_m)
    bad(fmt::format("fine cell = {} m must be at most half the width {} m", o.fine_cell_m,
                    o.width_m));
}

namespace {

// Per snapshot: sum m phi and sum m omega phi on the cells.
struct Sums {
  std::vector<double> mass, mass_omega;
};

Sums sums(const ParticleFrame &f, const CoarseGrainOptions &o, detail::AxisymmetricKernel &kernel,
          std::size_t &used)
{
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (o.type != 0 && f.type[i] != o.type) continue;
    const double x = f.x_m[i], y = f.y_m[i];
    const double r = std::hypot(x, y);
    if (!(r > 0.0)) continue; // on the axis: no azimuth, no torus
    const double omega = (x * f.vy_m_per_s[i] - y * f.vx_m_per_s[i]) / (r * r);
    const double q[2] = {f.mass_kg[i], f.mass_kg[i] * omega};
    if (kernel.add(r, f.z_m[i], q)) ++used;
  }
  auto fields = kernel.take();
  return {std::move(fields[0]), std::move(fields[1])};
}

} // namespace

CoarseGrainedField coarse_grain(const std::vector<ParticleFrame> &snapshots,
                                const CoarseGrainOptions &options)
{
  validate(options);
  if (snapshots.empty()) throw std::invalid_argument("coarse_grain: no snapshot");
  CoarseGrainedField out;
  out.options = options;
  const std::size_t cells = options.n_r * options.n_z;
  std::vector<Sums> per;
  detail::AxisymmetricKernel kernel(options, 2);
  for (const auto &f : snapshots) {
    std::size_t used = 0;
    per.push_back(sums(f, options, kernel, used));
    if (used == 0)
      throw std::invalid_argument(fmt::format("coarse_grain: {} (step {}) has no grain of type "
                                              "{} in the domain",
                                              f.source, f.timestep, options.type));
    out.grain_samples += used;
  }
  out.snapshots = per.size();
  const double n = static_cast<double>(per.size());
  out.density_kg_per_m3.assign(cells, 0.0);
  out.density_error_kg_per_m3.assign(cells, 0.0);
  out.omega_rad_per_s.assign(cells, 0.0);
  out.omega_error_rad_per_s.assign(cells, 0.0);
  for (std::size_t c = 0; c < cells; ++c) {
    double rho = 0.0, weight = 0.0, moment = 0.0;
    for (const auto &s : per) {
      rho += s.mass[c] / n;
      weight += s.mass[c];
      moment += s.mass_omega[c];
    }
    out.density_kg_per_m3[c] = rho;
    if (!(weight > 0.0)) continue;
    const double omega = moment / weight;
    out.omega_rad_per_s[c] = omega;
    if (per.size() < 2) continue;
    double ss_rho = 0.0, ss_omega = 0.0;
    std::size_t occupied = 0;
    for (const auto &s : per) {
      ss_rho += (s.mass[c] - rho) * (s.mass[c] - rho);
      if (s.mass[c] > 0.0) {
        const double d = s.mass_omega[c] / s.mass[c] - omega;
        ss_omega += s.mass[c] * s.mass[c] * d * d;
        ++occupied;
      }
    }
    out.density_error_kg_per_m3[c] = std::sqrt(ss_rho / (n - 1.0) / n);
    if (occupied >= 2) {
      const double k = static_cast<double>(occupied);
      out.omega_error_rad_per_s[c] = std::sqrt(k / (k - 1.0) * ss_omega) / weight;
    }
  }
  return out;
}

Profile to_profile(const CoarseGrainedField &field, double rotation_rate_rad_per_s,
                   double min_density_fraction, double min_sigma)
{
  if (!(rotation_rate_rad_per_s > 0.0))
    throw std::invalid_argument(
        fmt::format("to_profile: rotation rate {} rad/s must be > 0", rotation_rate_rad_per_s));
  std::vector<double> occupied;
  for (const double rho : field.density_kg_per_m3)
    if (rho > 0.0) occupied.push_back(rho);
  Profile out;
  if (occupied.empty()) return out;
  std::nth_element(occupied.begin(), occupied.begin() + occupied.size() / 2, occupied.end());
  const double threshold = min_density_fraction * occupied[occupied.size() / 2];
  for (std::size_t iz = 0; iz < field.options.n_z; ++iz)
    for (std::size_t ir = 0; ir < field.options.n_r; ++ir) {
      const std::size_t c = field.index(ir, iz);
      if (!(field.density_kg_per_m3[c] >= threshold) || !(field.omega_error_rad_per_s[c] > 0.0))
        continue;
      out.push_back(
          {field.r_m(ir), field.z_m(iz), field.omega_rad_per_s[c] / rotation_rate_rad_per_s,
           std::max(min_sigma, field.omega_error_rad_per_s[c] / rotation_rate_rad_per_s)});
    }
  return out;
}

} // namespace splitbottom
