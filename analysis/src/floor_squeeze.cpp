#include "splitbottom/floor_squeeze.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splitbottom {

FloorSqueeze floor_squeeze(const ParticleFrame &frame, double split_radius_m,
                           double threshold_over_radius, std::int64_t mobile_type)
{
  if (!(threshold_over_radius >= 0.0 && threshold_over_radius < 1.0))
    throw std::invalid_argument(fmt::format(
        "threshold = {} must be in [0, 1) (overlap over radius)", threshold_over_radius));
  if (!(split_radius_m > 0.0))
    throw std::invalid_argument(fmt::format("split radius = {} m must be > 0", split_radius_m));
  FloorSqueeze s;
  s.timestep = frame.timestep;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (frame.type[i] != mobile_type) continue;
    ++s.mobile;
    const double depth = (frame.radius_m[i] - frame.z_m[i]) / frame.radius_m[i];
    s.deepest_overlap_over_radius = std::max(s.deepest_overlap_over_radius, depth);
    if (!(depth > threshold_over_radius)) continue;
    ++s.sunk;
    const double d = std::hypot(frame.x_m[i], frame.y_m[i]) - split_radius_m;
    s.r_min_minus_split_m = std::min(s.r_min_minus_split_m.value_or(d), d);
    s.r_max_minus_split_m = std::max(s.r_max_minus_split_m.value_or(d), d);
  }
  return s;
}

} // namespace splitbottom
