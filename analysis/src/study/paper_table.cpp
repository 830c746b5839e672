#include "splitbottom/study/paper_table.hpp"

#include "splitbottom/study/height_response.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace splitbottom {
namespace {

const char *const kColumns[] = {"kc_N_per_m",  "Bo",          "A1",     "A1_err",
                                "A2",          "A2_err",      "H_m",    "beta",
                                "zmin_over_H", "zmax_over_H", "Wtop_m", "gamma"};

std::vector<std::string> split_csv(const std::string &line)
{
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

std::string pm(const std::optional<Measured> &m, double scale = 1.0)
{
  if (!m) return "—";
  return fmt::format("{:.3g} ± {:.2g}", m->value * scale, m->error * scale);
}

} // namespace

std::optional<Measured> paper_wtop(const SweepRow &r)
{
  const double bo = r.bond_number ? r.bond_number->value : 0.0;
  return bo > 1.0 ? r.W_mid_m : r.Wtop_m;
}

std::vector<PaperRow> parse_paper_table_csv(std::istream &in, const std::string &source_name)
{
  std::vector<PaperRow> rows;
  std::vector<std::size_t> index;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    const auto cells = split_csv(line);
    if (index.empty()) {
      for (const char *c : kColumns) {
        const auto it = std::find(cells.begin(), cells.end(), c);
        if (it == cells.end())
          throw std::runtime_error(fmt::format("{}: no column '{}' in the header", source_name, c));
        index.push_back(static_cast<std::size_t>(it - cells.begin()));
      }
      continue;
    }
    double v[std::size(kColumns)];
    for (std::size_t k = 0; k < std::size(kColumns); ++k) {
      const std::string cell = index[k] < cells.size() ? cells[index[k]] : "";
      char *end = nullptr;
      v[k] = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0')
        throw std::runtime_error(fmt::format("{}:{}: {} = '{}' is not a number", source_name,
                                             number, kColumns[k], cell));
    }
    rows.push_back({v[0], v[1], {v[2], v[3]}, {v[4], v[5]}, v[6], v[7], v[8], v[9], v[10], v[11]});
  }
  if (index.empty()) throw std::runtime_error(fmt::format("{}: no header", source_name));
  return rows;
}

std::vector<PaperRow> read_paper_table_csv(const std::filesystem::path &path)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", path.string()));
  return parse_paper_table_csv(in, path.string());
}

const PaperRow *paper_row_of(const std::vector<PaperRow> &paper, double kc_N_per_m)
{
  const auto p = std::find_if(paper.begin(), paper.end(), [&](const PaperRow &x) {
    return std::abs(x.kc_N_per_m - kc_N_per_m) < 1e-9;
  });
  return p == paper.end() ? nullptr : &*p;
}

std::vector<SweepRow> fitted_as_paper(const std::vector<SweepRow> &ours,
                                      const std::vector<PaperRow> &paper)
{
  std::vector<SweepRow> out;
  for (const auto &r : ours) {
    const PaperRow *p = paper_row_of(paper, r.kc_N_per_m);
    const bool same = !p || (p->zmin_over_H == r.zmin_over_H && p->zmax_over_H == r.zmax_over_H);
    out.push_back(same ? r : refit_sweep_row(r, p->zmin_over_H, p->zmax_over_H));
  }
  return out;
}

