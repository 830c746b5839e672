// `sbtool accuracy`: cost against accuracy of variants of one run, against a reference analysis.

#include "command_registry.hpp"
#include "gnuplot.hpp"

#include "splitbottom/study/speed_accuracy.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace sbtool {
namespace {

struct AccuracyArgs {
  std::string reference;
  std::vector<std::string> variants;
  double transient_rad = 0.1;
  splitbottom::AccuracyTolerance tolerance;
  std::string csv_out, plot_out, title = "cost against accuracy";
  std::string gnuplot = "gnuplot";
};

// |difference| against the cost, one panel per measure, each point labelled with its variant;
// the tolerance as a dashed line where there is one.
std::string accuracy_plot(const splitbottom::SpeedAccuracyTable &t, const fs::path &dir,
                          const std::string &title)
{
  const fs::path data = dir / "accuracy.dat";
  {
    auto out = open_file(data);
    out << "# cost |d beta| |d gamma| |d shift/d| |d W/d| label (NaN: fit failed)\n";
    auto a = [](const std::optional<double> &v) { return v ? std::abs(*v) : NAN; };
    for (const auto &r : t.rows)
      out << fmt::format("{} {} {} {} {} {}\n", r.cost_core_seconds, a(r.d_beta), a(r.d_gamma),
                         a(r.d_shift_over_d), a(r.d_width_over_d), r.label);
  }
  const std::string file = gp_quote(data.string());
  std::string s =
      "set logscale x\nset grid\nset key off\nset xlabel 'cost of the shear [core s]'\n";
  s += fmt::format("set multiplot layout 2,2 title {}\n", gp_quote(title));
  const char *labels[] = {"|{/Symbol b} - {/Symbol b}_{ref}|", "|{/Symbol g} - {/Symbol g}_{ref}|",
                          "|{/Symbol D}(R_s - R_c)| / <d> at the top",
                          "|{/Symbol D}W| / <d> at the top"};
  const double tolerances[] = {t.tolerance.beta, t.tolerance.gamma, -1.0, -1.0};
  for (int k = 0; k < 4; ++k) {
    s += fmt::format("set ylabel {}\n", gp_quote(labels[k]));
    s += fmt::format("plot {} using 1:{}:6 with labels point pt 7 offset 0,1", file, k + 2);
    if (tolerances[k] >= 0.0) s += fmt::format(", {} with lines dt 2", tolerances[k]);
    s += "\n";
  }
  return s + "unset multiplot\n";
}

CLI::App *add_accuracy_command(CLI::App &app, AccuracyArgs &args)
{
  auto *cmd = app.add_subcommand(
      "accuracy", "Cost against accuracy: variants of one run (scale, time step, rate, averaging "
                  "window, coarse-graining) against a reference analysis, each charged the cost "
                  "of the run its averaging needed");
  cmd->add_option("--reference", args.reference,
                  "The reference analysis folder (scene.env, fields.json, fit.json, bond.json)")
      ->required();
  cmd->add_option("--in", args.variants, "An analysis folder of a variant (the same files)")
      ->required();
  cmd->add_option("--transient", args.transient_rad,
                  "Rotation before the averaging [rad]: a window of W rad needs a run of "
                  "transient + W")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--beta-tolerance", args.tolerance.beta, "Accepted |beta - beta_ref|")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--gamma-tolerance", args.tolerance.gamma, "Accepted |gamma - gamma_ref|")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--csv", args.csv_out, "Write the table as CSV");
  cmd->add_option("--plot", args.plot_out, "Plot each difference against the cost (.png or .svg)");
  cmd->add_option("--title", args.title, "Title of the plot");
  cmd->add_option("--gnuplot", args.gnuplot, "gnuplot executable")->capture_default_str();
  return cmd;
}

int run_accuracy(const AccuracyArgs &args)
{
  const auto job = checked_job(args.gnuplot, args.plot_out, 1200, 900, "sbtool accuracy --plot");
  const auto reference = splitbottom::read_sweep_row(args.reference);
  const double reference_cost =
      splitbottom::read_analysis_cost(args.reference, args.transient_rad).needed_core_seconds;
  std::vector<splitbottom::SweepRow> variants;
  std::vector<double> costs;
  for (const auto &f : args.variants) {
    variants.push_back(splitbottom::read_sweep_row(f));
    costs.push_back(splitbottom::read_analysis_cost(f, args.transient_rad).needed_core_seconds);
  }
  const auto table =
      splitbottom::speed_accuracy(reference, reference_cost, variants, costs, args.tolerance);
  fmt::print("{}", splitbottom::speed_accuracy_text(table));
  if (!args.csv_out.empty()) open_file(args.csv_out) << splitbottom::speed_accuracy_csv(table);
  if (!job.out.empty()) {
    WorkDir dir("");
    run_gnuplot(job, dir, accuracy_plot(table, dir.path(), args.title));
    fmt::print("wrote {}\n", fs::absolute(job.out).string());
  }
  for (const auto &r : table.rows)
    if (!r.beta || !r.gamma) return exit_fit_failed;
  return exit_ok;
}

const CommandRegistrar registrar{"accuracy", add_accuracy_command, run_accuracy};

} // namespace

} // namespace sbtool
