#pragma once

// Table I over independent packings of one parameter set, and the paper's claims judged on them.
// Each column per kc is the mean and sd over the packings that ran that kc, next to the paper's
// row. The effect of cohesion is taken within each packing (a kc against the lowest kc of the
// same packing), so that the packing-to-packing scatter of the absolute values drops out of it,
// and every claim is judged on the 95 % confidence interval of the mean effect over the packings
// (Student's t): a single sweep's fit errors leave that scatter out (judge_claims,
// paper_table.hpp).

#include "splitbottom/core/scatter.hpp"
#include "splitbottom/core/t_interval.hpp"
#include "splitbottom/study/paper_table.hpp"
#include "splitbottom/study/variant_comparison.hpp"

#include <string>
#include <vector>

namespace splitbottom {

// One kc over the packings that ran it.
struct PackingRow {
  double kc_N_per_m = 0.0;
  std::vector<std::string> packings;    // their folders' names
  Scatter Bo, A1, A2, H_m, beta, gamma; // H [m]: the filling height above the floor
  // Wtop [m] in the paper's convention: Ries' law below Bo = 1, the width at z/H = 0.6 above
  // (each packing's own Bo decides)
  Scatter Wtop_m;
  Scatter W_top_m, Rc_top_m; // the erf fit at the top fitted height [m]
  Scatter force_ratio_to_shaebani;
  Scatter tail_alpha, tail_f0; // the force tail's stretched exponential (layers above the lowest)
  Scatter tail_f0_repulsive;   // f0 with f* = f / <f+>, the mean repulsive force
  double zmin_over_H = 0.0, zmax_over_H = 0.0; // the laws' range (the first packing's)
};

// One kc above the lowest, from the packings that ran both: each value a packing's own change.
struct CohesionEffect {
  double kc_N_per_m = 0.0;
  Scatter Bo;
  Scatter width_ratio;       // W at the top, over the lowest kc's
  Scatter paper_width_ratio; // the paper's: its Wtop (paper_wtop) over Ries' at the lowest kc
  Scatter centre_shift_m;    // Rc at the top, minus the lowest kc's [m]
  Scatter beta_change, gamma_change;
  Scatter tail_alpha_change, tail_f0_change, tail_f0_repulsive_change;
};

struct PackingTable {
  double kc_lo = 0.0; // the lowest kc of all packings, the effects' baseline
  std::vector<std::string> packings;
  std::vector<PackingRow> rows;        // by kc, ascending
  std::vector<CohesionEffect> effects; // by kc, ascending; those with n = 0 left out
};

// `kcs` [N/m]: the kc to tabulate (default: every kc of any packing). Throws
// std::invalid_argument for no packing, two packings of one name, or a chosen kc no packing ran.
PackingTable tabulate_packings(const std::vector<VariantMeasures> &packings,
                               const std::vector<double> &kcs = {});

// Markdown, two tables: Table I per kc (ours as mean ± sd with the number of packings, the paper's
// row of the same kc below it), then the effect of cohesion per kc as mean ± se over packings, the
// paper's own change between its rows below it.
std::string packing_table_markdown(const PackingTable &t, const std::vector<PaperRow> &paper);

// The paper's claims, each kc on its own line, judged on the 95 % confidence interval of the mean
// over packings (confidence_half_width; a claim needs at least two packings that ran both kc;
// with one it is not tested):
//   A1 = A2 = 0.5 within 0.02 on every row (the means);
//   at Bo = 0 beta within 0.1 of the paper's, gamma within 0.05, Wtop within 10 %;
//   below Bo = 1 the band does not depend on cohesion: holds when W at the top and beta stay
//   within the paper's own change below Bo = 1 (tolerance), fails when they leave it;
//   above Bo = 1 the band is wider (the paper's ratio above 1), further inward (Rc at the top
//   smaller), beta falls and gamma rises: holds when the effect has the paper's sign over the
//   whole interval, fails when it has the opposite one;
//   above Bo = 2 the band at least 20 % wider than at Bo = 0 (the paper's ratio);
//   below Bo = 1 the force tail has the paper's alpha and f0 (PaperTail, within its ± 0.1), on
//   the mean over packings of each kc below Bo = 1; above Bo = 1 alpha and f0 fall (within
//   each packing, against the lowest kc), with f* = f/<f> and again with f* = f/<f+> (the
//   paper does not say which mean it divides by);
//   <f> does not depend on kc (every row's mean <f>/<f>_Shaebani within 5 % of their mean).
// Otherwise a claim is unresolved: its scatter cannot tell.
std::vector<ClaimVerdict> judge_claims_over_packings(const PackingTable &t,
                                                     const std::vector<PaperRow> &paper);

} // namespace splitbottom
