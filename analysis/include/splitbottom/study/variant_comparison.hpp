#pragma once

// A screening of parameter variants against the scatter of independent reference runs: for each
// variant (a folder with one analysis folder per kc, kc<kc>/, as studies/analyse-run writes
// them), the band's measures at each kc and between the two ends of the kc range, set against the
// mean and standard deviation of the same measures over the reference variants (independent
// packings of one parameter set).

#include "splitbottom/core/scatter.hpp"
#include "splitbottom/study/height_response.hpp"
#include "splitbottom/study/sweep_table.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace splitbottom {

// The measures compared, per kc: beta, gamma, Wtop [m] (Ries), Rc and W at the top [m], W at
// z/H = 0.6 [m]; and between two kc, kc_lo and kc_hi, the cohesion response:
// W_top(kc_hi) / W_top(kc_lo), Rc_top(kc_hi) - Rc_top(kc_lo) [m], W_0.6(kc_hi) / W_0.6(kc_lo),
// and the paper's ratio Wtop(kc_hi) / Wtop(kc_lo) in its Table I's convention (paper_wtop: Ries'
// law below Bo = 1, the width at z/H = 0.6 above). Absent where a row or a measure is.
struct CohesionResponse {
  std::optional<double> width_ratio;
  std::optional<double> centre_shift_m;
  std::optional<double> mid_width_ratio;
  std::optional<double> paper_width_ratio;
};
CohesionResponse cohesion_response(const SweepRow &lo, const SweepRow &hi);

struct VariantMeasures {
  std::string name;           // the folder's name
  std::string parameters;     // the parameter set of its runs (RunParameters::label())
  double base_height_m = 0.0; // z0 of its fits (the lowest kc's; 0: the floor)
  std::vector<SweepRow> rows; // by kc, ascending
};

// Reads <folder>/kc*/ (each a folder read_sweep_row reads). Throws std::runtime_error naming the
// folder when it has no kc*/ subfolder, or as read_sweep_row.
VariantMeasures read_variant(const std::filesystem::path &folder);
// The variant's row of kc [N/m], or nullptr.
const SweepRow *row_of(const VariantMeasures &v, double kc);

struct Comparison {
  std::vector<double> kcs; // the kc columns, ascending: those of the first reference, or chosen
  bool kcs_chosen = false; // true when the caller named them
  // the cohesion response and the response per height are taken between these two, the lowest and
  // the highest of kcs, for every variant (a variant with more kc would otherwise answer for
  // another pair; one without either has none); equal when kcs has one kc only
  double kc_lo = 0.0, kc_hi = 0.0;
  std::vector<std::string> measure_names; // "beta@kc0", ..., "W_top ratio", "Rc_top shift"
  std::vector<Scatter> reference;         // per measure
  std::vector<VariantMeasures> variants;  // the references first, then the others
  std::vector<std::vector<std::optional<double>>> values; // [variant][measure]
  std::size_t n_reference = 0;
  // the same response per height (height_response.hpp, between kc_lo and kc_hi):
  // the levels, each variant's response there (empty for a variant of one kc), and the
  // references' scatter of the width ratio and the centre shift [m] per level
  std::vector<double> levels;
  std::vector<std::vector<HeightResponse>> responses; // [variant][level]
  std::vector<Scatter> reference_width_ratio, reference_centre_shift_m;
};

// Compares the kc values of the first reference, or `kcs` [N/m] when given (a sweep compared at
// two of its kc, e.g. 0 and 25 when it also ran 200); a variant's other kc are not compared, and
// a measure counts the references that have it. Throws std::invalid_argument for fewer than two
// references, or naming a chosen kc the first reference lacks.
Comparison compare_variants(const std::vector<VariantMeasures> &references,
                            const std::vector<VariantMeasures> &others,
                            std::vector<double> kcs = {});

// Differences between variants and the reference runs they share a packing with (a knob changed
// on the same packing, or the same run analysed differently): the packing-to-packing scatter
// drops out of them. Pairs whose variant names share a stem (the name without a trailing
// "-s<digits>", e.g. floor-s1 and floor-s2) form one group: per measure the mean and sample
// standard deviation of the differences (variant - reference) over its pairs.
struct PairedGroup {
  std::string stem;
  std::vector<std::pair<std::string, std::string>> pairs; // (variant, reference) names
  std::vector<Scatter> difference;                        // per measure of the comparison
};
// `pairs` name variants and references of `c`; std::invalid_argument names one it lacks.
std::vector<PairedGroup>
paired_differences(const Comparison &c,
                   const std::vector<std::pair<std::string, std::string>> &pairs);
// The scatter between realizations of one packing, from the groups named in `null_stems`
// (variants that should change nothing: a converged time step, a longer average): per measure
// the root mean square of their pairs' differences (Scatter::sd; mean 0, n the differences).
// std::invalid_argument names a stem without a group.
std::vector<Scatter> null_scatter(const std::vector<PairedGroup> &groups,
                                  const std::vector<std::string> &null_stems);
// With `nulls` (from null_scatter, may be empty), a row for them and each difference also in
// units of their rms, "[+a sd, +b null]".
std::string paired_markdown(const Comparison &c, const std::vector<PairedGroup> &groups,
                            const std::vector<Scatter> &nulls = {});
std::string variant_stem(const std::string &name); // "floor-s4711" -> "floor"

// Markdown: one row per variant, its set as "<parameters>, z0 <floor | z0 in mm>", each measure as
// value and, for the other variants, its difference from the reference mean in units of the
// reference standard deviation; the reference row gives mean +- sd (n).
std::string comparison_markdown(const Comparison &c);
// Markdown: the response per height, a row per level: the references' width ratio and centre
// shift (mean +- sd, n), then each variant's "ratio / shift in mm". Empty when no variant has two
// kc.
std::string height_response_markdown(const Comparison &c);
// CSV: variant, parameters, z0_m, reference (yes/no), then the measures.
std::string comparison_csv(const Comparison &c);

} // namespace splitbottom
