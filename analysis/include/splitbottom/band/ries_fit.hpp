#pragma once

// Ries' law for the band width: W(z) = Wtop [1 - (1 - z/H)^2]^gamma.

#include "splitbottom/core/fit_result.hpp"
#include "splitbottom/core/samples.hpp"

#include <vector>

namespace splitbottom {

// W(z) [m] for 0 <= z <= H.
double ries_width(double z_m, double Wtop_m, double gamma, double H_m);

struct RiesFitOptions {
  SigmaScale sigma_scale = SigmaScale::relative;
  int max_iterations = 100;
};

// Fits "Wtop" [m] and "gamma" with H fixed. Needs >= 3 points with 0 < z <= H.
FitResult fit_ries(const std::vector<HeightSample> &width_vs_height, double H_m,
                   const RiesFitOptions &options = {});

} // namespace splitbottom
