#include "splitbottom/study/variant_comparison.hpp"

#include "splitbottom/study/paper_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splitbottom {
namespace {

namespace fs = std::filesystem;

std::optional<double> value_of(const std::optional<Measured> &m)
{
  if (!m) return std::nullopt;
  return m->value;
}

// The measures of one kc row, in the order of measure_suffixes.
const char *const kMeasures[] = {"beta", "gamma", "Wtop", "Rc_top", "W_top", "W_0.6"};

std::optional<double> measure(const SweepRow &r, std::size_t k)
{
  switch (k) {
  case 0:
    return value_of(r.beta);
  case 1:
    return value_of(r.gamma);
  case 2:
    return value_of(r.Wtop_m);
  case 3:
    return value_of(r.Rc_top_m);
  case 4:
    return value_of(r.W_top_m);
  default:
    return value_of(r.W_mid_m);
  }
}

std::string number(std::optional<double> v, const std::string &name)
{
  if (!v) return "—";
  // lengths in mm
  const bool length = name.find("Wtop") == 0 || name.find("Rc_top") == 0 ||
                      name.find("W_top@") == 0 || name.find("W_0.6@") == 0 ||
                      name == "Rc_top shift";
  return length ? fmt::format("{:.2f}", 1e3 * *v) : fmt::format("{:.3f}", *v);
}

} // namespace

VariantMeasures read_variant(const fs::path &folder)
{
  VariantMeasures v;
  v.name = folder.filename().string();
  if (v.name.empty()) v.name = folder.parent_path().filename().string();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw std::runtime_error(fmt::format("{}: not a folder", folder.string()));
  for (const auto &e : fs::directory_iterator(folder)) {
    const auto name = e.path().filename().string();
    if (e.is_directory() && name.rfind("kc", 0) == 0) v.rows.push_back(read_sweep_row(e.path()));
  }
  if (v.rows.empty())
    throw std::runtime_error(fmt::format("{}: no kc*/ analysis folder", folder.string()));
  std::sort(v.rows.begin(), v.rows.end(),
            [](const SweepRow &a, const SweepRow &b) { return a.kc_N_per_m < b.kc_N_per_m; });
  v.parameters = v.rows.front().parameters;
  v.base_height_m = v.rows.front().base_height_m;
  return v;
}

const SweepRow *row_of(const VariantMeasures &v, double kc)
{
  for (const auto &r : v.rows)
    if (r.kc_N_per_m == kc) return &r;
  return nullptr;
}

CohesionResponse cohesion_response(const SweepRow &lo, const SweepRow &hi)
{
  CohesionResponse r;
  if (lo.W_top_m && hi.W_top_m && lo.W_top_m->value > 0.0)
    r.width_ratio = hi.W_top_m->value / lo.W_top_m->value;
  if (lo.Rc_top_m && hi.Rc_top_m) r.centre_shift_m = hi.Rc_top_m->value - lo.Rc_top_m->value;
  if (lo.W_mid_m && hi.W_mid_m && lo.W_mid_m->value > 0.0)
    r.mid_width_ratio = hi.W_mid_m->value / lo.W_mid_m->value;
  if (const auto w = paper_wtop(hi); w && lo.Wtop_m && lo.Wtop_m->value > 0.0)
    r.paper_width_ratio = w->value / lo.Wtop_m->value;
  return r;
}

namespace {

// A markdown header: two label columns, then one per measure.
std::string table_header(const std::string &first, const std::string &second,
                         const std::vector<std::string> &measures)
{
  std::string s = "| " + first + " | " + second + " |", rule = "|---|---|";
  for (const auto &m : measures) {
    s += " " + m + " |";
    rule += "---|";
  }
  return s + "\n" + rule + "\n";
}

std::size_t index_of(const Comparison &c, const std::string &name, const char *what)
{
  for (std::size_t v = 0; v < c.variants.size(); ++v)
    if (c.variants[v].name == name) return v;
  throw std::invalid_argument(fmt::format("paired differences: no {} '{}'", what, name));
}

} // namespace

