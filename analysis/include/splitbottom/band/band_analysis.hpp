#pragma once

// The shear band of one run: erf fits per height row, then Unger's law on Rc(z) and Ries' law on
// W(z) over the rows that fitted.

#include "splitbottom/band/block_bootstrap.hpp"
#include "splitbottom/band/erf_profile_fit.hpp"
#include "splitbottom/band/ries_fit.hpp"
#include "splitbottom/band/unger_fit.hpp"
#include "splitbottom/core/fit_result.hpp"
#include "splitbottom/core/profile.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace splitbottom {

// Heights: z is measured from the floor of the cell throughout; the laws see the flow above its
// base z0 (the top of the glued bottom layer, base_height.hpp, or 0 for the floor): z - z0 and
// the depth H - z0. "z/H" below means (z - z0) / (H - z0).
struct BandAnalysisOptions {
  double H_m = 0.0;           // filling height above the floor [m] (from the density profile)
  double Rs_m = 0.0;          // split radius [m]
  double base_height_m = 0.0; // z0 [m], 0 <= z0 < H
  // Rows with zmin_over_H <= z/H <= zmax_over_H are fitted (Table I of the paper uses 0.1-1,
  // narrowed to 0.1-0.6 at strong cohesion).
  double zmin_over_H = 0.1;
  double zmax_over_H = 1.0;
  ErfFitOptions erf;
  UngerFitOptions unger;
  RiesFitOptions ries;
  // > 0: block-bootstrap errors of the Unger and Ries fits as well (block_bootstrap.hpp)
  std::size_t bootstrap_resamples = 0;
  std::size_t bootstrap_block = 3;
};

struct BandRow {
  double z_m = 0.0;
  std::size_t n_points = 0;
  FitResult erf; // parameters A1, A2, Rc, W when ok; status and reason otherwise
};

struct BandAnalysis {
  double H_m = 0.0;
  double Rs_m = 0.0;
  double base_height_m = 0.0; // z0
  double depth_m() const { return H_m - base_height_m; }
  double z_over_H(double z_m) const { return (z_m - base_height_m) / depth_m(); }
  double zmin_over_H = 0.0; // the range actually used
  double zmax_over_H = 0.0;
  std::vector<BandRow> rows;          // every row in range, ascending z
  std::size_t rows_outside_range = 0; // rows of the profile that were not fitted
  FitResult unger;                    // "beta"
  FitResult ries;                     // "Wtop" [m], "gamma"
  // when asked for and the fit is ok: the block-bootstrap errors of its parameters
  std::optional<BootstrapResult> unger_bootstrap, ries_bootstrap;

  std::size_t rows_ok() const;
  bool ok() const { return unger.ok() && ries.ok(); }
};

// Throws std::invalid_argument for H <= 0, Rs <= H, z0 outside [0, H), or an empty/inverted z
// range; data problems
// are reported through the statuses instead.
BandAnalysis analyse_band(const Profile &profile, const BandAnalysisOptions &options);

} // namespace splitbottom
