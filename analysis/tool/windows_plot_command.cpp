// `sbtool windows-plot`: the approach to the steady state of several runs in one figure, from
// the CSV files of `sbtool windows --csv` (cheap to redraw; the windows are costly to measure).

#include "commands.hpp"
#include "gnuplot.hpp"
#include "number_text.hpp"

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

struct WindowRow {
  double from_rad = 0.0, to_rad = 0.0;
  std::optional<double> Rc_top_m, W_top_m, beta, gamma, overlap_over_limit;
};

struct WindowSeries {
  std::string label; // LABEL= of --in, or the CSV's folder name
  std::vector<WindowRow> rows;
};

// One CSV of `sbtool windows --csv`: nine numeric fields (empty: not measured), then the status,
// which may hold commas and is not needed here.
WindowSeries read_windows_csv(const std::string &spec)
{
  WindowSeries series;
  std::string path = spec;
  if (const auto eq = spec.find('='); eq != std::string::npos) {
    series.label = spec.substr(0, eq);
    path = spec.substr(eq + 1);
  }
  if (series.label.empty()) series.label = fs::absolute(path).parent_path().filename().string();
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", path));
  std::string line;
  if (!std::getline(in, line) || line != kWindowsCsvHeader)
    throw std::runtime_error(fmt::format(
        "{}:1: not a CSV of `sbtool windows --csv` (its header is '{}')", path, kWindowsCsvHeader));
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (fields.size() < 9) {
      const auto comma = line.find(',', start);
      if (comma == std::string::npos) break;
      fields.push_back(line.substr(start, comma - start));
      start = comma + 1;
    }
    if (fields.size() < 9)
      throw std::runtime_error(
          fmt::format("{}:{}: {} fields before the status, not 9", path, number, fields.size()));
    auto number_at = [&](std::size_t k) -> std::optional<double> {
      if (fields[k].empty()) return std::nullopt;
      const auto v = parse_finite(fields[k]);
      if (!v)
        throw std::runtime_error(
            fmt::format("{}:{}: field {} = '{}' is not a number", path, number, k + 1, fields[k]));
      return v;
    };
    WindowRow row;
    const auto from = number_at(0), to = number_at(1);
    if (!from || !to || !(*to > *from))
      throw std::runtime_error(fmt::format("{}:{}: the window [{}, {}] is not an interval", path,
                                           number, fields[0], fields[1]));
    row.from_rad = *from;
    row.to_rad = *to;
    row.Rc_top_m = number_at(3);
    row.W_top_m = number_at(4);
    row.beta = number_at(5);
    row.gamma = number_at(6);
    row.overlap_over_limit = number_at(7);
    series.rows.push_back(row);
  }
  if (series.rows.empty()) throw std::runtime_error(fmt::format("{}: no windows", path));
  return series;
}

} // namespace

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

} // namespace sbtool
