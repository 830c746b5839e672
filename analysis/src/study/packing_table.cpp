#include "splitbottom/study/packing_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

namespace splitbottom {
namespace {

using V = ClaimVerdict::Verdict;

double bond_of(const SweepRow &r)
{
  return r.bond_number ? r.bond_number->value : 0.0;
}

// Collects one value per packing where present.
struct Column {
  std::vector<double> xs;
  void add(const std::optional<Measured> &m)
  {
    if (m) xs.push_back(m->value);
  }
  void add(std::optional<double> x)
  {
    if (x) xs.push_back(*x);
  }
  Scatter scatter() const { return scatter_of(xs); }
};

// "mean ± spread (n)", scaled; "—" for no value, "mean (1)" for one.
std::string text(const Scatter &s, double spread, double scale = 1.0, const char *f = "{:.3f}")
{
  if (s.n == 0) return "—";
  const auto mean = fmt::format(fmt::runtime(f), s.mean * scale);
  if (s.n == 1) return mean + " (1)";
  std::string unsigned_format = f; // the spread takes no sign
  if (const auto plus = unsigned_format.find('+'); plus != std::string::npos)
    unsigned_format.erase(plus, 1);
  return fmt::format("{} ± {} ({})", mean,
                     fmt::format(fmt::runtime(unsigned_format), spread * scale), s.n);
}
std::string sd_text(const Scatter &s, double scale = 1.0, const char *f = "{:.3f}")
{
  return text(s, s.sd, scale, f);
}
std::string se_text(const Scatter &s, double scale = 1.0, const char *f = "{:.3f}")
{
  return text(s, standard_error(s), scale, f);
}

std::string packing_list(const std::vector<std::string> &names)
{
  std::string s;
  for (const auto &n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// The paper's own change from its row of kc_lo to its row of kc: its Wtop ratio and the changes of
// beta and gamma; empty without both rows.
struct PaperChange {
  double width_ratio = 0.0, beta_change = 0.0, gamma_change = 0.0;
};
std::optional<PaperChange> paper_change(const std::vector<PaperRow> &paper, double kc_lo, double kc)
{
  const auto *lo = paper_row_of(paper, kc_lo);
  const auto *hi = paper_row_of(paper, kc);
  if (!lo || !hi || lo->Wtop_m <= 0.0) return std::nullopt;
  return PaperChange{hi->Wtop_m / lo->Wtop_m, hi->beta - lo->beta, hi->gamma - lo->gamma};
}

// Where the 95 % interval of the mean of s lies against a bound: +1 above it, -1 below, 0 when
// it holds the bound.
int side_of(const Scatter &s, double bound)
{
  const double h = confidence_half_width(s);
  if (s.mean - h > bound) return 1;
  if (s.mean + h < bound) return -1;
  return 0;
}

// A signed claim: holds when the 95 % interval lies beyond `bound` on the paper's side (sign),
// fails when on the other, else unresolved.
V signed_verdict(const Scatter &s, double bound, int sign)
{
  const int side = side_of(s, bound);
  return side == 0 ? V::unresolved : side == sign ? V::holds : V::fails;
}

// Where the 95 % interval of the mean of s lies against centre ± tol: +1 inside, -1 outside, 0
// when it crosses an edge.
int inside_of(const Scatter &s, double centre, double tol)
{
  const double h = confidence_half_width(s), off = std::abs(s.mean - centre);
  return off + h <= tol ? 1 : off - h > tol ? -1 : 0;
}

// "± se (95 % ± h)": the standard error and the half-width a verdict stands on.
std::string pm(const Scatter &s, double scale = 1.0, const char *f = "{:.3f}")
{
  return fmt::format("± {} (95 % ± {})", fmt::format(fmt::runtime(f), standard_error(s) * scale),
                     fmt::format(fmt::runtime(f), confidence_half_width(s) * scale));
}

std::string kc_label(const CohesionEffect &e)
{
  return fmt::format("kc = {:g}, Bo {:.2f}", e.kc_N_per_m, e.Bo.mean);
}

} // namespace

PackingTable tabulate_packings(const std::vector<VariantMeasures> &packings,
                               const std::vector<double> &kcs)
{
  if (packings.empty()) throw std::invalid_argument("Table I over packings: no packing");
  PackingTable t;
  std::set<double> all;
  for (const auto &p : packings) {
    if (std::find(t.packings.begin(), t.packings.end(), p.name) != t.packings.end())
      throw std::invalid_argument(fmt::format(
          "Table I over packings: '{}' given twice (packings must be independent)", p.name));
    t.packings.push_back(p.name);
    for (const auto &r : p.rows) all.insert(r.kc_N_per_m);
  }
  for (const double kc : kcs)
    if (!all.count(kc))
      throw std::invalid_argument(
          fmt::format("Table I over packings: no packing ran kc = {:g} N/m", kc));
  const std::set<double> chosen = kcs.empty() ? all : std::set<double>(kcs.begin(), kcs.end());
  t.kc_lo = *chosen.begin();

  for (const double kc : chosen) {
    PackingRow row;
    row.kc_N_per_m = kc;
    Column bo, a1, a2, height, beta, gamma, wtop, w_top, rc_top, forces, alpha, f0, f0r;
    CohesionEffect e;
    e.kc_N_per_m = kc;
    Column e_bo, ratio, paper_ratio, shift, dbeta, dgamma, dalpha, df0, df0r;
    for (const auto &p : packings) {
      const SweepRow *r = row_of(p, kc);
      if (!r) continue;
      if (row.packings.empty()) {
        row.zmin_over_H = r->zmin_over_H;
        row.zmax_over_H = r->zmax_over_H;
      }
      row.packings.push_back(p.name);
      bo.xs.push_back(bond_of(*r));
      a1.add(r->A1);
      a2.add(r->A2);
      height.xs.push_back(r->H_m);
      beta.add(r->beta);
      gamma.add(r->gamma);
      wtop.add(paper_wtop(*r));
      w_top.add(r->W_top_m);
      rc_top.add(r->Rc_top_m);
      if (r->force_layers > 0) forces.xs.push_back(r->force_ratio_to_shaebani);
      alpha.add(r->tail_alpha);
      f0.add(r->tail_f0);
      f0r.add(r->tail_f0_repulsive);
      // the effect within this packing, against its own lowest kc
      const SweepRow *lo = row_of(p, t.kc_lo);
      if (kc == t.kc_lo || !lo) continue;
      const auto c = cohesion_response(*lo, *r);
      e_bo.xs.push_back(bond_of(*r));
      ratio.add(c.width_ratio);
      paper_ratio.add(c.paper_width_ratio);
      shift.add(c.centre_shift_m);
      if (r->beta && lo->beta) dbeta.xs.push_back(r->beta->value - lo->beta->value);
      if (r->gamma && lo->gamma) dgamma.xs.push_back(r->gamma->value - lo->gamma->value);
      if (r->tail_alpha && lo->tail_alpha)
        dalpha.xs.push_back(r->tail_alpha->value - lo->tail_alpha->value);
      if (r->tail_f0 && lo->tail_f0) df0.xs.push_back(r->tail_f0->value - lo->tail_f0->value);
      if (r->tail_f0_repulsive && lo->tail_f0_repulsive)
        df0r.xs.push_back(r->tail_f0_repulsive->value - lo->tail_f0_repulsive->value);
    }
    row.Bo = bo.scatter();
    row.A1 = a1.scatter();
    row.A2 = a2.scatter();
    row.H_m = height.scatter();
    row.beta = beta.scatter();
    row.gamma = gamma.scatter();
    row.Wtop_m = wtop.scatter();
    row.W_top_m = w_top.scatter();
    row.Rc_top_m = rc_top.scatter();
    row.force_ratio_to_shaebani = forces.scatter();
    row.tail_alpha = alpha.scatter();
    row.tail_f0 = f0.scatter();
    row.tail_f0_repulsive = f0r.scatter();
    t.rows.push_back(row);
    if (e_bo.xs.empty()) continue;
    e.Bo = e_bo.scatter();
    e.width_ratio = ratio.scatter();
    e.paper_width_ratio = paper_ratio.scatter();
    e.centre_shift_m = shift.scatter();
    e.beta_change = dbeta.scatter();
    e.gamma_change = dgamma.scatter();
    e.tail_alpha_change = dalpha.scatter();
    e.tail_f0_change = df0.scatter();
    e.tail_f0_repulsive_change = df0r.scatter();
    t.effects.push_back(e);
  }
  return t;
}

std::string packing_table_markdown(const PackingTable &t, const std::vector<PaperRow> &paper)
{
  std::string s = fmt::format(
      "Table I over {} packings ({}): ours as mean ± sd (packings) per kc, the paper's row below "
      "(Wtop: Ries' law below Bo = 1, W at z/H = 0.6 above, as the paper takes it; H from the "
      "floor, z/H from the top of the glued bottom layer when the fits say so):\n\n",
      t.packings.size(), packing_list(t.packings));
  s += "| kc (N/m) | | Bo | A1 | A2 | H (mm) | beta | z/H range | Wtop (mm) | gamma | W at the top "
       "(mm) | Rc at the top (mm) | <f>/<f>_Shaebani | tail alpha | tail f0 | tail f0 (f/<f+>) |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto &r : t.rows) {
    s +=
        fmt::format("| {:g} | ours | {} | {} | {} | {} | {} | {:g}-{:g} | {} | {} | {} | {} | "
                    "{} | {} | {} | {} |\n",
                    r.kc_N_per_m, sd_text(r.Bo, 1.0, "{:.2f}"), sd_text(r.A1), sd_text(r.A2),
                    sd_text(r.H_m, 1e3, "{:.1f}"), sd_text(r.beta), r.zmin_over_H, r.zmax_over_H,
                    sd_text(r.Wtop_m, 1e3, "{:.2f}"), sd_text(r.gamma),
                    sd_text(r.W_top_m, 1e3, "{:.2f}"), sd_text(r.Rc_top_m, 1e3, "{:.2f}"),
                    sd_text(r.force_ratio_to_shaebani), sd_text(r.tail_alpha, 1.0, "{:.2f}"),
                    sd_text(r.tail_f0, 1.0, "{:.2f}"), sd_text(r.tail_f0_repulsive, 1.0, "{:.2f}"));
    if (const auto *p = paper_row_of(paper, r.kc_N_per_m)) {
      // the paper's tails are one statement for every Bo below 1 (its text), none above
      const std::string tails =
          p->Bo < 1.0
              ? fmt::format("{:g} ± {:g} | {:g} ± {:g}", PaperTail::alpha,
                            PaperTail::alpha_tolerance, PaperTail::f0, PaperTail::f0_tolerance)
              : std::string(" | ");
      s += fmt::format(
          "| | paper | {:g} | {:g} | {:g} | {:g} | {:g} | {:g}-{:g} | {:g} | {:g} | | | | {} | |\n",
          p->Bo, p->A1.value, p->A2.value, 1e3 * p->H_m, p->beta, p->zmin_over_H, p->zmax_over_H,
          1e3 * p->Wtop_m, p->gamma, tails);
    }
  }
  if (t.effects.empty()) return s;
  s += fmt::format(
      "\nThe effect of cohesion within each packing (kc against kc = {:g} of the same packing), "
      "mean ± se (packings); the paper's change between its rows below it:\n\n",
      t.kc_lo);
  s += "| kc (N/m) | | Bo | W at the top, ratio | the paper's ratio (Wtop over Wtop at Bo = 0) | "
       "centre at the top, shift (mm) | beta change | gamma change | tail alpha change | tail f0 "
       "change | tail f0 (f/<f+>) change |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto &e : t.effects) {
    s += fmt::format(
        "| {:g} | ours | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", e.kc_N_per_m,
        se_text(e.Bo, 1.0, "{:.2f}"), se_text(e.width_ratio), se_text(e.paper_width_ratio),
        se_text(e.centre_shift_m, 1e3, "{:+.2f}"), se_text(e.beta_change, 1.0, "{:+.3f}"),
        se_text(e.gamma_change, 1.0, "{:+.3f}"), se_text(e.tail_alpha_change, 1.0, "{:+.3f}"),
        se_text(e.tail_f0_change, 1.0, "{:+.3f}"),
        se_text(e.tail_f0_repulsive_change, 1.0, "{:+.3f}"));
    if (const auto pc = paper_change(paper, t.kc_lo, e.kc_N_per_m)) {
      const double bo = paper_row_of(paper, e.kc_N_per_m)->Bo;
      s += fmt::format("| | paper | {:g} | | {:.3f} | | {:+.3f} | {:+.3f} | {} |\n", bo,
                       pc->width_ratio, pc->beta_change, pc->gamma_change,
                       bo > 1.0 ? "falls | falls | falls" : "0 | 0 | 0");
    }
  }
  // the interval's width per number of packings, so that a reader sees why few packings cannot tell
  std::set<std::size_t> ns;
  if (!t.rows.empty() && t.rows.front().beta.n > 1) ns.insert(t.rows.front().beta.n); // Bo = 0 bars
  for (const auto &e : t.effects)
    if (e.width_ratio.n > 1) ns.insert(e.width_ratio.n);
  if (!ns.empty()) {
    std::string widths;
    for (const auto n : ns)
      widths += fmt::format("{}{:.2f} se for {} packings", widths.empty() ? "" : ", ",
                            confidence_half_width(Scatter{n, 0.0, std::sqrt(double(n))}), n);
    s += fmt::format("\nThe claims are judged on the 95 % confidence interval of the mean over "
                     "packings (Student's t): {}.\n",
                     widths);
  }
  return s;
}

std::vector<ClaimVerdict> judge_claims_over_packings(const PackingTable &t,
                                                     const std::vector<PaperRow> &paper)
{
  std::vector<ClaimVerdict> out;
  auto too_few = [](const Scatter &s, ClaimVerdict &c) {
    if (s.n >= 2) return false;
    c.evidence = s.n == 1 ? "one packing only (its value in the table): no scatter"
                          : "no packing measured it";
    return true;
  };

  const std::string over = "kc (means over packings)";
  {
    std::vector<std::pair<double, double>> amplitudes;
    for (const auto &r : t.rows)
      if (r.A1.n > 0 && r.A2.n > 0) amplitudes.emplace_back(r.A1.mean, r.A2.mean);
    out.push_back(amplitudes_claim(amplitudes, over));
  }

  // the bar of Bo = 0 against the paper's row of the lowest kc
  if (const auto *p0 = paper_row_of(paper, t.kc_lo); p0 && !t.rows.empty()) {
    const auto &r0 = t.rows.front();
    auto bar = [&](const std::string &name, const Scatter &s, double target, double tol,
                   double scale, const char *unit) {
      ClaimVerdict c{fmt::format("at Bo = 0 {} within {:g}{} of the paper's {:g}{}", name,
                                 tol * scale, unit, target * scale, unit),
                     V::not_tested, ""};
      if (!too_few(s, c)) {
        const int inside = inside_of(s, target, tol);
        c.verdict = inside > 0 ? V::holds : inside < 0 ? V::fails : V::unresolved;
        c.evidence = fmt::format("{:.4g} {} (se, {} packings): {:+.3g}{} from it", s.mean * scale,
                                 pm(s, scale, "{:.2g}"), s.n, (s.mean - target) * scale, unit);
      }
      out.push_back(c);
    };
    bar("beta", r0.beta, p0->beta, 0.1, 1.0, "");
    bar("gamma", r0.gamma, p0->gamma, 0.05, 1.0, "");
    bar("Wtop", r0.Wtop_m, p0->Wtop_m, 0.1 * p0->Wtop_m, 1e3, " mm");
  }

  // the paper's own change below Bo = 1: how flat its flat is
  double flat_w = 0.0, flat_beta = 0.0;
  if (const auto *p0 = paper_row_of(paper, t.kc_lo))
    for (const auto &p : paper)
      if (p.Bo > 0.0 && p.Bo < 1.0) {
        flat_w = std::max(flat_w, std::abs(p.Wtop_m / p0->Wtop_m - 1.0));
        flat_beta = std::max(flat_beta, std::abs(p.beta - p0->beta));
      }

  for (const auto &e : t.effects) {
    if (e.Bo.mean >= 1.0) continue;
    ClaimVerdict c{
        fmt::format("below Bo = 1 the band does not depend on cohesion ({})", kc_label(e)),
        V::not_tested, ""};
    if (!too_few(e.width_ratio, c) && !too_few(e.beta_change, c)) {
      const int w = inside_of(e.width_ratio, 1.0, flat_w);
      const int b = inside_of(e.beta_change, 0.0, flat_beta);
      c.verdict = (w < 0 || b < 0) ? V::fails : (w > 0 && b > 0) ? V::holds : V::unresolved;
      c.evidence =
          fmt::format("W at the top x{:.3f} {}, beta {:+.3f} {} (se, {} packings); the paper's "
                      "own change below Bo = 1 at most {:.1f} % in Wtop and {:.3f} in beta",
                      e.width_ratio.mean, pm(e.width_ratio), e.beta_change.mean, pm(e.beta_change),
                      e.width_ratio.n, 100.0 * flat_w, flat_beta);
    }
    out.push_back(c);
  }

  for (const auto &e : t.effects) {
    if (e.Bo.mean <= 1.0) continue;
    const auto pc = paper_change(paper, t.kc_lo, e.kc_N_per_m);
    auto paper_says = [&](const std::string &what) {
      return pc ? fmt::format(" (paper {} at Bo = {:g})", what,
                              paper_row_of(paper, e.kc_N_per_m)->Bo)
                : std::string();
    };
    {
      ClaimVerdict c{fmt::format("above Bo = 1 the band is wider ({})", kc_label(e)), V::not_tested,
                     ""};
      if (!too_few(e.paper_width_ratio, c)) {
        c.verdict = signed_verdict(e.paper_width_ratio, 1.0, +1);
        c.evidence =
            fmt::format("Wtop (W at z/H = 0.6) over Wtop at Bo = 0: {:.3f} {} (se, {} packings){}",
                        e.paper_width_ratio.mean, pm(e.paper_width_ratio), e.paper_width_ratio.n,
                        paper_says(pc ? fmt::format("{:.3f}", pc->width_ratio) : ""));
      }
      out.push_back(c);
    }
    if (e.Bo.mean > 2.0) {
      ClaimVerdict c{
          fmt::format("above Bo = 2 the band at least 20 % wider than at Bo = 0 ({})", kc_label(e)),
          V::not_tested, ""};
      if (!too_few(e.paper_width_ratio, c)) {
        c.verdict = signed_verdict(e.paper_width_ratio, 1.2, +1);
        c.evidence = fmt::format("the same ratio {:.3f} {} against 1.2{}", e.paper_width_ratio.mean,
                                 pm(e.paper_width_ratio),
                                 paper_says(pc ? fmt::format("{:.3f}", pc->width_ratio) : ""));
      }
      out.push_back(c);
    }
    {
      ClaimVerdict c{fmt::format("above Bo = 1 the band lies further inward ({})", kc_label(e)),
                     V::not_tested, ""};
      if (!too_few(e.centre_shift_m, c)) {
        c.verdict = signed_verdict(e.centre_shift_m, 0.0, -1);
        c.evidence = fmt::format("Rc at the top moves by {:+.2f} {} mm (se, {} packings)",
                                 1e3 * e.centre_shift_m.mean, pm(e.centre_shift_m, 1e3, "{:.2f}"),
                                 e.centre_shift_m.n);
      }
      out.push_back(c);
    }
    {
      ClaimVerdict c{fmt::format("above Bo = 1 beta falls and gamma rises ({})", kc_label(e)),
                     V::not_tested, ""};
      if (!too_few(e.beta_change, c) && !too_few(e.gamma_change, c)) {
        const V b = signed_verdict(e.beta_change, 0.0, -1);
        const V g = signed_verdict(e.gamma_change, 0.0, +1);
        c.verdict = (b == V::fails || g == V::fails)   ? V::fails
                    : (b == V::holds && g == V::holds) ? V::holds
                                                       : V::unresolved;
        c.evidence = fmt::format(
            "beta {:+.3f} {}, gamma {:+.3f} {} (se, {} packings){}", e.beta_change.mean,
            pm(e.beta_change), e.gamma_change.mean, pm(e.gamma_change), e.beta_change.n,
            paper_says(pc ? fmt::format("{:+.3f}, {:+.3f}", pc->beta_change, pc->gamma_change)
                          : ""));
      }
      out.push_back(c);
    }
  }

  // the force tails: the paper's values below Bo = 1, falling above
  for (const auto &r : t.rows) {
    if (r.Bo.mean >= 1.0) continue;
    ClaimVerdict c{fmt::format("below Bo = 1 the force tail has alpha = {:g} ± {:g} and f0 = "
                               "{:g} ± {:g} (kc = {:g}, Bo {:.2f})",
                               PaperTail::alpha, PaperTail::alpha_tolerance, PaperTail::f0,
                               PaperTail::f0_tolerance, r.kc_N_per_m, r.Bo.mean),
                   V::not_tested, ""};
    if (!too_few(r.tail_alpha, c) && !too_few(r.tail_f0, c)) {
      const int a = inside_of(r.tail_alpha, PaperTail::alpha, PaperTail::alpha_tolerance);
      const int f = inside_of(r.tail_f0, PaperTail::f0, PaperTail::f0_tolerance);
      c.verdict = (a < 0 || f < 0) ? V::fails : (a > 0 && f > 0) ? V::holds : V::unresolved;
      c.evidence = fmt::format("alpha {:.3f} {}, f0 {:.3f} {} (se, {} packings)", r.tail_alpha.mean,
                               pm(r.tail_alpha), r.tail_f0.mean, pm(r.tail_f0), r.tail_alpha.n);
    }
    out.push_back(c);
  }
  // f0 both ways: the paper does not say whether its <f> takes the attractive forces in
  auto tails_fall = [&](const CohesionEffect &e, const Scatter &f0_change, const char *unit) {
    ClaimVerdict c{fmt::format("above Bo = 1 the force tail's alpha and f0 fall, f* = {} ({})",
                               unit, kc_label(e)),
                   V::not_tested, ""};
    if (!too_few(e.tail_alpha_change, c) && !too_few(f0_change, c)) {
      const V a = signed_verdict(e.tail_alpha_change, 0.0, -1);
      const V f = signed_verdict(f0_change, 0.0, -1);
      c.verdict = (a == V::fails || f == V::fails)   ? V::fails
                  : (a == V::holds && f == V::holds) ? V::holds
                                                     : V::unresolved;
      c.evidence = fmt::format("alpha {:+.3f} {}, f0 {:+.3f} {} (se, {} packings)",
                               e.tail_alpha_change.mean, pm(e.tail_alpha_change), f0_change.mean,
                               pm(f0_change), e.tail_alpha_change.n);
    }
    out.push_back(c);
  };
  for (const auto &e : t.effects) {
    if (e.Bo.mean <= 1.0) continue;
    tails_fall(e, e.tail_f0_change, "f/<f>");
    tails_fall(e, e.tail_f0_repulsive_change, "f/<f+>");
  }

  {
    std::vector<double> means;
    for (const auto &r : t.rows)
      if (r.force_ratio_to_shaebani.n > 0) means.push_back(r.force_ratio_to_shaebani.mean);
    out.push_back(mean_force_claim(means, over));
  }
  return out;
}

} // namespace splitbottom
