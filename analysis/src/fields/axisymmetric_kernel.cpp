#include "fields/axisymmetric_kernel.hpp"

#include <algorithm>
#include <cmath>

namespace splitbottom::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

double gaussian(double d, double w)
{
  return std::exp(-d * d / (2.0 * w * w)) / (std::sqrt(2.0 * kPi) * w);
}

// One axis of the direct kernel: the cells [first, last] a sample at x reaches, and g(c_k - x)
// summed with its images, by the recursion exp(-(d0 + j h)^2 / 2w^2) =
// exp(-d0^2/2w^2) * exp(-d0 h / w^2)^j * exp(-j^2 h^2 / 2w^2): two exponentials per image.
struct DirectAxis {
  double lo, h, w;
  std::size_t n, reach;
  std::vector<double> q;

  DirectAxis(double lo_, double hi, std::size_t n_, double w_, double cutoff)
      : lo(lo_), h((hi - lo_) / static_cast<double>(n_)), w(w_), n(n_),
        reach(static_cast<std::size_t>(std::ceil(cutoff * w_ / h)) + 1)
  {
    q.resize(2 * reach + 2);
    for (std::size_t j = 0; j < q.size(); ++j) {
      const double d = static_cast<double>(j) * h;
      q[j] = std::exp(-d * d / (2.0 * w * w));
    }
  }
  double centre(std::size_t k) const { return lo + (static_cast<double>(k) + 0.5) * h; }

  // The cells reached from x, or false.
  bool range(double x, std::size_t &first, std::size_t &last) const
  {
    const double kx = (x - lo) / h - 0.5;
    const double k_lo = std::floor(kx) - static_cast<double>(reach) + 1.0;
    const double k_hi = std::ceil(kx) + static_cast<double>(reach) - 1.0;
    if (k_hi < 0.0 || k_lo > static_cast<double>(n - 1)) return false;
    first = k_lo < 0.0 ? 0 : static_cast<std::size_t>(k_lo);
    last = std::min(n - 1, static_cast<std::size_t>(k_hi));
    return first <= last;
  }
  // values[k - first] += factor g(c_k - x)
  void add(double x, double factor, std::size_t first, std::size_t last, double *values) const
  {
    const double d0 = centre(first) - x;
    double term = factor * gaussian(d0, w);
    const double step = std::exp(-d0 * h / (w * w));
    double power = 1.0;
    for (std::size_t j = 0; j <= last - first && j < q.size(); ++j) {
      values[j] += term * power * q[j];
      power *= step;
    }
  }
};

// The banded weights from the fine cells (centres x_j = x0 + j hf) to the cells (centres c_k):
// g(c_k - x_j) plus the images of x_j at the walls lo (and hi), each cut at `cutoff` widths.
void banded_weights(double lo, double hi, std::size_t n, double x0, double hf, std::size_t nf,
                    double w, double cutoff, bool image_lo, bool image_hi, bool mass_factor,
                    std::vector<std::size_t> &first, std::vector<std::size_t> &taps,
                    std::vector<double> &weights, std::size_t &stride)
{
  const double h = (hi - lo) / static_cast<double>(n);
  const double reach = cutoff * w;
  first.assign(n, 0);
  taps.assign(n, 0);
  std::vector<std::vector<double>> rows(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double c = lo + (static_cast<double>(k) + 0.5) * h;
    std::vector<double> row(nf, 0.0);
    for (std::size_t j = 0; j < nf; ++j) {
      const double x = x0 + static_cast<double>(j) * hf;
      double v = 0.0;
      if (std::abs(c - x) <= reach) v += gaussian(c - x, w);
      if (image_lo) {
        const double xi = 2.0 * lo - x;
        // at an axis (lo = 0) the image is x -> -x with factor -1 (rho r is odd in r)
        const double f = !mass_factor ? 1.0 : (lo == 0.0 ? -1.0 : xi / x);
        if (std::abs(c - xi) <= reach) v += f * gaussian(c - xi, w);
      }
      if (image_hi) {
        const double xi = 2.0 * hi - x;
        const double f = mass_factor ? xi / x : 1.0;
        if (std::abs(c - xi) <= reach) v += f * gaussian(c - xi, w);
      }
      row[j] = v;
    }
    std::size_t a = 0, b = nf;
    while (a < nf && row[a] == 0.0) ++a;
    while (b > a && row[b - 1] == 0.0) --b;
    first[k] = a;
    taps[k] = b - a;
    rows[k] = std::vector<double>(row.begin() + static_cast<std::ptrdiff_t>(a),
                                  row.begin() + static_cast<std::ptrdiff_t>(b));
  }
  stride = 0;
  for (const auto t : taps) stride = std::max(stride, t);
  weights.assign(n * std::max<std::size_t>(stride, 1), 0.0);
  for (std::size_t k = 0; k < n; ++k)
    std::copy(rows[k].begin(), rows[k].end(),
              weights.begin() + static_cast<std::ptrdiff_t>(k * stride));
}

} // namespace

