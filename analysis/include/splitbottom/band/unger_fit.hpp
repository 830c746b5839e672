#pragma once

// Unger's law for the band centre in a split-bottom cell of filling height H and split radius Rs:
//   z = H - Rc {1 - (Rs/Rc) [1 - (H/Rs)^beta]}^(1/beta).
// Rc runs from Rs at the bottom (z = 0) to Rs [1 - (H/Rs)^beta] at the surface (z = H).

#include "splitbottom/core/fit_result.hpp"
#include "splitbottom/core/samples.hpp"

#include <optional>
#include <vector>

namespace splitbottom {

// z(Rc) as the law is written [m]; nullopt outside Rs [1 - (H/Rs)^beta] <= Rc, or for
// invalid arguments (beta <= 0, H <= 0, Rs <= H).
std::optional<double> unger_height(double Rc_m, double beta, double H_m, double Rs_m);

// The inverse, Rc(z) [m], by bracketed root finding (z(Rc) is monotonic); nullopt for z outside
// [0, H] or invalid arguments.
std::optional<double> unger_band_centre(double z_m, double beta, double H_m, double Rs_m);

struct UngerFitOptions {
  SigmaScale sigma_scale = SigmaScale::relative;
  int max_iterations = 100;
};

// Fits beta (parameter name "beta") with H and Rs fixed, comparing the model Rc(z_i; beta) with the
// measured Rc_i: the residual is in Rc, the quantity that carries the error bars. Needs >= 2
// points with 0 <= z <= H.
FitResult fit_unger(const std::vector<HeightSample> &centre_vs_height, double H_m, double Rs_m,
                    const UngerFitOptions &options = {});

} // namespace splitbottom
