#pragma once

// Mobile grains pressed into the smooth floor (z = 0) in one particle snapshot: a diagnostic of
// the glued bottom's split, where glued grains moved as prescribed can sweep over a grain that
// lies on the floor and press it in (inputs/split-bottom/in.shear, `fix floor_stop`), or, on a
// stiff floor, squeeze it out at speed. With it, the split as the packing's glued grains make it
// (inputs/split-bottom/glue.lmp, split_gap).

#include "splitbottom/io/dump_io.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>

namespace splitbottom {

struct FloorSqueeze {
  std::int64_t timestep = 0;
  std::size_t mobile = 0; // grains of the mobile type in the frame
  std::size_t sunk = 0;   // of them, those whose floor overlap exceeds the threshold
  double deepest_overlap_over_radius = 0.0; // (radius - z) / radius, the largest; 0 if none touch
  // where the sunk grains lie: their cylindrical radius minus the split radius [m]
  std::optional<double> r_min_minus_split_m, r_max_minus_split_m;
  // the fastest mobile grain: its speed, where it lies (r - Rs, z) [m/s, m]; none without grains
  double fastest_m_per_s = 0.0;
  std::optional<double> fastest_r_minus_split_m, fastest_z_m;
  // free floor at the split: the innermost rotating glued grain's inner edge minus the outermost
  // resting one's outer edge, over the glued grains of the bottom layer (z < 2 radius) [m];
  // negative where the two parts overlap; none without glued bottom grains of either kind
  std::optional<double> split_gap_m;
};

// `threshold_over_radius`: a grain counts as sunk when (radius - z) / radius exceeds it. Throws
// std::invalid_argument for a threshold outside [0, 1) or a split radius <= 0.
FloorSqueeze floor_squeeze(const ParticleFrame &frame, double split_radius_m,
                           double threshold_over_radius = 0.1, std::int64_t mobile_type = 1,
                           std::int64_t static_type = 2, std::int64_t rotating_type = 3);

} // namespace splitbottom
