#include "splitbottom/band/synthetic_profile.hpp"

#include "splitbottom/band/erf_profile_fit.hpp"
#include "splitbottom/band/ries_fit.hpp"
#include "splitbottom/band/unger_fit.hpp"

#include <fmt/format.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace splitbottom {
namespace {

struct RngDeleter {
  void operator()(gsl_rng *r) const { gsl_rng_free(r); }
};

} // namespace

Profile make_synthetic_profile(const SyntheticBand &b)
{
  if (!(b.H_m > 0.0 && b.Rs_m > b.H_m))
    throw std::invalid_argument(
        fmt::format("need 0 < H < Rs (H = {} m, Rs = {} m)", b.H_m, b.Rs_m));
  if (!(b.r_max_m > b.r_min_m && b.r_min_m >= 0.0))
    throw std::invalid_argument(
        fmt::format("need 0 <= r_min < r_max (r_min = {} m, r_max = {} m)", b.r_min_m, b.r_max_m));
  if (b.n_r < 2 || b.n_z < 1)
    throw std::invalid_argument(
        fmt::format("need n_r >= 2 and n_z >= 1 (n_r = {}, n_z = {})", b.n_r, b.n_z));
  // sigma is written into the profile, and profiles need sigma > 0.
  if (!(b.noise > 0.0 && std::isfinite(b.noise)))
    throw std::invalid_argument(fmt::format("noise = {} must be > 0", b.noise));
  if (!(b.beta > 0.0 && b.Wtop_m > 0.0 && std::isfinite(b.gamma)))
    throw std::invalid_argument(
        fmt::format("need beta > 0 and Wtop > 0 (beta = {}, Wtop = {} m)", b.beta, b.Wtop_m));

  std::unique_ptr<gsl_rng, RngDeleter> rng(gsl_rng_alloc(gsl_rng_mt19937));
  if (!rng) throw std::runtime_error("could not allocate a random number generator");
  gsl_rng_set(rng.get(), static_cast<unsigned long>(b.seed));

  Profile profile;
  profile.reserve(static_cast<std::size_t>(b.n_r) * static_cast<std::size_t>(b.n_z));
  for (int j = 0; j < b.n_z; ++j) {
    const double z = (j + 0.5) * b.H_m / b.n_z;
    const auto Rc = unger_band_centre(z, b.beta, b.H_m, b.Rs_m);
    if (!Rc) throw std::invalid_argument(fmt::format("Unger's law has no solution at z = {} m", z));
    const ErfParameters p{b.A1, b.A2, *Rc, ries_width(z, b.Wtop_m, b.gamma, b.H_m)};
    for (int i = 0; i < b.n_r; ++i) {
      const double r = b.r_min_m + i * (b.r_max_m - b.r_min_m) / (b.n_r - 1);
      const double omega = erf_profile(r, p) + gsl_ran_gaussian_ziggurat(rng.get(), b.noise);
      profile.push_back({r, z, omega, b.noise});
    }
  }
  return profile;
}

} // namespace splitbottom
