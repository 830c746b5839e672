#pragma once

// The base of the flow: the top of the glued bottom layer. The mobile grains rest on the glued
// grains that cover the smooth floor, so heights in the laws of Unger and Ries are measured from
// there, not from the floor one grain layer below (band_analysis.hpp).

#include "splitbottom/io/dump_io.hpp"
#include "splitbottom/io/run_snapshots.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>

namespace splitbottom {

struct BaseHeight {
  double height_m = 0.0;    // z0: the mean of z + radius over the glued bottom grains [m]
  double spread_m = 0.0;    // their standard deviation [m]
  std::size_t grains = 0;   // how many there are
  double touch_gap_m = 0.0; // the criterion used: a glued grain with z - radius below this
  std::int64_t step = 0;    // the snapshot measured
};

// Glued grains are those of type != 1 (the deck's types 2 and 3); those of them whose lowest
// point lies within touch_gap_m of the floor (z = 0) form the bottom layer. Throws
// std::invalid_argument for touch_gap_m <= 0 and std::runtime_error naming the frame's source
// when no grain qualifies (a frame without a glued bottom).
BaseHeight measure_base_height(const ParticleFrame &frame, double touch_gap_m);

// The base of a run: from its first particle snapshot, with half the smallest grain radius as the
// touch gap (the glued grains do not move off the floor: static ones are frozen, rotating ones
// turn rigidly). nullopt when the run has no particle snapshot.
std::optional<BaseHeight> measure_run_base_height(const RunSnapshots &snapshots);

} // namespace splitbottom
