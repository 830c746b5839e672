#pragma once

// The cohesion response of the shear band per height: at fixed z/H, how the erf width and centre
// of one run (the higher kc) differ from another's (the lower kc). Ries' gamma condenses where
// in depth the band widens into one number; this keeps it per height, where the paper finds the
// width saturating above z/H = 0.6 at strong cohesion.

#include "splitbottom/study/sweep_table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace splitbottom {

struct HeightResponse {
  double z_over_H = 0.0;
  std::optional<double> width_ratio;    // W(hi) / W(lo)
  std::optional<double> centre_shift_m; // Rc(hi) - Rc(lo) [m]; < 0: the band moved inward
};

// z/H = 0.1, 0.2, ..., 0.9: the paper's fitting range in steps of a tenth
std::vector<double> response_levels();

// At each level, from the two runs' fitted erf rows (linear in z/H between the rows around the
// level, each run with its own H): nullopt where either run has no rows around it.
std::vector<HeightResponse> height_response(const SweepRow &lo, const SweepRow &hi,
                                            const std::vector<double> &levels);

// Table cells: the width ratio as "1.234", the centre shift in mm as "+1.23"; "—" where absent.
std::string width_ratio_cell(const HeightResponse &r);
std::string centre_shift_cell_mm(const HeightResponse &r);

} // namespace splitbottom
