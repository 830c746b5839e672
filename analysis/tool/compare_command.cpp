// `sbtool compare`: parameter variants against the scatter of independent reference runs.

#include "commands.hpp"
#include "snapshot_args.hpp"

#include "splitbottom/variant_comparison.hpp"

#include <fmt/format.h>

namespace sbtool {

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
  return cmd;
}

int run_compare(const CompareArgs &args)
{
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
  fmt::print("{}", md);
  if (!args.markdown_out.empty()) open_output_file(args.markdown_out) << md;
  if (!args.csv_out.empty()) open_output_file(args.csv_out) << splitbottom::comparison_csv(c);
  return exit_ok;
}

} // namespace sbtool