std::string variant_stem(const std::string &name)
{
  const auto dash = name.rfind("-s");
  if (dash == std::string::npos || dash + 2 == name.size()) return name;
  for (std::size_t i = dash + 2; i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return name;
  return name.substr(0, dash);
}

std::vector<PairedGroup>
paired_differences(const Comparison &c,
                   const std::vector<std::pair<std::string, std::string>> &pairs)
{
  std::vector<PairedGroup> groups;
  for (const auto &[variant, reference] : pairs) {
    index_of(c, variant, "variant");
    index_of(c, reference, "reference");
    const std::string stem = variant_stem(variant);
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const PairedGroup &x) { return x.stem == stem; });
    if (g == groups.end()) {
      groups.push_back({stem, {}, {}});
      g = std::prev(groups.end());
    }
    g->pairs.emplace_back(variant, reference);
  }
  for (auto &g : groups) {
    for (std::size_t m = 0; m < c.measure_names.size(); ++m) {
      std::vector<double> d;
      for (const auto &[variant, reference] : g.pairs) {
        const auto &x = c.values[index_of(c, variant, "variant")][m];
        const auto &y = c.values[index_of(c, reference, "reference")][m];
        if (x && y) d.push_back(*x - *y);
      }
      g.difference.push_back(scatter_of(d));
    }
  }
  return groups;
}

std::vector<Scatter> null_scatter(const std::vector<PairedGroup> &groups,
                                  const std::vector<std::string> &null_stems)
{
  std::vector<Scatter> out;

  for (const auto &stem : null_stems) {
    const auto g = std::find_if(groups.begin(), groups.end(),
                                [&](const PairedGroup &x) { return x.stem == stem; });
    if (g == groups.end())
      throw std::invalid_argument(fmt::format("null variant '{}': no paired group", stem));
    if (out.empty()) out.resize(g->difference.size());
    for (std::size_t m = 0; m < g->difference.size(); ++m) {
      const auto &d = g->difference[m];
      if (d.n == 0) continue;
      // the group's differences from its mean and sd: sum of squares = n mean^2 + (n-1) sd^2
      const double n = static_cast<double>(d.n);
      const double previous = out[m].sd * out[m].sd * static_cast<double>(out[m].n);
      out[m].n += d.n;
      out[m].sd = std::sqrt((previous + n * d.mean * d.mean + (n - 1.0) * d.sd * d.sd) /
                            static_cast<double>(out[m].n));
    }
  }

  return out;
}

std::string paired_markdown(const Comparison &c, const std::vector<PairedGroup> &groups,
                            const std::vector<Scatter> &nulls)
{
  std::string s = table_header("paired: variant - its reference run", "pairs", c.measure_names);
  if (!nulls.empty()) {
    s += "| realization scatter | rms of the null variants' differences (n) |";
    for (std::size_t m = 0; m < c.measure_names.size(); ++m)
      s += m < nulls.size() && nulls[m].n > 0
               ? fmt::format(" {} ({}) |", number(nulls[m].sd, c.measure_names[m]), nulls[m].n)
               : std::string(" — |");
    s += "\n";
  }
  for (const auto &g : groups) {
    std::string names;
    for (const auto &[variant, reference] : g.pairs)
      names += (names.empty() ? "" : ", ") + variant + " - " + reference;
    s += fmt::format("| {} | {} |", g.stem, names);
    for (std::size_t m = 0; m < c.measure_names.size(); ++m) {
      const auto &d = g.difference[m];
      const std::string &name = c.measure_names[m];
      if (d.n == 0) {
        s += " — |";
        continue;
      }
      std::string cell = number(d.mean, name);
      if (cell[0] != '-') cell = "+" + cell;
      if (d.n > 1) cell += fmt::format(" ± {} ({})", number(d.sd, name), d.n);
      // against the packing-to-packing scatter of the references
      const auto &r = c.reference[m];
      std::string against;
      if (r.n >= 2 && r.sd > 0.0) against = fmt::format("{:+.1f} sd", d.mean / r.sd);
      // and against the scatter between realizations of one packing
      if (m < nulls.size() && nulls[m].n > 0 && nulls[m].sd > 0.0)
        against +=
            (against.empty() ? "" : ", ") + fmt::format("{:+.1f} null", d.mean / nulls[m].sd);
      if (!against.empty()) cell += " [" + against + "]";
      s += " " + cell + " |";
    }
    s += "\n";
  }
  return s;
}

