#pragma once

// Human- and machine-readable forms of a BandAnalysis.

#include "splitbottom/band/band_analysis.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>

namespace splitbottom {

// JSON object: geometry, z/H range, per-row erf fits, "unger" and "ries" fits. Failed fits appear
// with their status and reason and without parameters.
std::string band_analysis_json(const BandAnalysis &analysis);

// One line per row: z, z/H, status, the four parameters with errors (empty when failed), chi2,
// dof, reason.
void write_band_rows_csv(std::ostream &out, const BandAnalysis &analysis);

// The geometry and z/H range a fit JSON (band_analysis_json) was made with: H_m, Rs_m,
// base_height_m and z_over_H_range, so that a later step (a plot) fits the same rows the same way.
// The fit options (erf, Unger, Ries) keep their defaults. Throws std::runtime_error naming the
// source when it cannot be read or parsed or lacks one of those entries.
BandAnalysisOptions read_band_options_json(const std::filesystem::path &path);
BandAnalysisOptions parse_band_options_json(std::istream &in, const std::string &source_name);

// A short plain-text table for terminals.
std::string band_analysis_summary(const BandAnalysis &analysis);

} // namespace splitbottom
