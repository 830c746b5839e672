#pragma once

// The filling height H of a granular layer from its density profile rho(z): the height where the
// density falls to half its bulk value.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace splitbottom {

// The density of one horizontal layer (averaged over radius, see axisymmetric_fields.hpp).
struct DensityRow {
  double z_m = 0.0;               // layer centre height [m]
  double density_kg_per_m3 = 0.0; // >= 0
};

enum class HeightStatus {
  ok,
  no_material,  // the density is zero everywhere
  too_few_rows, // the material occupies fewer rows than FillingHeightOptions::min_rows
  no_surface,   // the density does not fall to half the bulk value below the top row
};

// Stable lower-case name ("ok", "no_surface", ...) used in tables and JSON.
std::string_view to_string(HeightStatus status);

struct FillingHeightOptions {
  // A row is occupied when its density exceeds this fraction of the densest row's, so a few
  // grains bouncing above the surface do not stretch the occupied height.
  double occupied_fraction = 0.01;
  std::size_t min_rows = 3;
};

struct FillingHeight {
  HeightStatus status = HeightStatus::no_material;
  std::string reason;                  // why H was not found; empty when ok
  double H_m = 0.0;                    // filling height [m]; 0 unless ok
  double bulk_density_kg_per_m3 = 0.0; // the bulk value H refers to; 0 unless ok
  std::size_t bulk_rows = 0;           // rows the bulk value is the median of

  bool ok() const { return status == HeightStatus::ok; }
};

// `profile` ascending in z. Bulk density: the median over the occupied rows in the lower half of
// the occupied height (lowest to highest occupied row centre). H: going down from the top, the
// first row whose density is at least half the bulk value, linearly interpolated with the row
// above it. Scanning from the top makes a thin layer at the bottom (grains glued there are not in
// the profile) and grains above the surface harmless.
// Throws std::invalid_argument for z not strictly ascending, non-finite values, negative
// densities or options out of range; the data's own problems come back as a status and reason.
FillingHeight find_filling_height(const std::vector<DensityRow> &profile,
                                  const FillingHeightOptions &options = {});

} // namespace splitbottom
