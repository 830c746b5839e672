#include "splitbottom/coarse_graining.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splitbottom {
namespace {

constexpr double kPi = 3.14159265358979323846;

void validate(const CoarseGrainOptions &o)
{
  auto bad = [](const std::string &what) { throw std::invalid_argument("coarse_grain: " + what); };
  if (!(o.r_min_m >= 0.0) || !(o.r_max_m > o.r_min_m))
    bad(fmt::format("r range [{}, {}] m must have 0 <= r_min < r_max", o.r_min_m, o.r_max_m));
  if (!(o.z_max_m > o.z_min_m))
    bad(fmt::format("z range [{}, {}] m is empty", o.z_min_m, o.z_max_m));
  if (o.n_r == 0 || o.n_z == 0) bad(fmt::format("{} x {} cells", o.n_r, o.n_z));
  if (!(o.width_m >= 0.0) || !std::isfinite(o.width_m))
    bad(fmt::format("width = {} m must be >= 0", o.width_m));
  if (o.width_m > 0.0 && !(o.cutoff > 0.0))
    bad(fmt::format("cutoff = {} widths must be > 0", o.cutoff));
}

// One axis of the separable kernel: the cells [first, last] a grain at x reaches, and
// g(c_k - x) summed with its images, by the recursion exp(-(d0 + j h)^2 / 2w^2) =
// exp(-d0^2/2w^2) * exp(-d0 h / w^2)^j * exp(-j^2 h^2 / 2w^2): two exponentials per image.
class GaussianAxis {
 public:
  GaussianAxis(double lo, double hi, std::size_t n, double w, double cutoff)
      : lo_(lo), h_((hi - lo) / static_cast<double>(n)), n_(n), w_(w),
        reach_(static_cast<std::size_t>(std::ceil(cutoff * w / h_)) + 1)
  {
    norm_ = 1.0 / (std::sqrt(2.0 * kPi) * w);
    q_.resize(2 * reach_ + 2);
    for (std::size_t j = 0; j < q_.size(); ++j) {
      const double d = static_cast<double>(j) * h_;
      q_[j] = std::exp(-d * d / (2.0 * w * w));
    }
    values_.resize(2 * reach_ + 2);
  }
  double centre(std::size_t k) const { return lo_ + (static_cast<double>(k) + 0.5) * h_; }

  // Sets first(), last() and value(k) for a grain at x with images (x*, factor) added.
  void evaluate(double x, const double *image_x, const double *image_factor, int n_images)
  {
    const double kx = (x - lo_) / h_ - 0.5; // fractional index of x
    const double k_lo = std::floor(kx) - static_cast<double>(reach_) + 1.0;
    first_ = k_lo < 0.0 ? 0 : static_cast<std::size_t>(k_lo);
    const double k_hi = std::ceil(kx) + static_cast<double>(reach_) - 1.0;
    last_ = k_hi < 0.0 ? 0 : std::min(n_ - 1, static_cast<std::size_t>(k_hi));
    empty_ = k_hi < 0.0 || first_ >= n_ || first_ > last_;
    if (empty_) return;
    std::fill(values_.begin(), values_.begin() + (last_ - first_ + 1), 0.0);
    add(x, 1.0);
    for (int i = 0; i < n_images; ++i) add(image_x[i], image_factor[i]);
  }
  bool empty() const { return empty_; }
  std::size_t first() const { return first_; }
  std::size_t last() const { return last_; }
  double value(std::size_t k) const { return values_[k - first_]; }

 private:
  void add(double x, double factor)
  {
    const double d0 = centre(first_) - x;
    double term = factor * norm_ * std::exp(-d0 * d0 / (2.0 * w_ * w_));
    const double step = std::exp(-d0 * h_ / (w_ * w_));
    double power = 1.0;
    const std::size_t n = last_ - first_ + 1;
    for (std::size_t j = 0; j < n && j < q_.size(); ++j) {
      values_[j] += term * power * q_[j];
      power *= step;
    }
  }

