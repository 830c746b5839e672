#pragma once

// The split-bottom cell: the paper's radii and filling height, and the cell scaled from them.

namespace splitbottom {

// The paper's cell at scale 1 (parameters.lmp: Ri, Rs, Ro and H0).
inline constexpr double kPaperInnerRadius_m = 0.0147;
inline constexpr double kPaperSplitRadius_m = 0.085;
inline constexpr double kPaperOuterRadius_m = 0.11;
inline constexpr double kPaperFillingHeight_m = 0.0365;

struct CellGeometry {
  double inner_radius_m = 0.0;           // Ri, the inner cylinder
  double split_radius_m = 0.0;           // Rs, where the bottom splits
  double outer_radius_m = 0.0;           // Ro, the outer cylinder
  double nominal_filling_height_m = 0.0; // H the deck fills to (the measured H comes from the
                                         // density profile, see filling_height.hpp)
  // the cell is the sector 2 pi / sectors of the ring (the decks' fix sector/periodic); 1: the
  // whole ring. Counts scale with it, fields do not: volumes of whole annuli are divided by it.
  int sectors = 1;

  double azimuth_rad() const { return 6.283185307179586 / static_cast<double>(sectors); }
};

bool operator==(const CellGeometry &a, const CellGeometry &b);
inline bool operator!=(const CellGeometry &a, const CellGeometry &b)
{
  return !(a == b);
}

// The paper's cell times `scale` (> 0); H0_m is the deck's H0 (its filling height at scale 1).
// Throws std::invalid_argument for scale or H0_m <= 0.
CellGeometry scaled_cell(double scale, double H0_m = kPaperFillingHeight_m);

} // namespace splitbottom