std::string side_by_side_markdown(const std::vector<SweepRow> &ours,
                                  const std::vector<PaperRow> &paper,
                                  const std::vector<SweepRow> &as_paper)
{
  std::vector<SweepRow> rows = ours;
  std::sort(rows.begin(), rows.end(),
            [](const SweepRow &a, const SweepRow &b) { return a.kc_N_per_m < b.kc_N_per_m; });
  std::string s = "| kc (N/m) | | Bo | A1 | A2 | beta | z/H range | Wtop (mm) | gamma |\n"
                  "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto &r : rows) {
    s += fmt::format("| {:g} | ours | {} | {} | {} | {} | {:g}-{:g} | {} | {} |\n", r.kc_N_per_m,
                     r.bond_number ? pm(r.bond_number) : r.bond_status, pm(r.A1), pm(r.A2),
                     r.beta ? pm(r.beta) : r.unger_status, r.zmin_over_H, r.zmax_over_H,
                     pm(paper_wtop(r), 1e3), r.gamma ? pm(r.gamma) : r.ries_status);
    for (const auto &f : as_paper)
      if (f.source == r.source &&
          (f.zmin_over_H != r.zmin_over_H || f.zmax_over_H != r.zmax_over_H))
        s += fmt::format("| | ours, the paper's z/H range | | | | {} | {:g}-{:g} | {} | {} |\n",
                         f.beta ? pm(f.beta) : f.unger_status, f.zmin_over_H, f.zmax_over_H,
                         pm(paper_wtop(f), 1e3), f.gamma ? pm(f.gamma) : f.ries_status);
    const PaperRow *p = paper_row_of(paper, r.kc_N_per_m);
    if (!p) {
      s += "| | paper | — | — | — | — | — | — | — |\n";
      continue;
    }
    s += fmt::format(
        "| | paper | {:g} | {:g} ± {:g} | {:g} ± {:g} | {:g} | {:g}-{:g} | {:g} | {:g} |\n", p->Bo,
        p->A1.value, p->A1.error, p->A2.value, p->A2.error, p->beta, p->zmin_over_H, p->zmax_over_H,
        1e3 * p->Wtop_m, p->gamma);
  }
  return s;
}

double paper_width(const PaperRow &p, double z_over_H)
{
  const auto shape = [&](double x) { return std::pow(1.0 - (1.0 - x) * (1.0 - x), p.gamma); };
  const double Wtop = p.Bo > 1.0 ? p.Wtop_m / shape(kPaperWidthHeight) : p.Wtop_m;
  return Wtop * shape(z_over_H);
}

std::string height_response_side_by_side(const std::vector<SweepRow> &ours,
                                         const std::vector<PaperRow> &paper)
{
  if (ours.size() < 2) return {};
  std::vector<const SweepRow *> sorted;
  for (const auto &r : ours) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(), [](const SweepRow *a, const SweepRow *b) {
    return a->kc_N_per_m < b->kc_N_per_m;
  });
  const SweepRow &lo = *sorted.front();
  const PaperRow *p_lo = paper_row_of(paper, lo.kc_N_per_m);
  const auto levels = response_levels();
  std::string widths = "| z/H |", shifts = "| z/H |", rule = "|---|";
  std::vector<std::vector<HeightResponse>> responses;
  std::vector<const PaperRow *> p_his;
  for (auto it = sorted.begin() + 1; it != sorted.end(); ++it) {
    const SweepRow &hi = **it;
    widths += fmt::format(" W(kc {:g}) / W(kc {:g}) |", hi.kc_N_per_m, lo.kc_N_per_m);
    shifts += fmt::format(" Rc(kc {:g}) - Rc(kc {:g}) (mm) |", hi.kc_N_per_m, lo.kc_N_per_m);
    rule += "---|";
    responses.push_back(height_response(lo, hi, levels));
    p_his.push_back(p_lo ? paper_row_of(paper, hi.kc_N_per_m) : nullptr);
  }
  widths += "\n" + rule + "\n";
  shifts += "\n" + rule + "\n";
  for (std::size_t k = 0; k < levels.size(); ++k) {
    widths += fmt::format("| {:.1f} |", levels[k]);
    shifts += fmt::format("| {:.1f} |", levels[k]);
    for (std::size_t c = 0; c < responses.size(); ++c) {
      const HeightResponse &r = responses[c][k];
      std::string cell = width_ratio_cell(r);
      // the paper's ratio of the same two kc where it fitted both (its z/H ranges)
      if (const PaperRow *p_hi = p_his[c]; p_hi && r.z_over_H >= p_hi->zmin_over_H - 1e-9 &&
                                           r.z_over_H <= p_hi->zmax_over_H + 1e-9 &&
                                           r.z_over_H <= p_lo->zmax_over_H + 1e-9)
        cell += fmt::format(" (paper {:.3f})",
                            paper_width(*p_hi, r.z_over_H) / paper_width(*p_lo, r.z_over_H));
      widths += " " + cell + " |";
      shifts += " " + centre_shift_cell_mm(r) + " |";
    }
    widths += "\n";
    shifts += "\n";
  }
  return widths + "\n" + shifts;
}

