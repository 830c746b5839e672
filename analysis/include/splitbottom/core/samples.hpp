#pragma once

// The data points the fits consume. Kept as plain aggregates so callers can build them from any
// source (coarse-grained fields, CSV files, synthetic generators).

namespace splitbottom {

// One radial bin of an angular-velocity profile at a fixed height.
struct RadialSample {
  double r_m = 0.0;   // bin centre radius [m]
  double omega = 0.0; // angular velocity divided by the imposed rotation rate [-]
  double sigma = 0.0; // standard error of omega [-], > 0
};

// One height of a band property: the centre Rc(z) or the width W(z).
struct HeightSample {
  double z_m = 0.0;     // height above the bottom [m]
  double value_m = 0.0; // Rc or W [m]
  double sigma_m = 0.0; // its standard error [m], > 0
};

} // namespace splitbottom
