// `sbtool compare`: parameter variants against the scatter of independent reference runs.

#include "command_registry.hpp"
#include "gnuplot.hpp"
#include "snapshot_args.hpp"

#include "splitbottom/study/packing_table.hpp"
#include "splitbottom/study/variant_comparison.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sbtool {
namespace {

struct CompareArgs {
  std::vector<std::string> references, variants;
  std::vector<std::string> paired; // VARIANT=REFERENCE, folder names
  std::vector<std::string> nulls;  // paired stems that should change nothing
  std::vector<double> kcs;         // the kc compared [N/m]; empty: the first reference's
  std::string markdown_out, csv_out;
  std::string paper_csv, side_by_side_out; // Table I over the references, the paper's next to it
  std::string effects_plot_out, gnuplot = "gnuplot";
};

namespace fs = std::filesystem;

// Table I over the references and the claims, then the same with every packing's laws fitted over
// the paper's z/H range of each kc where that differs from ours.
std::string table_over_packings(const splitbottom::PackingTable &t,
                                const std::vector<splitbottom::VariantMeasures> &references,
                                const std::vector<splitbottom::PaperRow> &paper,
                                const std::vector<double> &kcs)
{
  std::string s =
      splitbottom::packing_table_markdown(t, paper) +
      "\nThe paper's claims, judged on the 95 % confidence interval over packings:\n\n" +
      splitbottom::claims_markdown(splitbottom::judge_claims_over_packings(t, paper));
  auto as_paper = references;
  bool refitted = false;
  for (auto &v : as_paper) {
    auto rows = splitbottom::fitted_as_paper(v.rows, paper);
    for (std::size_t i = 0; i < rows.size(); ++i)
      refitted = refitted || rows[i].zmin_over_H != v.rows[i].zmin_over_H ||
                 rows[i].zmax_over_H != v.rows[i].zmax_over_H;
    v.rows = std::move(rows);
  }
  if (!refitted) return s;
  const auto tp = splitbottom::tabulate_packings(as_paper, kcs);
  return s +
         "\nThe same with every packing's laws fitted over the paper's z/H range of each kc:\n\n" +
         splitbottom::packing_table_markdown(tp, paper) + "\n" +
         splitbottom::claims_markdown(splitbottom::judge_claims_over_packings(tp, paper));
}

// The effect of cohesion against Bo, ours (mean and 95 % interval over packings) and the paper's
// (its rows against its Bo = 0 row): the width ratio in the paper's convention, the centre's shift,
// and the changes of beta and gamma.
std::string write_effects_plot(const splitbottom::PackingTable &t,
                               const std::vector<splitbottom::PaperRow> &paper, const fs::path &dir)
{
  if (t.effects.empty())
    throw std::runtime_error("sbtool compare --effects-plot: no kc above the lowest that a "
                             "packing ran with it: nothing to plot");
  const fs::path ours = dir / "ours.dat", theirs = dir / "paper.dat";
  {
    auto out = open_file(ours);
    // y error bars: the 95 % interval the claims are judged on; x: Bo's standard error
    using splitbottom::confidence_half_width;
    out << "# kc Bo Bo_se ratio ci95 shift_mm ci95 dbeta ci95 dgamma ci95 packings\n";
    for (const auto &e : t.effects)
      out << fmt::format("{} {} {} {} {} {} {} {} {} {} {} {}\n", e.kc_N_per_m, e.Bo.mean,
                         splitbottom::standard_error(e.Bo), e.paper_width_ratio.mean,
                         confidence_half_width(e.paper_width_ratio), 1e3 * e.centre_shift_m.mean,
                         1e3 * confidence_half_width(e.centre_shift_m), e.beta_change.mean,
                         confidence_half_width(e.beta_change), e.gamma_change.mean,
                         confidence_half_width(e.gamma_change), e.width_ratio.n);
  }
  {
    auto out = open_file(theirs);
    out << "# Bo ratio dbeta dgamma\n";
    if (const auto *p0 = splitbottom::paper_row_of(paper, t.kc_lo))
      for (const auto &p : paper)
        out << fmt::format("{} {} {} {}\n", p.Bo, p.Wtop_m / p0->Wtop_m, p.beta - p0->beta,
                           p.gamma - p0->gamma);
  }
  const auto o = gp_quote(ours.string()), q = gp_quote(theirs.string());
  std::string s = "set multiplot layout 2,2\nset key top left\nset xlabel 'Bo'\n";
  s += "set xrange [-0.25:*]\nset offsets 0, graph 0.05, graph 0.1, graph 0.1\n";
  auto panel = [&](const std::string &ylabel, int col, int paper_col, const char *level) {
    std::string p = fmt::format("set ylabel {}\n", gp_quote(ylabel));
    p += fmt::format("plot {} with lines dt 2 lc 'gray' notitle, ", level);
    p += fmt::format("{} using 2:{}:3:{} with xyerrorbars pt 7 lc 'blue' title 'ours (mean, 95 % "
                     "interval over packings)'",
                     o, col, col + 1);
    if (paper_col > 0)
      p +=
          fmt::format(", {} using 1:{} with linespoints pt 6 lc 'red' title 'paper'", q, paper_col);
    return p + "\n";
  };
  s += panel("Wtop / Wtop(Bo = 0) (the paper's convention)", 4, 2, "1");
  s += panel("R_c shift at the top [mm]", 6, 0, "0");
  s += panel("beta - beta(Bo = 0)", 8, 3, "0");
  s += panel("gamma - gamma(Bo = 0)", 10, 4, "0");
  return s + "unset multiplot\n";
}

CLI::App *add_compare_command(CLI::App &app, CompareArgs &args)
{
  auto *cmd = app.add_subcommand(
      "compare", "Variants of a parameter set against the scatter of independent reference runs: "
                 "beta, gamma, Wtop, Rc and W at the top per kc, and the change of W and Rc "
                 "between the lowest and the highest kc the references share, at the top and per "
                 "height");
  cmd->add_option("--reference", args.references,
                  "A reference variant: a folder with kc<kc>/ analysis folders "
                  "(studies/analyse-run); two or more, independent packings of one set")
      ->required();
  cmd->add_option("--in", args.variants, "A variant to compare (the same layout)");
  cmd->add_option("--paired", args.paired,
                  "VARIANT=REFERENCE (folder names): a variant on its reference run's packing; "
                  "adds the differences, pooled over pairs whose variants differ only in a "
                  "trailing -s<seed>");
  cmd->add_option("--null", args.nulls,
                  "A paired variant (its stem) that should change nothing, e.g. a converged time "
                  "step: the rms of such differences is the scatter between realizations of one "
                  "packing, and every paired difference is also given in its units");
  cmd->add_option("--kc", args.kcs,
                  "The kc [N/m] to compare (default: every kc of the first reference); the "
                  "response is taken between the lowest and the highest of them")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--markdown", args.markdown_out, "Write the table as markdown");
  cmd->add_option("--csv", args.csv_out, "Write the table as CSV");
  auto *paper = cmd->add_option("--paper", args.paper_csv,
                                "The paper's Table I as CSV (studies/paper/table1.csv), for "
                                "--side-by-side");
  cmd->add_option("--side-by-side", args.side_by_side_out,
                  "Write Table I over the references (every kc any of them ran, or --kc) next to "
                  "the paper's, the effect of cohesion within each packing, and the paper's "
                  "claims judged on it at the 95 % confidence interval over packings (markdown)")
      ->needs(paper);
  cmd->add_option(
         "--effects-plot", args.effects_plot_out,
         "Plot the effect of cohesion within each packing against Bo, ours (mean and 95 % "
         "interval over packings) and the paper's: Wtop ratio, centre shift, beta and gamma "
         "changes (.png or .svg)")
      ->needs(paper);
  cmd->add_option("--gnuplot", args.gnuplot, "gnuplot executable")->capture_default_str();
  return cmd;
}

int run_compare(const CompareArgs &args)
{
  // gnuplot and the format are checked before anything is read or written
  const auto job =
      checked_job(args.gnuplot, args.effects_plot_out, 1300, 1000, "sbtool compare --effects-plot");
  if (!args.paper_csv.empty() && args.side_by_side_out.empty() && args.effects_plot_out.empty())
    throw std::invalid_argument("--paper is read for --side-by-side FILE or --effects-plot FILE");
  const auto paper = args.paper_csv.empty() ? std::vector<splitbottom::PaperRow>{}
                                            : splitbottom::read_paper_table_csv(args.paper_csv);
  std::vector<splitbottom::VariantMeasures> references, variants;
  for (const auto &f : args.references) references.push_back(splitbottom::read_variant(f));
  for (const auto &f : args.variants) variants.push_back(splitbottom::read_variant(f));
  const auto c = splitbottom::compare_variants(references, variants, args.kcs);
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto &p : args.paired) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == p.size())
      throw std::invalid_argument(fmt::format("--paired '{}': want VARIANT=REFERENCE", p));
    pairs.emplace_back(p.substr(0, eq), p.substr(eq + 1));
  }
  std::string md = splitbottom::comparison_markdown(c);
  if (const auto heights = splitbottom::height_response_markdown(c); !heights.empty())
    md += fmt::format("\nThe response per height, kc = {:g} against kc = {:g} N/m:\n\n", c.kc_hi,
                      c.kc_lo) +
          heights;
  if (!args.nulls.empty() && pairs.empty()) throw std::invalid_argument("--null needs --paired");
  if (!pairs.empty()) {
    const auto groups = splitbottom::paired_differences(c, pairs);
    md += "\n" +
          splitbottom::paired_markdown(c, groups, splitbottom::null_scatter(groups, args.nulls));
  }
  // everything is computed before anything is written
  std::string side;
  std::optional<splitbottom::PackingTable> table;
  if (!args.side_by_side_out.empty() || !args.effects_plot_out.empty())
    table = splitbottom::tabulate_packings(references, args.kcs);
  if (!args.side_by_side_out.empty())
    side = table_over_packings(*table, references, paper, args.kcs);
  fmt::print("{}", md);
  if (!args.markdown_out.empty()) open_output_file(args.markdown_out) << md;
  if (!args.csv_out.empty()) open_output_file(args.csv_out) << splitbottom::comparison_csv(c);
  if (!side.empty()) open_output_file(args.side_by_side_out) << side;
  if (!job.out.empty()) {
    WorkDir dir("");
    run_gnuplot(job, dir, write_effects_plot(*table, paper, dir.path()));
    fmt::print("wrote {}\n", fs::absolute(job.out).string());
  }
  return exit_ok;
}

const CommandRegistrar registrar{"compare", add_compare_command, run_compare};

} // namespace

} // namespace sbtool
