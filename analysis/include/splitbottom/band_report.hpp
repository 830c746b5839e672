#pragma once

// Human- and machine-readable forms of a BandAnalysis.

#include "splitbottom/band_analysis.hpp"

#include <iosfwd>
#include <string>

namespace splitbottom {

// JSON object: geometry, z/H range, per-row erf fits, "unger" and "ries" fits. Failed fits appear
// with their status and reason and without parameters.
std::string band_analysis_json(const BandAnalysis &analysis);

// One line per row: z, z/H, status, the four parameters with errors (empty when failed), chi2,
// dof, reason.
void write_band_rows_csv(std::ostream &out, const BandAnalysis &analysis);

// A short plain-text table for terminals.
std::string band_analysis_summary(const BandAnalysis &analysis);

} // namespace splitbottom