struct AxisymmetricKernel::DirectAxes {
  DirectAxis r, z;
};

AxisymmetricKernel::AxisymmetricKernel(AxisymmetricKernel &&) noexcept = default;
AxisymmetricKernel &AxisymmetricKernel::operator=(AxisymmetricKernel &&) noexcept = default;
AxisymmetricKernel::~AxisymmetricKernel() = default;

AxisymmetricKernel::AxisymmetricKernel(const CoarseGrainOptions &options, std::size_t n_fields)
    : o_(options), n_fields_(n_fields)
{
  out_.assign(o_.n_r * o_.n_z * n_fields_, 0.0);
  if (!(o_.width_m > 0.0)) {
    mode_ = Mode::binned;
    return;
  }
  if (!(o_.fine_cell_m > 0.0)) {
    mode_ = Mode::direct;
    direct_ = std::make_unique<DirectAxes>(
        DirectAxes{DirectAxis(o_.r_min_m, o_.r_max_m, o_.n_r, o_.width_m, o_.cutoff),
                   DirectAxis(o_.z_min_m, o_.z_max_m, o_.n_z, o_.width_m, o_.cutoff)});
    return;
  }
  mode_ = Mode::grid;
  const double w = o_.width_m, reach = o_.cutoff * w;
  auto fine_axis = [&](double lo, double hi, double &x0, double &hf) {
    const auto inner = static_cast<std::size_t>(std::ceil((hi - lo) / o_.fine_cell_m));
    hf = (hi - lo) / static_cast<double>(inner);
    // ghost cells: samples outside the domain but within reach of it still count
    const auto ghosts = static_cast<std::size_t>(std::ceil(reach / hf)) + 1;
    x0 = lo + (0.5 - static_cast<double>(ghosts)) * hf;
    return inner + 2 * ghosts;
  };
  nfr_ = fine_axis(o_.r_min_m, o_.r_max_m, fr0_, fhr_);
  nfz_ = fine_axis(o_.z_min_m, o_.z_max_m, fz0_, fhz_);
  // linear weights add the variance h^2/6 of a triangle of half-width h
  const double wr = std::sqrt(w * w - fhr_ * fhr_ / 6.0);
  const double wz = std::sqrt(w * w - fhz_ * fhz_ / 6.0);
  banded_weights(o_.r_min_m, o_.r_max_m, o_.n_r, fr0_, fhr_, nfr_, wr, o_.cutoff, o_.images,
                 o_.images, true, r_first_, r_taps_, r_weights_, r_stride_);
  banded_weights(o_.z_min_m, o_.z_max_m, o_.n_z, fz0_, fhz_, nfz_, wz, o_.cutoff, o_.images, false,
                 false, z_first_, z_taps_, z_weights_, z_stride_);
  fine_.assign(nfr_ * nfz_ * n_fields_, 0.0);
}

bool AxisymmetricKernel::add(double r_m, double z_m, const double *q)
{
  switch (mode_) {
  case Mode::binned:
    return add_binned(r_m, z_m, q);
  case Mode::direct:
    return add_direct(r_m, z_m, q);
  case Mode::grid:
    return add_fine(r_m, z_m, q);
  }
  return false;
}

bool AxisymmetricKernel::add_binned(double r, double z, const double *q)
{
  const double kr = (r - o_.r_min_m) / o_.cell_r_m(), kz = (z - o_.z_min_m) / o_.cell_z_m();
  if (!(kr >= 0.0) || !(kz >= 0.0) || kr >= static_cast<double>(o_.n_r) ||
      kz >= static_cast<double>(o_.n_z))
    return false;
  const std::size_t c = static_cast<std::size_t>(kr) + o_.n_r * static_cast<std::size_t>(kz);
  for (std::size_t f = 0; f < n_fields_; ++f) out_[c * n_fields_ + f] += q[f];
  return true;
}

