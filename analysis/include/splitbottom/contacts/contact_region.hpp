#pragma once

// Coarse-graining regions of the cell for contact statistics: a height layer (a pressure level)
// of the annulus Ri <= r <= Ro, optionally only inside or outside the shear band. The band is
// the fitted one: centre Rc(z) from Unger's law and width W(z) from Ries' law (band_analysis.hpp);
// a point is inside when |r - Rc(z)| < W(z). Contacts are placed by their contact point, grains
// by their centre.

#include "splitbottom/band/band_analysis.hpp"
#include "splitbottom/io/contact_sample.hpp"

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace splitbottom {

// The fitted band: Rc(z) = unger_band_centre(z; beta, H, Rs), W(z) = ries_width(z; Wtop, gamma,
// H), and the sign of the erf step A2 (omega rises outwards for A2 > 0, as when the outer part
// rotates).
struct BandGeometry {
  double H_m = 0.0; // filling height above the floor
  double Rs_m = 0.0;
  double base_height_m = 0.0; // z0: the laws are evaluated at z - z0 with the depth H - z0
  double beta = 0.0;
  double Wtop_m = 0.0;
  double gamma = 0.0;
  double step_sign = 1.0; // sign of A2: +1 or -1

  // nullopt outside z0 <= z <= H.
  std::optional<double> centre_m(double z_m) const;
  std::optional<double> width_m(double z_m) const;
};

// From an analysis whose Unger and Ries fits succeeded (std::invalid_argument otherwise). The
// step sign is that of the median A2 of the rows that fitted (+1 when none did).
BandGeometry band_geometry(const BandAnalysis &analysis);
// From the JSON `sbtool fit --json` writes (H_m, Rs_m, unger.parameters.beta, ries.parameters.Wtop
// and gamma, rows[].parameters.A2). Throws std::runtime_error naming the file when it cannot be
// read or parsed, lacks an entry, or its Unger or Ries fit failed (with the fit's reason).
BandGeometry read_band_geometry_json(const std::filesystem::path &path);
BandGeometry parse_band_geometry_json(std::istream &in, const std::string &source_name);

enum class BandSide { all, inside, outside };
const char *to_string(BandSide side);

struct ContactRegion {
  double z_min_m = 0.0; // z_min <= z < z_max
  double z_max_m = 0.0;
  double r_min_m = 0.0; // the annulus of the cell, Ri
  double r_max_m = 0.0; // Ro
  BandSide side = BandSide::all;
  std::optional<BandGeometry> band; // required unless side == all
  int sectors = 1;                  // the cell's share of the ring, 1 / sectors (CellGeometry)

  // Throws std::invalid_argument for an empty z or r range, or a side without a band.
  void validate() const;
  bool contains(double r_m, double z_m) const;
  // The region's volume [m^3]: the integral of the radial cross-section over z (midpoint rule on
  // `slices` slices; exact for side == all).
  double volume_m3(std::size_t slices = 400) const;
  std::string description() const; // e.g. "z in [0.002, 0.004) m, inside the band"
};

// The contacts and grains of `set` inside the region (frames and sources carried over).
ContactSet select(const ContactSet &set, const ContactRegion &region);

} // namespace splitbottom
