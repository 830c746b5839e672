#include "splitbottom/contacts/floor_squeeze.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splitbottom {

FloorSqueeze floor_squeeze(const ParticleFrame &frame, double split_radius_m,
                           double threshold_over_radius, std::int64_t mobile_type,
                           std::int64_t static_type, std::int64_t rotating_type)
{
  if (!(threshold_over_radius >= 0.0 && threshold_over_radius < 1.0))
    throw std::invalid_argument(fmt::format(
        "threshold = {} must be in [0, 1) (overlap over radius)", threshold_over_radius));
  if (!(split_radius_m > 0.0))
    throw std::invalid_argument(fmt::format("split radius = {} m must be > 0", split_radius_m));
  FloorSqueeze s;
  s.timestep = frame.timestep;
  std::optional<double> static_outer_m, rotating_inner_m;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const double r = std::hypot(frame.x_m[i], frame.y_m[i]);
    const double a = frame.radius_m[i];
    if (frame.type[i] != mobile_type) {
      if (!(frame.z_m[i] < 2.0 * a)) continue; // glued to a cylinder, not to the bottom
      if (frame.type[i] == static_type)
        static_outer_m = std::max(static_outer_m.value_or(r + a), r + a);
      else if (frame.type[i] == rotating_type)
        rotating_inner_m = std::min(rotating_inner_m.value_or(r - a), r - a);
      continue;
    }
    ++s.mobile;
    const double speed = std::sqrt(frame.vx_m_per_s[i] * frame.vx_m_per_s[i] +
                                   frame.vy_m_per_s[i] * frame.vy_m_per_s[i] +
                                   frame.vz_m_per_s[i] * frame.vz_m_per_s[i]);
    if (speed > s.fastest_m_per_s || !s.fastest_z_m) {
      s.fastest_m_per_s = speed;
      s.fastest_r_minus_split_m = r - split_radius_m;
      s.fastest_z_m = frame.z_m[i];
    }
    const double depth = (frame.radius_m[i] - frame.z_m[i]) / frame.radius_m[i];
    s.deepest_overlap_over_radius = std::max(s.deepest_overlap_over_radius, depth);
    if (!(depth > threshold_over_radius)) continue;
    ++s.sunk;
    const double d = r - split_radius_m;
    s.r_min_minus_split_m = std::min(s.r_min_minus_split_m.value_or(d), d);
    s.r_max_minus_split_m = std::max(s.r_max_minus_split_m.value_or(d), d);
  }
  if (static_outer_m && rotating_inner_m) s.split_gap_m = *rotating_inner_m - *static_outer_m;
  return s;
}

} // namespace splitbottom