bool AxisymmetricKernel::add_direct(double r, double z, const double *q)
{
  const DirectAxis &ra = direct_->r, &za = direct_->z;
  std::size_t r0, r1, z0, z1;
  if (!ra.range(r, r0, r1) || !za.range(z, z0, z1)) return false;
  const double reach = o_.cutoff * o_.width_m;
  wr_.assign(r1 - r0 + 1, 0.0);
  wz_.assign(z1 - z0 + 1, 0.0);
  ra.add(r, 1.0, r0, r1, wr_.data());
  // images: mirrored at the walls within reach, with mass factor r*/r (coarse_graining.hpp)
  if (o_.images) {
    if (r - o_.r_min_m < reach) {
      const double xi = 2.0 * o_.r_min_m - r;
      ra.add(xi, xi / r, r0, r1, wr_.data());
    }
    if (o_.r_max_m - r < reach) {
      const double xi = 2.0 * o_.r_max_m - r;
      ra.add(xi, xi / r, r0, r1, wr_.data());
    }
  }
  za.add(z, 1.0, z0, z1, wz_.data());
  if (o_.images && z - o_.z_min_m < reach) za.add(2.0 * o_.z_min_m - z, 1.0, z0, z1, wz_.data());
  const std::size_t F = n_fields_;
  for (std::size_t iz = z0; iz <= z1; ++iz) {
    const double gz = wz_[iz - z0];
    for (std::size_t ir = r0; ir <= r1; ++ir) {
      const double v = gz * wr_[ir - r0];
      double *cell = &out_[(ir + o_.n_r * iz) * F];
      for (std::size_t f = 0; f < F; ++f) cell[f] += v * q[f];
    }
  }
  return true;
}

bool AxisymmetricKernel::add_fine(double r, double z, const double *q)
{
  const double kr = (r - fr0_) / fhr_, kz = (z - fz0_) / fhz_;
  if (!(kr >= 0.0) || !(kz >= 0.0) || kr >= static_cast<double>(nfr_ - 1) ||
      kz >= static_cast<double>(nfz_ - 1))
    return false;
  const auto jr = static_cast<std::size_t>(kr), jz = static_cast<std::size_t>(kz);
  const double tr = kr - static_cast<double>(jr), tz = kz - static_cast<double>(jz);
  const double w00 = (1 - tr) * (1 - tz), w10 = tr * (1 - tz), w01 = (1 - tr) * tz, w11 = tr * tz;
  const std::size_t F = n_fields_;
  double *c00 = &fine_[(jr + nfr_ * jz) * F];
  double *c01 = c00 + nfr_ * F;
  for (std::size_t f = 0; f < F; ++f) {
    c00[f] += w00 * q[f];
    c00[F + f] += w10 * q[f];
    c01[f] += w01 * q[f];
    c01[F + f] += w11 * q[f];
  }
  return true;
}

std::vector<std::vector<double>> AxisymmetricKernel::take()
{
  const std::size_t F = n_fields_, nr = o_.n_r, nz = o_.n_z;
  if (mode_ == Mode::grid) {
    // along r onto the cells, for every fine row; then along z
    auto &rows = rows_;
    rows.assign(nfz_ * nr * F, 0.0);
    for (std::size_t jz = 0; jz < nfz_; ++jz) {
      const double *fine_row = &fine_[jz * nfr_ * F];
      for (std::size_t k = 0; k < nr; ++k) {
        double *dst = &rows[(jz * nr + k) * F];
        const double *wt = &r_weights_[k * r_stride_];
        const double *src = fine_row + r_first_[k] * F;
        for (std::size_t t = 0; t < r_taps_[k]; ++t, src += F)
          for (std::size_t f = 0; f < F; ++f) dst[f] += wt[t] * src[f];
      }
    }
    std::fill(out_.begin(), out_.end(), 0.0);
    for (std::size_t k = 0; k < nz; ++k) {
      const double *wt = &z_weights_[k * z_stride_];
      double *dst = &out_[k * nr * F];
      for (std::size_t t = 0; t < z_taps_[k]; ++t) {
        const double *src = &rows[(z_first_[k] + t) * nr * F];
        for (std::size_t i = 0; i < nr * F; ++i) dst[i] += wt[t] * src[i];
      }
    }
    std::fill(fine_.begin(), fine_.end(), 0.0);
  }
  std::vector<std::vector<double>> fields(F, std::vector<double>(nr * nz, 0.0));
  for (std::size_t ir = 0; ir < nr; ++ir) {
    const double hr = o_.cell_r_m();
    const double r1 = o_.r_min_m + static_cast<double>(ir) * hr, r2 = r1 + hr;
    // the torus through the cell centre (kernel), or the bin's volume (plain bins)
    // (a sector holds 1 / sectors of either)
    const double share = 1.0 / static_cast<double>(o_.sectors);
    const double scale = mode_ == Mode::binned
                             ? 1.0 / (share * kPi * (r2 * r2 - r1 * r1) * o_.cell_z_m())
                             : 1.0 / (share * 2.0 * kPi * 0.5 * (r1 + r2));
    for (std::size_t iz = 0; iz < nz; ++iz) {
      const std::size_t c = ir + nr * iz;
      for (std::size_t f = 0; f < F; ++f) fields[f][c] = out_[c * F + f] * scale;
    }
  }
  std::fill(out_.begin(), out_.end(), 0.0);
  return fields;
}

} // namespace splitbottom::detail
