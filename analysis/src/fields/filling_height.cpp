#include "splitbottom/fields/filling_height.hpp"

#include "splitbottom/core/median.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splitbottom {
namespace {

FillingHeight failure(HeightStatus status, std::string reason)
{
  FillingHeight h;
  h.status = status;
  h.reason = std::move(reason);
  return h;
}

} // namespace

std::string_view to_string(HeightStatus status)
{
  switch (status) {
  case HeightStatus::ok:
    return "ok";
  case HeightStatus::no_material:
    return "no_material";
  case HeightStatus::too_few_rows:
    return "too_few_rows";
  case HeightStatus::no_surface:
    return "no_surface";
  }
  return "unknown";
}

FillingHeight find_filling_height(const std::vector<DensityRow> &profile,
                                  const FillingHeightOptions &options)
{
  if (!(options.occupied_fraction >= 0.0 && options.occupied_fraction < 0.5))
    throw std::invalid_argument("find_filling_height: occupied_fraction must be in [0, 0.5)");
  if (options.min_rows < 2)
    throw std::invalid_argument("find_filling_height: min_rows must be >= 2");
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const auto &row = profile[i];
    if (!std::isfinite(row.z_m) || !std::isfinite(row.density_kg_per_m3) ||
        row.density_kg_per_m3 < 0.0)
      throw std::invalid_argument(
          fmt::format("find_filling_height: row {} (z = {} m, density = {} kg/m^3) is not a "
                      "finite height with a density >= 0",
                      i, row.z_m, row.density_kg_per_m3));
    if (i > 0 && !(row.z_m > profile[i - 1].z_m))
      throw std::invalid_argument("find_filling_height: rows must be strictly ascending in z");
  }

  double densest = 0.0;
  for (const auto &row : profile) densest = std::max(densest, row.density_kg_per_m3);
  if (densest <= 0.0)
    return failure(HeightStatus::no_material,
                   fmt::format("the density is zero in all {} rows", profile.size()));

  const double threshold = options.occupied_fraction * densest;
  std::vector<std::size_t> occupied;
  for (std::size_t i = 0; i < profile.size(); ++i)
    if (profile[i].density_kg_per_m3 > threshold) occupied.push_back(i);
  if (occupied.size() < options.min_rows)
    return failure(HeightStatus::too_few_rows,
                   fmt::format("the material occupies {} rows, fewer than the {} needed for a "
                               "bulk density and a surface",
                               occupied.size(), options.min_rows));

  const double z_mid = 0.5 * (profile[occupied.front()].z_m + profile[occupied.back()].z_m);
  std::vector<double> lower;
  for (auto i : occupied)
    if (profile[i].z_m <= z_mid) lower.push_back(profile[i].density_kg_per_m3);
  const double bulk = median(lower);
  const double half = 0.5 * bulk;

  // From the top down: the highest row still at half the bulk density or more. It exists, since
  // at least half of the lower rows are at the median or above.
  std::size_t top = profile.size() - 1;
  while (profile[top].density_kg_per_m3 < half) --top;
  if (top == profile.size() - 1)
    return failure(HeightStatus::no_surface,
                   fmt::format("the density in the top row (z = {} m) is {} kg/m^3, still at "
                               "least half the bulk {} kg/m^3: the material fills the binned "
                               "height",
                               profile[top].z_m, profile[top].density_kg_per_m3, bulk));

  const auto &below = profile[top];
  const auto &above = profile[top + 1];
  const double fraction =
      (below.density_kg_per_m3 - half) / (below.density_kg_per_m3 - above.density_kg_per_m3);
  FillingHeight h;
  h.status = HeightStatus::ok;
  h.H_m = below.z_m + fraction * (above.z_m - below.z_m);
  h.bulk_density_kg_per_m3 = bulk;
  h.bulk_rows = lower.size();
  return h;
}

} // namespace splitbottom
