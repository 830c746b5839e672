// `sbtool compare`: parameter variants against the scatter of independent reference runs.

#include "commands.hpp"
#include "snapshot_args.hpp"

#include "splitbottom/packing_table.hpp"
#include "splitbottom/variant_comparison.hpp"

#include <fmt/format.h>

namespace sbtool {
namespace {

// Table I over the references and the claims, then the same with every packing's laws fitted over
// the paper's z/H range of each kc where that differs from ours.
std::string table_over_packings(const std::vector<splitbottom::VariantMeasures> &references,
                                const std::vector<splitbottom::PaperRow> &paper,
                                const std::vector<double> &kcs)
{
  const auto t = splitbottom::tabulate_packings(references, kcs);
  std::string s = splitbottom::packing_table_markdown(t, paper) +
                  "\nThe paper's claims, judged at two standard errors over packings:\n\n" +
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

} // namespace

CLI::App *add_compare_command(CLI::App &app, CompareArgs &args)
{
  auto *cmd = app.add_subcommand(
      "compare", "Variants of a parameter set against the scatter of independent reference runs: "
                 "beta, gamma, Wtop, Rc and W at the top per kc, and the change of W and Rc "
                 "between the lowest and the highest kc the references share, at the top and per "
                 "height");
  cmd->add_option("--reference", args.references,
                  "A reference variant: a folder with kc<kc>/ analysis folders "
                  "(bench/analyse-run.sh); two or more, independent packings of one set")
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
                                "The paper's Table I as CSV (bench/paper/table1.csv), for "
                                "--side-by-side");
  cmd->add_option("--side-by-side", args.side_by_side_out,
                  "Write Table I over the references (every kc any of them ran, or --kc) next to "
                  "the paper's, the effect of cohesion within each packing, and the paper's "
                  "claims judged on it at two standard errors over packings (markdown)")
      ->needs(paper);
  return cmd;
}

int run_compare(const CompareArgs &args)
{
  if (!args.paper_csv.empty() && args.side_by_side_out.empty())
    throw std::invalid_argument("--paper is read for --side-by-side FILE");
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
  if (!args.side_by_side_out.empty()) side = table_over_packings(references, paper, args.kcs);
  fmt::print("{}", md);
  if (!args.markdown_out.empty()) open_output_file(args.markdown_out) << md;
  if (!args.csv_out.empty()) open_output_file(args.csv_out) << splitbottom::comparison_csv(c);
  if (!side.empty()) open_output_file(args.side_by_side_out) << side;
  return exit_ok;
}

} // namespace sbtool
