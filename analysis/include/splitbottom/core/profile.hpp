#pragma once

// An axisymmetric, time-averaged angular-velocity field omega(r, z) sampled on a grid.

#include "splitbottom/core/samples.hpp"

#include <vector>

namespace splitbottom {

struct ProfileSample {
  double r_m = 0.0;   // radius [m]
  double z_m = 0.0;   // height above the bottom [m]
  double omega = 0.0; // angular velocity / rotation rate [-]
  double sigma = 0.0; // standard error of omega [-]
};

using Profile = std::vector<ProfileSample>;

// All samples at one height, sorted by radius.
struct ProfileRow {
  double z_m = 0.0;
  std::vector<RadialSample> samples;
};

// Groups samples into rows of equal height, ascending in z. Heights closer than a millionth of
// the profile's z extent count as equal, so round-off in a writer does not split a row.
std::vector<ProfileRow> rows_by_height(const Profile &profile);

} // namespace splitbottom