Comparison compare_variants(const std::vector<VariantMeasures> &references,
                            const std::vector<VariantMeasures> &others, std::vector<double> kcs)
{
  if (references.size() < 2)
    throw std::invalid_argument(fmt::format(
        "comparison: {} reference variant(s); the scatter needs two or more", references.size()));
  Comparison c;
  const auto &first = references.front();
  if (kcs.empty()) {
    for (const auto &r : first.rows) c.kcs.push_back(r.kc_N_per_m);
  } else {
    std::sort(kcs.begin(), kcs.end());
    kcs.erase(std::unique(kcs.begin(), kcs.end()), kcs.end());
    for (const double kc : kcs)
      if (!row_of(first, kc))
        throw std::invalid_argument(fmt::format(
            "comparison: kc = {:g} N/m: the first reference, {}, has no such run", kc, first.name));
    c.kcs = std::move(kcs);
    c.kcs_chosen = true;
  }
  c.kc_lo = c.kcs.front();
  c.kc_hi = c.kcs.back();
  for (const double kc : c.kcs)
    for (const char *m : kMeasures) c.measure_names.push_back(fmt::format("{}@kc{:g}", m, kc));
  c.measure_names.push_back("W_top ratio");
  c.measure_names.push_back("Rc_top shift");
  c.measure_names.push_back("W_0.6 ratio");
  c.measure_names.push_back("paper W ratio");
  c.n_reference = references.size();
  c.variants = references;
  c.variants.insert(c.variants.end(), others.begin(), others.end());
  c.levels = response_levels();
  for (const auto &v : c.variants) {
    std::vector<std::optional<double>> values;
    for (const double kc : c.kcs) {
      const SweepRow *r = row_of(v, kc);
      for (std::size_t k = 0; k < std::size(kMeasures); ++k)
        values.push_back(r ? measure(*r, k) : std::nullopt);
    }
    // the cohesion response, at the top and per height, between the comparison's two kc
    const SweepRow *lo = row_of(v, c.kc_lo), *hi = row_of(v, c.kc_hi);
    const bool pair = lo && hi && c.kc_hi > c.kc_lo;
    const auto response = pair ? cohesion_response(*lo, *hi) : CohesionResponse{};
    values.push_back(response.width_ratio);
    values.push_back(response.centre_shift_m);
    values.push_back(response.mid_width_ratio);
    values.push_back(response.paper_width_ratio);
    c.values.push_back(std::move(values));
    c.responses.push_back(pair ? height_response(*lo, *hi, c.levels)
                               : std::vector<HeightResponse>{});
  }
  for (std::size_t m = 0; m < c.measure_names.size(); ++m) {
    std::vector<double> xs;
    for (std::size_t v = 0; v < c.n_reference; ++v)
      if (const auto x = c.values[v][m]) xs.push_back(*x);
    c.reference.push_back(scatter_of(xs));
  }

  for (std::size_t l = 0; l < c.levels.size(); ++l) {
    std::vector<double> ratios, shifts;
    for (std::size_t v = 0; v < c.n_reference; ++v) {
      if (c.responses[v].empty()) continue;
      const auto &r = c.responses[v][l];
      if (r.width_ratio) ratios.push_back(*r.width_ratio);
      if (r.centre_shift_m) shifts.push_back(*r.centre_shift_m);
    }
    c.reference_width_ratio.push_back(scatter_of(ratios));
    c.reference_centre_shift_m.push_back(scatter_of(shifts));
  }
  return c;
}

