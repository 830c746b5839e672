#pragma once

// Synthetic omega(r, z) profiles with a known band, for tests and demos: Rc(z) follows Unger's law,
// W(z) follows Ries' law, and omega = A1 + A2 erf((r - Rc)/W) plus Gaussian noise.

#include "splitbottom/core/profile.hpp"

#include <cstdint>

namespace splitbottom {

// Defaults: the paper's non-cohesive case (Table I, Bo = 0) in the full-size cell.
struct SyntheticBand {
  double A1 = 0.5;
  double A2 = 0.5;
  double beta = 2.52;
  double Wtop_m = 0.0117;
  double gamma = 0.507;
  double H_m = 0.0365;
  double Rs_m = 0.085;
  double r_min_m = 0.02; // radial bin centres span [r_min, r_max]
  double r_max_m = 0.105;
  int n_r = 44;
  int n_z = 18;        // rows at bin centres z_j = (j + 1/2) H / n_z
  double noise = 0.01; // standard deviation of the added noise, also written as sigma [-]
  std::uint64_t seed = 1;
};

// Deterministic for a given seed on every platform (GSL's MT19937 and Gaussian sampler).
// Throws std::invalid_argument for inconsistent settings.
Profile make_synthetic_profile(const SyntheticBand &band);

} // namespace splitbottom