const char *to_string(ClaimVerdict::Verdict v)
{
  switch (v) {
  case ClaimVerdict::Verdict::holds:
    return "holds";
  case ClaimVerdict::Verdict::fails:
    return "fails";
  case ClaimVerdict::Verdict::unresolved:
    return "unresolved";
  case ClaimVerdict::Verdict::not_tested:
    return "not tested";
  }
  return "?";
}

ClaimVerdict amplitudes_claim(const std::vector<std::pair<double, double>> &a1_a2,
                              const std::string &over)
{
  ClaimVerdict c{"A1 = A2 = 0.5 at every Bo", ClaimVerdict::Verdict::not_tested,
                 "no " + over + " with fitted amplitudes"};
  if (a1_a2.empty()) return c;
  double worst = 0.0;
  for (const auto &[a1, a2] : a1_a2)
    worst = std::max({worst, std::abs(a1 - 0.5), std::abs(a2 - 0.5)});
  c.verdict = worst <= 0.02 ? ClaimVerdict::Verdict::holds : ClaimVerdict::Verdict::fails;
  c.evidence = fmt::format("A1 and A2 at most {:.3f} from 0.5 over {} {} (tolerance 0.02)", worst,
                           a1_a2.size(), over);
  return c;
}

ClaimVerdict mean_force_claim(const std::vector<double> &ratios, const std::string &over)
{
  ClaimVerdict c{"<f> does not depend on kc", ClaimVerdict::Verdict::not_tested,
                 "needs force statistics of two " + over + " or more"};
  if (ratios.size() < 2) return c;
  double mean = 0.0;
  for (const double x : ratios) mean += x / static_cast<double>(ratios.size());
  double worst = 0.0;
  for (const double x : ratios) worst = std::max(worst, std::abs(x / mean - 1.0));
  c.verdict = worst <= 0.05 ? ClaimVerdict::Verdict::holds : ClaimVerdict::Verdict::fails;
  c.evidence = fmt::format("<f>/<f>_Shaebani {:.3f} on average over {} {}, at most {:.1f} % "
                           "from it (tolerance 5 %)",
                           mean, ratios.size(), over, 100.0 * worst);
  return c;
}