std::string height_response_markdown(const Comparison &c)
{
  if (std::all_of(c.responses.begin(), c.responses.end(), [](const auto &r) { return r.empty(); }))
    return {};
  std::string s = "| z/H | W ratio, references (mean ± sd, n) | Rc shift, references (mm) |";
  std::string rule = "|---|---|---|";
  for (const auto &v : c.variants) {
    s += " " + v.name + ": W ratio / Rc shift (mm) |";
    rule += "---|";
  }
  s += "\n" + rule + "\n";
  auto spread = [](const Scatter &x, double unit, const char *format) {
    if (x.n == 0) return std::string("—");
    return fmt::format(fmt::runtime(format), unit * x.mean, unit * x.sd, x.n);
  };
  for (std::size_t l = 0; l < c.levels.size(); ++l) {
    s += fmt::format("| {:.1f} | {} | {} |", c.levels[l],
                     spread(c.reference_width_ratio[l], 1.0, "{:.3f} ± {:.3f} ({})"),
                     spread(c.reference_centre_shift_m[l], 1e3, "{:+.2f} ± {:.2f} ({})"));
    for (const auto &responses : c.responses) {
      if (responses.empty()) {
        s += " — |";
        continue;
      }
      const auto &r = responses[l];
      s += " " + width_ratio_cell(r) + " / " + centre_shift_cell_mm(r) + " |";
    }
    s += "\n";
  }
  return s;
}

std::string comparison_markdown(const Comparison &c)
{
  std::string s = table_header("variant", "set", c.measure_names);
  s += "| reference (mean ± sd, n) | |";
  for (std::size_t m = 0; m < c.measure_names.size(); ++m) {
    const auto &r = c.reference[m];
    s += r.n == 0 ? " — |"
                  : fmt::format(" {} ± {} ({}) |", number(r.mean, c.measure_names[m]),
                                number(r.sd, c.measure_names[m]), r.n);
  }
  s += "\n";
  for (std::size_t v = 0; v < c.variants.size(); ++v) {
    const auto &var = c.variants[v];
    // the analysis's base is as much a part of the set as the run's law
    const std::string base = var.base_height_m > 0.0
                                 ? fmt::format("z0 {:.2f} mm", 1e3 * var.base_height_m)
                                 : std::string("z0 floor");
    s += fmt::format("| {} | {} |", var.name,
                     var.parameters.empty() ? base : var.parameters + ", " + base);
    for (std::size_t m = 0; m < c.measure_names.size(); ++m) {
      const auto &x = c.values[v][m];
      const auto &r = c.reference[m];
      s += " " + number(x, c.measure_names[m]);
      // the others' distance from the reference mean, in reference standard deviations
      if (v >= c.n_reference && x && r.n >= 2 && r.sd > 0.0)
        s += fmt::format(" ({:+.1f} sd)", (*x - r.mean) / r.sd);
      s += " |";
    }
    s += "\n";
  }
  if (c.kc_hi > c.kc_lo)
    s += fmt::format("\nThe ratios and the shift: kc = {:g} against kc = {:g} N/m ({}) for "
                     "every variant.\n",
                     c.kc_hi, c.kc_lo,
                     c.kcs_chosen ? "the highest and lowest chosen"
                                  : "the first reference's highest and lowest");
  // the sd of two is itself uncertain by 1/sqrt(2(n - 1)) = 71 %: say so where it is read
  if (c.n_reference < 3)
    s += fmt::format("\nOnly {} references: their sd is itself uncertain by about {:.0f} %, so a "
                     "distance of a few such sd is no evidence of an effect; measure the scatter "
                     "with at least three independent packings.\n",
                     c.n_reference, 100.0 / std::sqrt(2.0 * (c.n_reference - 1.0)));
  return s;
}

std::string comparison_csv(const Comparison &c)
{
  std::string s = "variant,parameters,z0_m,reference";
  for (const auto &m : c.measure_names) s += "," + m;
  s += "\n";
  auto cell = [](const std::optional<double> &x) {
    return x ? fmt::format("{:.10g}", *x) : std::string();
  };
  for (const char *what : {"mean", "sd"}) {
    s += fmt::format("reference {},,,", what);
    for (const auto &r : c.reference)
      s += "," + (r.n == 0 ? std::string() : cell(what[0] == 'm' ? r.mean : r.sd));
    s += "\n";
  }
  for (std::size_t v = 0; v < c.variants.size(); ++v) {
    s += fmt::format("{},{},{:.6g},{}", c.variants[v].name, c.variants[v].parameters,
                     c.variants[v].base_height_m, v < c.n_reference ? "yes" : "no");
    for (const auto &x : c.values[v]) s += "," + cell(x);
    s += "\n";
  }
  return s;
}

} // namespace splitbottom
