#include "splitbottom/fields/base_height.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splitbottom {

BaseHeight measure_base_height(const ParticleFrame &frame, double touch_gap_m)
{
  if (!(touch_gap_m > 0.0) || !std::isfinite(touch_gap_m))
    throw std::invalid_argument(
        fmt::format("base height: touch gap = {} m must be > 0", touch_gap_m));
  BaseHeight b;
  b.touch_gap_m = touch_gap_m;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (frame.type[i] == 1 || frame.z_m[i] - frame.radius_m[i] >= touch_gap_m) continue;
    const double top = frame.z_m[i] + frame.radius_m[i];
    sum += top;
    sum2 += top * top;
    ++b.grains;
  }
  if (b.grains == 0)
    throw std::runtime_error(fmt::format("{} (step {}): no glued grain (type != 1) within {} m "
                                         "of the floor: no glued bottom layer to measure",
                                         frame.source, frame.timestep, touch_gap_m));
  const double n = static_cast<double>(b.grains);
  b.height_m = sum / n;
  b.spread_m = std::sqrt(std::max(0.0, sum2 / n - b.height_m * b.height_m));
  b.step = frame.timestep;
  return b;
}

std::optional<BaseHeight> measure_run_base_height(const RunSnapshots &snapshots)
{
  const auto steps = snapshots.particle_steps();
  if (steps.empty()) return std::nullopt;
  const auto frame = snapshots.particles(steps.front());
  if (frame.size() == 0) return std::nullopt;
  const double amin = *std::min_element(frame.radius_m.begin(), frame.radius_m.end());
  return measure_base_height(frame, 0.5 * amin);
}

} // namespace splitbottom
