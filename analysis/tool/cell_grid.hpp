#pragma once

// Internal to sbtool: the (r, z) cells and kernel that `coarse` and `stress` share, from the run's
// cell and its grains.

#include "command_registry.hpp"

#include "splitbottom/fields/coarse_graining.hpp"
#include "splitbottom/io/dump_io.hpp"
#include "splitbottom/io/run_info.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace sbtool {

// The (r, z) cells and kernel of `coarse` and `stress`.
struct CellGridArgs {
  double width_radii = 1.0;  // Gaussian width in mean radii; 0: plain bins
  double bin_radii = 1.0;    // cell size in mean radii (the deck's bins are one a0)
  double fine_widths = 0.25; // fine-grid cell in widths; 0: the kernel evaluated per grain
};

void add_cell_grid_options(CLI::App &cmd, CellGridArgs &args);

// The mobile grains (type 1) of a frame: their mean radius and the height of the highest centre.
// Throws std::runtime_error when the frame has none.
struct MobileGrains {
  double mean_radius_m = 0.0, top_m = 0.0;
};
MobileGrains mobile_grains(const splitbottom::ParticleFrame &frame);

// Cells of bin_radii mean radii of the mobile grains (type 1) of the last frame, from Ri to Ro
// and from the bottom to two radii above the highest grain. Throws std::runtime_error when that
// frame has no mobile grains.
splitbottom::CoarseGrainOptions cell_grid(const splitbottom::RunInfo &info,
                                          const std::vector<splitbottom::ParticleFrame> &frames,
                                          const CellGridArgs &args);

// The steps after skip_angle_rad of rotation; at least two (for the errors), or
// std::runtime_error.
std::vector<std::int64_t> steps_after(const splitbottom::RunInfo &info,
                                      const std::vector<std::int64_t> &steps, double skip_angle_rad,
                                      const std::string &run);

} // namespace sbtool
