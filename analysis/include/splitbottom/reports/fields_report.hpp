#pragma once

// Written forms of AxisymmetricFields, and the filling height read back from its JSON form (so
// `sbtool fit --H auto --fields fields.json` needs no text scraping).

#include "splitbottom/fields/axisymmetric_fields.hpp"
#include "splitbottom/fields/filling_height.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>

namespace splitbottom {

// The kept bins as a profile CSV that read_profile_csv reads: comment lines (source, blocks,
// rotation rate), then the columns r, z, omega, sigma (sigma at least min_sigma, as to_profile),
// followed by v_phi [m/s], density [kg/m^3], count and n_blocks, which the profile reader ignores.
void write_fields_csv(std::ostream &out, const AxisymmetricFields &fields, double min_sigma = 1e-6);
void write_fields_csv(const std::filesystem::path &path, const AxisymmetricFields &fields,
                      double min_sigma = 1e-6);

// JSON object: source, rotation_rate_rad_per_s, timestep_s, "blocks" (in_file, skipped, used,
// first/last timestep, times when the time step is known, the dropped incomplete block if any),
// "bins" (total, kept, never_occupied, too_few_blocks, min_blocks), "filling_height" (status;
// H_m, bulk_density_kg_per_m3, bulk_rows when ok, reason otherwise) and "density_profile"
// ([{z_m, density_kg_per_m3}, ...]).
std::string axisymmetric_fields_json(const AxisymmetricFields &fields);

// A short plain-text summary for terminals: blocks, bins, H.
std::string axisymmetric_fields_summary(const AxisymmetricFields &fields);

// The "filling_height" object of a JSON written by axisymmetric_fields_json, status included
// (a failed one comes back with its status and reason). Throws std::runtime_error naming the
// source for unreadable or malformed JSON, or a missing or malformed "filling_height".
FillingHeight read_filling_height_json(const std::filesystem::path &path);
FillingHeight parse_filling_height_json(std::istream &in, const std::string &source_name);

} // namespace splitbottom
