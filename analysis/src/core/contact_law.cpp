#include "splitbottom/core/contact_law.hpp"

#include "gran_sub_mod_normal_luding_kernel.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splitbottom {

void validate(const LudingParameters &law)
{
  const bool finite = std::isfinite(law.k1_N_per_m) && std::isfinite(law.kp_N_per_m) &&
                      std::isfinite(law.kc_N_per_m) && std::isfinite(law.phi_f);
  if (!finite || law.k1_N_per_m <= 0.0 || law.kp_N_per_m <= law.k1_N_per_m)
    throw std::invalid_argument(fmt::format("contact law: need 0 < k1 < kp, got k1 = {} N/m, "
                                            "kp = {} N/m",
                                            law.k1_N_per_m, law.kp_N_per_m));
  if (law.kc_N_per_m < 0.0)
    throw std::invalid_argument(
        fmt::format("contact law: kc = {} N/m must be >= 0", law.kc_N_per_m));
  if (!(law.phi_f > 0.0))
    throw std::invalid_argument(fmt::format("contact law: phi_f = {} must be > 0", law.phi_f));
}

double reduced_radius_m(double a1_m, double a2_m)
{
  return 2.0 * a1_m * a2_m / (a1_m + a2_m);
}

namespace {

// The law's closed forms live in the plugin's stateless kernel header, shared with LAMMPS.
LAMMPS_NS::Granular_NS::LudingLaw kernel(const LudingParameters &law)
{
  LAMMPS_NS::Granular_NS::LudingLaw k{};
  k.k1 = law.k1_N_per_m;
  k.kp = law.kp_N_per_m;
  k.kc = law.kc_N_per_m;
  k.phi_f = law.phi_f;
  return k;
}

} // namespace

double plastic_limit_overlap_m(const LudingParameters &law, double a12_m)
{
  return kernel(law).plastic_limit(a12_m);
}

double unloading_stiffness_N_per_m(const LudingParameters &law, double max_overlap_m, double a12_m)
{
  return kernel(law).k2(std::max(max_overlap_m, 0.0), plastic_limit_overlap_m(law, a12_m));
}

double pulloff_force_N(const LudingParameters &law, double max_overlap_m, double a12_m)
{
  return kernel(law).pulloff_force(std::max(max_overlap_m, 0.0), a12_m);
}

} // namespace splitbottom