std::vector<ClaimVerdict> judge_claims(const std::vector<SweepRow> &ours,
                                       const std::vector<PaperRow> &paper)
{
  // the paper's own change between its Bo = 0 row and its highest, for the evidence
  const PaperRow *p0 = nullptr, *p1 = nullptr;
  for (const auto &p : paper) {
    if (p.Bo == 0.0) p0 = &p;
    if (!p1 || p.Bo > p1->Bo) p1 = &p;
  }
  const bool quote = p0 && p1 && p1 != p0;
  auto paper_says = [&](const std::string &what) { return quote ? " (paper " + what + ")" : ""; };
  using V = ClaimVerdict::Verdict;
  std::vector<const SweepRow *> rows;
  for (const auto &r : ours) rows.push_back(&r);
  auto bo = [](const SweepRow *r) { return r->bond_number ? r->bond_number->value : 0.0; };
  std::sort(rows.begin(), rows.end(),
            [&](const SweepRow *a, const SweepRow *b) { return bo(a) < bo(b); });
  std::vector<ClaimVerdict> out;

  {
    std::vector<std::pair<double, double>> amplitudes;
    for (const auto *r : rows)
      if (r->A1 && r->A2) amplitudes.emplace_back(r->A1->value, r->A2->value);
    out.push_back(amplitudes_claim(amplitudes, "rows"));
  }

  const SweepRow *zero = rows.empty() || bo(rows.front()) != 0.0 ? nullptr : rows.front();
  const SweepRow *top = rows.empty() || bo(rows.back()) <= 1.0 ? nullptr : rows.back();

  {
    ClaimVerdict c{"below Bo = 1 the band does not depend on cohesion", V::not_tested, ""};
    std::vector<const SweepRow *> weak;
    for (const auto *r : rows)
      if (r != zero && bo(r) > 0.0 && bo(r) < 1.0) weak.push_back(r);
    if (!zero || weak.empty()) {
      c.evidence = "needs the Bo = 0 row and one with 0 < Bo < 1";
    } else {
      double worst = 0.0;
      std::string what;
      auto check = [&](const std::optional<Measured> &a, const std::optional<Measured> &b,
                       const char *name, double bo_r) {
        if (!a || !b) return;
        const double z = std::abs(a->value - b->value) / std::hypot(a->error, b->error);
        if (z > worst) {
          worst = z;
          what = fmt::format("{} at Bo = {:.2f}", name, bo_r);
        }
      };
      for (const auto *r : weak) {
        check(r->beta, zero->beta, "beta", bo(r));
        check(r->Wtop_m, zero->Wtop_m, "Wtop", bo(r));
        check(r->W_top_m, zero->W_top_m, "W at the top", bo(r));
      }
      c.verdict = worst <= 2.0 ? V::holds : V::fails;
      c.evidence = fmt::format("{} rows with 0 < Bo < 1; largest difference from Bo = 0 {:.1f} "
                               "combined fit errors ({}; the fit errors leave out the "
                               "run-to-run scatter)",
                               weak.size(), worst, what);
    }
    out.push_back(c);
  }

  auto need_ends = [&](ClaimVerdict &c) {
    if (zero && top) return true;
    c.evidence = "needs the Bo = 0 row and one above Bo = 1";
    return false;
  };
  {
    ClaimVerdict c{"above Bo = 1 the band is wider", V::not_tested, ""};
    if (need_ends(c) && top->W_mid_m && zero->Wtop_m) {
      const double ratio = top->W_mid_m->value / zero->Wtop_m->value;
      const double err = ratio * std::hypot(top->W_mid_m->error / top->W_mid_m->value,
                                            zero->Wtop_m->error / zero->Wtop_m->value);
      c.verdict = ratio - 2.0 * err > 1.0 ? V::holds : V::fails;
      c.evidence = fmt::format(
          "W at z/H = 0.6 at Bo = {:.2f} over Wtop at Bo = 0: {:.3f} ± {:.3f}{}", bo(top), ratio,
          err,
          quote ? paper_says(fmt::format("{:.3f} at Bo = {:g}", p1->Wtop_m / p0->Wtop_m, p1->Bo))
                : "");
    } else if (zero && top) {
      c.evidence = "no W at z/H = 0.6 or no Ries Wtop";
    }
    out.push_back(c);
  }
  {
    ClaimVerdict c{"above Bo = 1 the band lies further inward", V::not_tested, ""};
    if (need_ends(c) && top->Rc_top_m && zero->Rc_top_m) {
      const double shift = top->Rc_top_m->value - zero->Rc_top_m->value;
      const double err = std::hypot(top->Rc_top_m->error, zero->Rc_top_m->error);
      c.verdict = shift + 2.0 * err < 0.0 ? V::holds : V::fails;
      c.evidence = fmt::format("Rc at the top moves by {:+.2f} ± {:.2f} mm from Bo = 0 to {:.2f}",
                               1e3 * shift, 1e3 * err, bo(top));
    }
    out.push_back(c);
  }
  {
    ClaimVerdict c{"above Bo = 1 beta falls and gamma rises", V::not_tested, ""};
    if (need_ends(c) && top->beta && zero->beta && top->gamma && zero->gamma) {
      const double db = top->beta->value - zero->beta->value;
      const double eb = std::hypot(top->beta->error, zero->beta->error);
      const double dg = top->gamma->value - zero->gamma->value;
      const double eg = std::hypot(top->gamma->error, zero->gamma->error);
      c.verdict = db + 2.0 * eb < 0.0 && dg - 2.0 * eg > 0.0 ? V::holds : V::fails;
      c.evidence = fmt::format(
          "from Bo = 0 to {:.2f}: beta {:+.3f} ± {:.3f}, gamma {:+.3f} ± "
          "{:.3f}{}",
          bo(top), db, eb, dg, eg,
          quote ? paper_says(fmt::format("{:+.3f}, {:+.3f} at Bo = {:g}", p1->beta - p0->beta,
                                         p1->gamma - p0->gamma, p1->Bo))
                : "");
    }
    out.push_back(c);
  }
  {
    std::vector<double> ratios;
    for (const auto *r : rows)
      if (r->force_layers > 0) ratios.push_back(r->force_ratio_to_shaebani);
    out.push_back(mean_force_claim(ratios, "rows"));
  }

  // the force tails of the paper's text: its values below Bo = 1, both falling above
  {
    ClaimVerdict c{fmt::format("below Bo = 1 the force tail has alpha = {:g} ± {:g} and f0 = "
                               "{:g} ± {:g}",
                               PaperTail::alpha, PaperTail::alpha_tolerance, PaperTail::f0,
                               PaperTail::f0_tolerance),
                   V::not_tested, "no row below Bo = 1 with a tail fit"};
    // outside the paper's tolerance by more than two fit errors
    auto off = [](const Measured &m, double target, double tol) {
      return std::abs(m.value - target) - 2.0 * m.error > tol;
    };
    std::string rows_text;
    bool any_off = false;
    for (const auto *r : rows) {
      if (bo(r) >= 1.0 || !r->tail_alpha || !r->tail_f0) continue;
      any_off = any_off || off(*r->tail_alpha, PaperTail::alpha, PaperTail::alpha_tolerance) ||
                off(*r->tail_f0, PaperTail::f0, PaperTail::f0_tolerance);
      rows_text += fmt::format("{}Bo {:.2f}: alpha {:.3f} ± {:.3f}, f0 {:.3f} ± {:.3f}",
                               rows_text.empty() ? "" : "; ", bo(r), r->tail_alpha->value,
                               r->tail_alpha->error, r->tail_f0->value, r->tail_f0->error);
    }
    if (!rows_text.empty()) {
      c.verdict = any_off ? V::fails : V::holds;
      c.evidence = rows_text + " (fit errors)";
    }
    out.push_back(c);
  }
  // f0 both ways: the paper does not say whether its <f> takes the attractive forces in
  auto tails_fall = [&](const std::optional<Measured> SweepRow::*f0, const char *unit) {
    ClaimVerdict c{fmt::format("above Bo = 1 the force tail's alpha and f0 fall, f* = {}", unit),
                   V::not_tested, ""};
    if (need_ends(c) && top->tail_alpha && zero->tail_alpha && top->*f0 && zero->*f0) {
      const double da = top->tail_alpha->value - zero->tail_alpha->value;
      const double ea = std::hypot(top->tail_alpha->error, zero->tail_alpha->error);
      const double df = (top->*f0)->value - (zero->*f0)->value;
      const double ef = std::hypot((top->*f0)->error, (zero->*f0)->error);
      c.verdict = da + 2.0 * ea < 0.0 && df + 2.0 * ef < 0.0 ? V::holds : V::fails;
      c.evidence = fmt::format("from Bo = 0 to {:.2f}: alpha {:+.3f} ± {:.3f}, f0 {:+.3f} ± {:.3f}",
                               bo(top), da, ea, df, ef);
    } else if (zero && top) {
      c.evidence = "no tail fit at Bo = 0 or at the highest Bo";
    }
    out.push_back(c);
  };
  tails_fall(&SweepRow::tail_f0, "f/<f>");
  tails_fall(&SweepRow::tail_f0_repulsive, "f/<f+>");
  return out;
}

std::string claims_markdown(const std::vector<ClaimVerdict> &claims)
{
  std::string s = "| the paper's claim | verdict | evidence |\n|---|---|---|\n";
  for (const auto &c : claims)
    s += fmt::format("| {} | {} | {} |\n", c.claim, to_string(c.verdict), c.evidence);
  return s;
}

} // namespace splitbottom
