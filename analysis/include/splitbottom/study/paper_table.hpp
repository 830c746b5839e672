#pragma once

// The paper's Table I next to a sweep's, row by row, and its claims about cohesion judged on the
// sweep: each with the numbers it rests on.

#include "splitbottom/study/sweep_table.hpp"

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace splitbottom {

// One row of the paper's Table I (studies/paper/table1.csv), with the kc it belongs to.
struct PaperRow {
  double kc_N_per_m = 0.0;
  double Bo = 0.0;
  Measured A1, A2;
  double H_m = 0.0, beta = 0.0;
  double zmin_over_H = 0.0, zmax_over_H = 0.0;
  double Wtop_m = 0.0; // Ries' law below Bo = 1, the width at z/H = 0.6 above
  double gamma = 0.0;
};

// The paper's force tails, P(f/<f>) ~ exp(-(f/<f> / f0)^alpha), from its text (Sec. IV, Fig. 9):
// below Bo = 1 alpha = 1.6 ± 0.1 and f0 = 1.4 ± 0.1; above Bo = 1 both fall as cohesion grows.
// Not in Table I, so not in its CSV.
struct PaperTail {
  static constexpr double alpha = 1.6, alpha_tolerance = 0.1;
  static constexpr double f0 = 1.4, f0_tolerance = 0.1;
};

// CSV with the header kc_N_per_m,Bo,A1,A1_err,A2,A2_err,H_m,beta,zmin_over_H,zmax_over_H,
// Wtop_m,gamma (lines starting with # are comments). Throws std::runtime_error naming the source
// and line for a missing column or a value that is not a number.
std::vector<PaperRow> parse_paper_table_csv(std::istream &in, const std::string &source_name);
std::vector<PaperRow> read_paper_table_csv(const std::filesystem::path &path);

// Ours and the paper's, per kc of the sweep (the paper's row of the same kc, "—" without one):
// Bo, A1, A2, beta, the z/H range, Wtop in the paper's convention (Ries below Bo = 1, W at
// z/H = 0.6 above) and gamma. `as_paper` (fitted_as_paper): each row of ours as the paper fitted
// it; a row whose z/H range differs from ours is shown under ours.
std::string side_by_side_markdown(const std::vector<SweepRow> &ours,
                                  const std::vector<PaperRow> &paper,
                                  const std::vector<SweepRow> &as_paper = {});

// A row's Wtop [m] in the paper's convention: Ries' law below Bo = 1, the width at z/H = 0.6
// above (the row's own Bo decides); empty where that measure is.
std::optional<Measured> paper_wtop(const SweepRow &r);

// The paper's width W [m] at z/H from a row's Ries law, Wtop [1 - (1 - z/H)^2]^gamma, with its
// convention for Wtop: the law's below Bo = 1, the width at z/H = 0.6 above (the curve through it).
double paper_width(const PaperRow &p, double z_over_H);

// The cohesion response per height (height_response.hpp) of every kc of the sweep against its
// lowest: the width ratio, with the paper's (the ratio of the widths of its rows of the same two
// kc, paper_width) where the paper has both rows and fitted them there (its z/H ranges), and the
// centre's shift. Markdown, two tables; empty unless the sweep has two kc.
std::string height_response_side_by_side(const std::vector<SweepRow> &ours,
                                         const std::vector<PaperRow> &paper);

// The paper's row of kc, or nullptr.
const PaperRow *paper_row_of(const std::vector<PaperRow> &paper, double kc_N_per_m);

// Every row of ours as the paper fitted it, in the same order: fitted again over the z/H range
// of the paper's row of its kc where that differs from ours (refit_sweep_row; needs the row
// folder's profile.csv, else throws naming it), the row itself otherwise.
std::vector<SweepRow> fitted_as_paper(const std::vector<SweepRow> &ours,
                                      const std::vector<PaperRow> &paper);

struct ClaimVerdict {
  std::string claim;
  enum class Verdict { holds, fails, unresolved, not_tested } verdict = Verdict::not_tested;
  // unresolved: the data's scatter can tell neither (packing_table.hpp)
  std::string evidence; // the numbers, or why it could not be tested
};
const char *to_string(ClaimVerdict::Verdict v);

// The paper's claims on the sweep's rows (at least the Bo = 0 row and one above Bo = 1 for the
// cohesion claims), each at two combined standard errors:
//   A1 = A2 = 0.5 within 0.02 on every row;
//   below Bo = 1 the band does not depend on cohesion (beta, Wtop and W at the top within two
//   combined errors of the Bo = 0 row);
//   above Bo = 1 the band is wider (W at z/H = 0.6 of the highest Bo over Ries' Wtop at Bo = 0
//   above 1) and further inward (Rc at the top smaller);
//   beta falls and gamma rises with Bo above Bo = 1 (between Bo = 0 and the highest Bo);
//   <f> does not depend on kc (<f>/<f>_Shaebani within 5 % of its mean on every row with forces);
//   below Bo = 1 the force tail has the paper's alpha and f0 (PaperTail: no row's value further
//   than two fit errors outside its tolerance); above Bo = 1 alpha and f0 fall (between Bo = 0
//   and the highest Bo), with f* = f/<f> and again with f* = f/<f+>.
// With the paper's rows, the evidence quotes its own values between its Bo = 0 and highest row.
std::vector<ClaimVerdict> judge_claims(const std::vector<SweepRow> &ours,
                                       const std::vector<PaperRow> &paper = {});
std::string claims_markdown(const std::vector<ClaimVerdict> &claims);

// The two claims on plain values, one rule for a sweep's rows and for kc over packings (`over`
// names what the values are, e.g. "rows"): A1 = A2 = 0.5 within 0.02 for every (A1, A2) pair;
// <f>/<f>_Shaebani within 5 % of the values' mean for every value (at least two).
ClaimVerdict amplitudes_claim(const std::vector<std::pair<double, double>> &a1_a2,
                              const std::string &over);
ClaimVerdict mean_force_claim(const std::vector<double> &ratios, const std::string &over);

} // namespace splitbottom