  double lo_, h_;
  std::size_t n_;
  double w_;
  std::size_t reach_;
  double norm_ = 0.0;
  std::vector<double> q_, values_;
  std::size_t first_ = 0, last_ = 0;
  bool empty_ = true;
};

struct Sums {
  std::vector<double> mass, mass_omega; // per cell, sum m phi and sum m omega phi
};

Sums gaussian_sums(const ParticleFrame &f, const CoarseGrainOptions &o, std::size_t &used)
{
  const std::size_t cells = o.n_r * o.n_z;
  Sums s{std::vector<double>(cells, 0.0), std::vector<double>(cells, 0.0)};
  GaussianAxis ra(o.r_min_m, o.r_max_m, o.n_r, o.width_m, o.cutoff);
  GaussianAxis za(o.z_min_m, o.z_max_m, o.n_z, o.width_m, o.cutoff);
  const double reach = o.cutoff * o.width_m;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (o.type != 0 && f.type[i] != o.type) continue;
    const double x = f.x_m[i], y = f.y_m[i], z = f.z_m[i];
    const double r = std::hypot(x, y);
    if (!(r > 0.0)) continue; // on the axis: no azimuth, no torus
    const double omega = (x * f.vy_m_per_s[i] - y * f.vx_m_per_s[i]) / (r * r);
    const double m = f.mass_kg[i];
    // images: mirrored at the walls within reach, with mass factor r*/r (see the header)
    double rx[2], rf[2], zx[1], zf[1];
    int nr = 0, nz = 0;
    if (o.images) {
      if (r - o.r_min_m < reach) {
        rx[nr] = 2.0 * o.r_min_m - r;
        rf[nr++] = rx[0] / r;
      }
      if (o.r_max_m - r < reach) {
        rx[nr] = 2.0 * o.r_max_m - r;
        rf[nr] = rx[nr] / r;
        ++nr;
      }
      if (z - o.z_min_m < reach) {
        zx[nz] = 2.0 * o.z_min_m - z;
        zf[nz++] = 1.0;
      }
    }
    ra.evaluate(r, rx, rf, nr);
    if (ra.empty()) continue;
    za.evaluate(z, zx, zf, nz);
    if (za.empty()) continue;
    ++used;
    for (std::size_t iz = za.first(); iz <= za.last(); ++iz) {
      const double gz = m * za.value(iz);
      double *mass = &s.mass[o.n_r * iz];
      double *mom = &s.mass_omega[o.n_r * iz];
      for (std::size_t ir = ra.first(); ir <= ra.last(); ++ir) {
        const double v = gz * ra.value(ir);
        mass[ir] += v;
        mom[ir] += v * omega;
      }
    }
  }
  // the torus: 1 / (2 pi r) at the cell centres
  for (std::size_t iz = 0; iz < o.n_z; ++iz)
    for (std::size_t ir = 0; ir < o.n_r; ++ir) {
      const double rc = ra.centre(ir);
      s.mass[ir + o.n_r * iz] /= 2.0 * kPi * rc;
      s.mass_omega[ir + o.n_r * iz] /= 2.0 * kPi * rc;
    }
  return s;
}

Sums binned_sums(const ParticleFrame &f, const CoarseGrainOptions &o, std::size_t &used)
{
  const std::size_t cells = o.n_r * o.n_z;
  Sums s{std::vector<double>(cells, 0.0), std::vector<double>(cells, 0.0)};
  const double hr = (o.r_max_m - o.r_min_m) / static_cast<double>(o.n_r);
  const double hz = (o.z_max_m - o.z_min_m) / static_cast<double>(o.n_z);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (o.type != 0 && f.type[i] != o.type) continue;
    const double x = f.x_m[i], y = f.y_m[i];
    const double r = std::hypot(x, y);
    const double kr = (r - o.r_min_m) / hr, kz = (f.z_m[i] - o.z_min_m) / hz;
    if (!(r > 0.0) || kr < 0.0 || kz < 0.0 || kr >= static_cast<double>(o.n_r) ||
        kz >= static_cast<double>(o.n_z))
      continue;
    const std::size_t c = static_cast<std::size_t>(kr) + o.n_r * static_cast<std::size_t>(kz);
    const double omega = (x * f.vy_m_per_s[i] - y * f.vx_m_per_s[i]) / (r * r);
    s.mass[c] += f.mass_kg[i];
    s.mass_omega[c] += f.mass_kg[i] * omega;
    ++used;
  }
  for (std::size_t ir = 0; ir < o.n_r; ++ir) {
    const double r1 = o.r_min_m + static_cast<double>(ir) * hr, r2 = r1 + hr;
    const double volume = kPi * (r2 * r2 - r1 * r1) * hz;
    for (std::size_t iz = 0; iz < o.n_z; ++iz) {
      s.mass[ir + o.n_r * iz] /= volume;
      s.mass_omega[ir + o.n_r * iz] /= volume;
    }
  }
  return s;
}

} // namespace

double CoarseGrainedField::r_m(std::size_t ir) const
{
  const double h = (options.r_max_m - options.r_min_m) / static_cast<double>(options.n_r);
  return options.r_min_m + (static_cast<double>(ir) + 0.5) * h;
}

double CoarseGrainedField::z_m(std::size_t iz) const
{
  const double h = (options.z_max_m - options.z_min_m) / static_cast<double>(options.n_z);
  return options.z_min_m + (static_cast<double>(iz) + 0.5) * h;
}

CoarseGrainedField coarse_grain(const std::vector<ParticleFrame> &snapshots,
                                const CoarseGrainOptions &options)
{
  validate(options);
  if (snapshots.empty()) throw std::invalid_argument("coarse_grain: no snapshot");
  CoarseGrainedField out;
  out.options = options;
  const std::size_t cells = options.n_r * options.n_z;
  std::vector<Sums> per;
  for (const auto &f : snapshots) {
    std::size_t used = 0;
    per.push_back(options.width_m > 0.0 ? gaussian_sums(f, options, used)
                                        : binned_sums(f, options, used));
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
