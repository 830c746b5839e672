// `sbtool timing`: LAMMPS's loop timing of benchmark runs, side by side.

#include "command_registry.hpp"
#include "snapshot_args.hpp"

#include "splitbottom/core/median.hpp"
#include "splitbottom/io/loop_timing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sbtool {
namespace {

struct TimingArgs {
  std::vector<std::string> logs; // LABEL=FILE
  std::string section, reference, out;
  std::size_t run = 0;   // 0: the last run of each log
  bool all_runs = false; // every run of each log added up (combined_runs)
  bool breakdown = false;
};

using splitbottom::median;

struct Samples {
  std::vector<splitbottom::LoopTiming> runs;
  std::vector<double> core_us, wall_s;
};

CLI::App *add_timing_command(CLI::App &app, TimingArgs &args)
{
  auto *cmd = app.add_subcommand(
      "timing", "LAMMPS's loop timing of benchmark runs side by side: per label, the median over "
                "its logs of the core-microseconds per atom-step (of the loop or one section), "
                "against a reference label, and the wall-clock speed-up");
  cmd->add_option("--log", args.logs,
                  "LABEL=FILE: a log or screen output; a label given several times is several "
                  "rounds of one variant")
      ->required();
  cmd->add_option("--section", args.section,
                  "A section of LAMMPS's timing breakdown (Pair, Neigh, Comm, Modify, ...) "
                  "instead of the whole loop");
  cmd->add_option("--reference", args.reference,
                  "The label the others are set against "
                  "(default: the first)");
  cmd->add_option("--run", args.run, "Which run of each log: its index from 1, or 0 for the last")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--all-runs", args.all_runs,
                "Add up every run of each log, as one job (a fill: drop, settle, cut, settle) "
                "instead of one run of it")
      ->excludes(cmd->get_option("--run"));
  cmd->add_flag("--breakdown", args.breakdown,
                "Also give each label's sections in core-microseconds per atom-step and as shares "
                "of the loop");
  cmd->add_option("--out", args.out, "Also write the table(s) to this file");
  return cmd;
}

int run_timing(const TimingArgs &args)
{
  std::vector<std::string> order;
  std::map<std::string, Samples> by_label;
  for (const auto &spec : args.logs) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::runtime_error(fmt::format("--log {}: give LABEL=FILE", spec));
    const std::string label = spec.substr(0, eq), file = spec.substr(eq + 1);
    const auto timings = splitbottom::read_loop_timings(file);
    if (timings.empty()) throw std::runtime_error(fmt::format("{}: no Loop time line", file));
    if (args.run > timings.size())
      throw std::runtime_error(
          fmt::format("{}: --run {}, but the file has {} runs", file, args.run, timings.size()));
    const auto t = args.all_runs   ? splitbottom::combined_runs(timings)
                   : args.run == 0 ? timings.back()
                                   : timings[args.run - 1];
    const auto core = t.core_us_per_atom_step(args.section);
    if (!core)
      throw std::runtime_error(
          fmt::format("{}: no section '{}' in the timing breakdown", file, args.section));
    if (!by_label.count(label)) order.push_back(label);
    auto &s = by_label[label];
    s.runs.push_back(t);
    s.core_us.push_back(*core);
    s.wall_s.push_back(args.section.empty() ? t.loop_s : *t.section_s(args.section));
  }
  const std::string reference = args.reference.empty() ? order.front() : args.reference;
  if (!by_label.count(reference))
    throw std::runtime_error(fmt::format("--reference {}: no such label", reference));
  const double ref_core = median(by_label[reference].core_us),
               ref_wall = median(by_label[reference].wall_s);

  const std::string what = args.section.empty() ? "loop" : args.section;
  std::string text = fmt::format(
      "# {} time: median over rounds; core-us/atom-step = ranks x wall / (atoms x steps); "
      "vs_ref = that over {}'s; speed-up = {}'s wall time over this one's\n",
      what, reference, reference);
  text += fmt::format("{:<22} {:>5} {:>9} {:>11} {:>13} {:>8} {:>9}   {}\n", "label", "ranks",
                      "atoms", "steps", "core-us/a-s", "vs_ref", "speed-up", "samples");
  for (const auto &label : order) {
    const auto &s = by_label[label];
    const double core = median(s.core_us), wall = median(s.wall_s);
    std::string samples;
    for (const double c : s.core_us) samples += fmt::format("{:.4g} ", c);
    text += fmt::format("{:<22} {:>5} {:>9} {:>11} {:>13.4g} {:>8.3f} {:>9.3f}   {}\n", label,
                        s.runs.front().procs, s.runs.front().atoms, s.runs.front().steps, core,
                        core / ref_core, ref_wall / wall, samples);
  }
  if (args.breakdown) {
    text += "\n# sections: median core-us/atom-step (share of the loop)\n";
    text += fmt::format("{:<22}", "label");
    const auto &first = by_label[order.front()].runs.front().sections_s;
    for (const auto &[name, t] : first) text += fmt::format(" {:>15}", name);
    text += "\n";
    for (const auto &label : order) {
      const auto &s = by_label[label];
      text += fmt::format("{:<22}", label);
      std::vector<double> loop;
      for (const auto &r : s.runs) loop.push_back(*r.core_us_per_atom_step());
      const double total = median(loop);
      for (const auto &[name, t] : first) {
        std::vector<double> v;
        for (const auto &r : s.runs)
          if (const auto c = r.core_us_per_atom_step(name)) v.push_back(*c);
        text += v.empty()
                    ? fmt::format(" {:>15}", "-")
                    : fmt::format(" {:>8.3g} ({:>3.0f}%)", median(v), 100.0 * median(v) / total);
      }
      text += "\n";
    }
  }
  fmt::print("{}", text);
  if (!args.out.empty()) open_output_file(args.out) << text;
  return exit_ok;
}

const CommandRegistrar registrar{"timing", add_timing_command, run_timing};

} // namespace

} // namespace sbtool
