#pragma once

// One row per run of a cohesion sweep: the paper's Table I (Bo, A1, A2, H, beta, z/H range, Wtop,
// gamma) plus the band's position and width at the top fitted height, read back from the files
// the analysis of each run wrote into its folder:
//   fit.json    `sbtool fit --json`   (erf rows, Unger, Ries, H, Rs, z/H range)
//   bond.json   `sbtool bond --json`  (global Bo with its error, <a>)
//   scene.env   inputs/run-scene      (kc, scene, ranks and wall-clock costs)
//   forces.json `sbtool forces --json` (optional: force statistics per layer inside the band)
// A fit that failed leaves its entries empty and its status in the row; it never yields a number.

#include "splitbottom/core/measured.hpp"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace splitbottom {

struct BandPoint {
  double z_over_H = 0.0;
  Measured Rc_m, W_m;
};

// One height layer of forces.json (inside the band), for the force plots.
struct ForceLayer {
  double pressure_Pa = 0.0;
  double mean_force_N = 0.0, shaebani_mean_force_N = 0.0;
  double mean_positive_force_N = 0.0, mean_negative_force_N = 0.0;
  double fraction_attractive = 0.0;
  double mean_overlap_over_plastic_limit = 0.0;
  std::optional<Measured> tail_alpha, tail_f0; // with log_A below: the fitted tail
  double tail_log_A = 0.0;
  std::vector<double> pdf_f, pdf_density, pdf_error; // bin centres of f/<f>, P(f/<f>), errors
  // Per eigen-direction of the strain rate (compressive, tensile, neutral), when the layer has
  // them: contacts, <f_dir> - <f>, and the PDF of f/<f> (bin centres, densities).
  struct Direction {
    std::size_t n_contacts = 0;
    double relative_mean_force_N = 0.0;
    std::vector<double> pdf_f, pdf_density;
  };
  std::array<Direction, 3> directions{};
};

// The erf width W [m] at z/H by linear interpolation between the two fitted rows around it (rows
// sorted bottom to top), its error from theirs as independent; nullopt outside the rows.
std::optional<Measured> width_at(const std::vector<BandPoint> &rows, double z_over_H);
// The same for the erf centre Rc [m].
std::optional<Measured> centre_at(const std::vector<BandPoint> &rows, double z_over_H);
constexpr double kPaperWidthHeight = 0.6; // z/H of the paper's Wtop above Bo = 1

struct SweepRow {
  std::string source; // the folder read
  std::string scene;
  double kc_N_per_m = 0.0;
  double mean_diameter_m = 0.0; // 2 <a> of the mobile grains
  // the run's parameter set (RunParameters::label(), from the folder's parameters.txt; "" when
  // absent), so that rows of variants name what they come from
  std::string parameters;
  double H_m = 0.0, Rs_m = 0.0;
  double base_height_m = 0.0;                  // z0 of the fit: z/H is (z - z0) / (H - z0)
  double zmin_over_H = 0.0, zmax_over_H = 0.0; // the range the laws were fitted on
  std::optional<Measured> bond_number;
  std::string bond_status;
  // erf fit of the highest fitted row ("the top surface"): amplitudes, centre and width
  double top_z_over_H = 0.0;
  std::optional<Measured> A1, A2, Rc_top_m, W_top_m;
  std::optional<Measured> beta; // Unger
  std::string unger_status;
  std::optional<Measured> Wtop_m, gamma; // Ries
  std::string ries_status;
  std::vector<BandPoint> rows; // every row whose erf fit succeeded, bottom to top
  // W at z/H = 0.6, where the paper finds the width saturating above Bo = 1 and takes it as its
  // Wtop there (linear between the two fitted rows around it; empty when 0.6 is not bracketed)
  std::optional<Measured> W_mid_m;
  // From forces.json, over its layers except the lowest (next to the glued bottom): the
  // contact-weighted mean of <f> / <f>_Shaebani and of the attractive fraction, and the
  // inverse-variance weighted mean of the tail parameters of the layers whose tail fit is ok.
  std::size_t force_layers = 0; // layers used; 0 when there is no forces.json
  double force_ratio_to_shaebani = 0.0;
  double attractive_fraction = 0.0;
  std::optional<Measured> tail_alpha, tail_f0;
  // f0 in units of the mean repulsive force instead of the mean force (f0 <f> / <f+>, the same
  // fitted law): the attractive contacts of cohesion lower <f> against <f+>
  std::optional<Measured> tail_f0_repulsive;
  std::vector<ForceLayer> layers; // every ok layer of forces.json, the lowest included
  // the local Bond numbers of bond.json, averaged over its layers that are ok (0 if none)
  double mean_simulation_local_bond = 0.0, mean_analytical_local_bond = 0.0;
  // cost: ranks x wall-clock seconds of the shear stage (0 when scene.env does not say)
  double shear_core_seconds = 0.0;
};

// Throws std::runtime_error naming the file and the entry for a missing or malformed file.
SweepRow read_sweep_row(const std::filesystem::path &folder);

// The row with Unger's and Ries' laws fitted again over another z/H range (the paper's Table I
// narrows it at strong cohesion): from the folder's profile.csv (row.source), with the row's
// geometry (H, Rs, z0, as its fit.json gave them) and the default fit options of `sbtool fit`.
// The erf rows do not depend on the range, so the quantities at the top surface and W at
// z/H = 0.6 stay the row's. Throws std::runtime_error naming the file when profile.csv cannot be
// read, std::invalid_argument for an empty or inverted range.
SweepRow refit_sweep_row(const SweepRow &row, double zmin_over_H, double zmax_over_H);

// Rows sorted by kc. Lengths in the markdown table: H, Wtop in m (as the paper), Rs - Rc and W at
// the top in mean diameters.
std::string sweep_table_markdown(const std::vector<SweepRow> &rows);
std::string sweep_table_csv(const std::vector<SweepRow> &rows);
// The force statistics: kc, Bo, <f>/<f>_Shaebani, attractive fraction, tail alpha and f0.
std::string force_table_markdown(const std::vector<SweepRow> &rows);

} // namespace splitbottom
