#include "splitbottom/core/profile.hpp"

#include <algorithm>
#include <cmath>

namespace splitbottom {

std::vector<ProfileRow> rows_by_height(const Profile &profile)
{
  std::vector<ProfileRow> rows;
  if (profile.empty()) return rows;

  Profile sorted = profile;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const ProfileSample &a, const ProfileSample &b) { return a.z_m < b.z_m; });
  const double extent = sorted.back().z_m - sorted.front().z_m;
  const double tol = std::max(1e-6 * extent, 1e-12);

  for (const auto &s : sorted) {
    // Compare with the row's first height so a slow drift cannot chain rows together.
    if (rows.empty() || std::abs(s.z_m - rows.back().z_m) > tol) rows.push_back({s.z_m, {}});
    rows.back().samples.push_back({s.r_m, s.omega, s.sigma});
  }
  for (auto &row : rows)
    std::sort(row.samples.begin(), row.samples.end(),
              [](const RadialSample &a, const RadialSample &b) { return a.r_m < b.r_m; });
  return rows;
}

} // namespace splitbottom
