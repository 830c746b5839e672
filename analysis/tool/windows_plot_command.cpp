// `sbtool windows-plot`: the approach to the steady state of several runs in one figure, from
// the CSV files of `sbtool windows --csv` (cheap to redraw; the windows are costly to measure).

#include "command_registry.hpp"
#include "gnuplot.hpp"
#include "window_series.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace sbtool {
namespace {

struct WindowsPlotArgs {
  std::vector<std::string> inputs; // [LABEL=]windows.csv
  std::string out;
  std::string gnuplot = "gnuplot";
  std::string keep_dir;
};

CLI::App *add_windows_plot_command(CLI::App &app, WindowsPlotArgs &args)
{
  auto *cmd = app.add_subcommand(
      "windows-plot", "Plot the approach to the steady state of runs side by side (Rc and W at "
                      "the top, beta and gamma, <delta>/delta^p_max per window), from `sbtool "
                      "windows --csv`");
  cmd->add_option("--in", args.inputs,
                  "[LABEL=]windows.csv, once per run (label: the CSV's folder name)")
      ->required();
  cmd->add_option("--out", args.out, "Output image (.png or .svg)")->required();
  cmd->add_option("--gnuplot", args.gnuplot, "gnuplot executable")->capture_default_str();
  cmd->add_option("--keep", args.keep_dir,
                  "Keep the generated gnuplot script and data in this directory");
  return cmd;
}

int run_windows_plot(const WindowsPlotArgs &args)
{
  std::string provenance = "sbtool windows-plot";
  for (const auto &in : args.inputs) provenance += " --in " + in;
  const auto job = checked_job(args.gnuplot, args.out, 1200, 860, provenance);
  std::vector<WindowSeries> runs;
  for (const auto &in : args.inputs) runs.push_back(read_windows_csv(in));

  WorkDir dir(args.keep_dir);
  // per run one data block (gnuplot `index`): the window's middle [rad], then the values in mm
  // and as numbers, NaN where a window could not be measured
  const fs::path data = dir.path() / "windows.dat";
  std::string titles;
  {
    auto out = open_file(data);
    out << "# angle[rad]  Rc_top[mm]  W_top[mm]  beta  gamma  <delta>/delta*\n";
    auto v = [](const std::optional<double> &x, double scale = 1.0) {
      return x ? fmt::format("{:.10g}", scale * *x) : std::string("NaN");
    };
    for (const auto &run : runs) {
      for (const auto &r : run.rows)
        out << fmt::format("{:.10g} {} {} {} {} {}\n", 0.5 * (r.from_rad + r.to_rad),
                           v(r.Rc_top_m, 1e3), v(r.W_top_m, 1e3), v(r.beta), v(r.gamma),
                           v(r.overlap_over_limit));
      out << "\n\n";
      titles += (titles.empty() ? "" : " ") + run.label;
    }
  }
  const std::string d = gp_quote(data.string());
  const auto n = runs.size() - 1;
  std::string s = fmt::format("titles = {}\nset datafile missing 'NaN'\n", gp_quote(titles));
  s += "set multiplot layout 2,2\nset xlabel 'rotation, window middle [rad]'\nset key top left\n";
  s += "set grid\nset style data linespoints\n";
  s += "set ylabel 'R_c at the top [mm]'\n";
  s += fmt::format("plot for [i=0:{}] {} index i using 1:2 pt 7 title word(titles, i+1)\n", n, d);
  s += "set ylabel 'W at the top [mm]'\n";
  s += fmt::format("plot for [i=0:{}] {} index i using 1:3 pt 7 title word(titles, i+1)\n", n, d);
  s += "set ylabel '{/Symbol b} (filled), {/Symbol g} (open)'\n";
  s += fmt::format("plot for [i=0:{0}] {1} index i using 1:4 pt 7 lc i+1 title word(titles, i+1), "
                   "for [i=0:{0}] {1} index i using 1:5 pt 6 lc i+1 notitle\n",
                   n, d);
  s += "set ylabel '<{/Symbol d}>/{/Symbol d}^p_{max}'\n";
  s += fmt::format("plot for [i=0:{}] {} index i using 1:6 pt 7 title word(titles, i+1)\n", n, d);
  s += "unset multiplot\n";
  run_gnuplot(job, dir, s);
  fmt::print("wrote {}\n", fs::absolute(args.out).string());
  return exit_ok;
}

const CommandRegistrar registrar{"windows-plot", add_windows_plot_command, run_windows_plot};

} // namespace

} // namespace sbtool
