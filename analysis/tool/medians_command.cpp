// `sbtool medians`: samples of one measure per label (rounds of a benchmark), side by side.

#include "command_registry.hpp"
#include "number_text.hpp"
#include "snapshot_args.hpp"

#include "splitbottom/core/median.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sbtool {
namespace {

struct MediansArgs {
  std::vector<std::string> samples; // LABEL=VALUE
  std::string reference, out;
  std::string measure = "value";
};

CLI::App *add_medians_command(CLI::App &app, MediansArgs &args)
{
  auto *cmd = app.add_subcommand(
      "medians", "Samples of one measure side by side (a benchmark's rounds): per label, the "
                 "median of its samples and that over the reference label's");
  cmd->add_option("--sample", args.samples,
                  "LABEL=VALUE: one sample (split at the last '='); a label given several times is "
                  "several rounds of one variant; labels are listed in the order they first appear")
      ->required();
  cmd->add_option("--reference", args.reference,
                  "The label the others are set against (default: the first)");
  cmd->add_option("--measure", args.measure, "The measure's name and unit, for the header")
      ->capture_default_str();
  cmd->add_option("--out", args.out, "Also write the table to this file");
  return cmd;
}

int run_medians(const MediansArgs &args)
{
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> by_label;
  for (const auto &spec : args.samples) {
    const auto eq = spec.rfind('='); // a label may hold '=' ("w = 1 a")
    if (eq == std::string::npos || eq == 0)
      throw std::runtime_error(fmt::format("--sample {}: give LABEL=VALUE", spec));
    const std::string label = spec.substr(0, eq), text = spec.substr(eq + 1);
    const auto v = parse_finite(text);
    if (!v) throw std::runtime_error(fmt::format("--sample {}: '{}' is not a number", spec, text));
    if (!by_label.count(label)) order.push_back(label);
    by_label[label].push_back(*v);
  }
  const std::string reference = args.reference.empty() ? order.front() : args.reference;
  if (!by_label.count(reference))
    throw std::runtime_error(fmt::format("--reference {}: no such label", reference));
  const double ref = splitbottom::median(by_label[reference]);
  if (ref == 0.0)
    throw std::runtime_error(fmt::format("--reference {}: its median is 0", reference));

  std::size_t width = 5;
  for (const auto &label : order) width = std::max(width, label.size());
  std::string text =
      fmt::format("# {}: median over rounds; vs_ref = that over {}'s\n", args.measure, reference);
  text += fmt::format("{:<{}} {:>12} {:>8}   {}\n", "label", width, "median", "vs_ref", "samples");
  for (const auto &label : order) {
    const auto &s = by_label[label];
    const double m = splitbottom::median(s);
    std::string samples;
    for (const double v : s) samples += fmt::format("{:.4g} ", v);
    text += fmt::format("{:<{}} {:>12.4g} {:>8.3f}   {}\n", label, width, m, m / ref, samples);
  }
  fmt::print("{}", text);
  if (!args.out.empty()) open_output_file(args.out) << text;
  return exit_ok;
}

const CommandRegistrar registrar{"medians", add_medians_command, run_medians};

} // namespace

} // namespace sbtool
