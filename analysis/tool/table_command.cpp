#include "commands.hpp"
#include "gnuplot.hpp"

#include "splitbottom/sweep_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace sbtool {
namespace {

// Writes the four panels of a sweep: (Rs - Rc)/d and W/d at the top against Bo (the paper's
// Fig. 5), Rc(z)/d and W(z)/d for every kc (its Fig. 6). Returns the gnuplot commands.
std::string write_sweep_plot(const std::vector<splitbottom::SweepRow> &rows, const fs::path &dir)
{
  const fs::path top = dir / "top.dat";
  {
    auto out = open_file(top);
    out << "# Bo Bo_err (Rs-Rc)/d err W/d err kc\n";
    for (const auto &r : rows) {
      if (!r.bond_number || !r.Rc_top_m || !(r.mean_diameter_m > 0.0)) continue;
      const double d = r.mean_diameter_m;
      out << fmt::format("{} {} {} {} {} {} {}\n", r.bond_number->value, r.bond_number->error,
                         (r.Rs_m - r.Rc_top_m->value) / d, r.Rc_top_m->error / d,
                         r.W_top_m->value / d, r.W_top_m->error / d, r.kc_N_per_m);
    }
  }
  const fs::path heights = dir / "rows.dat";
  std::string titles;
  std::size_t blocks = 0;
  {
    auto out = open_file(heights);
    for (const auto &r : rows) {
      if (r.rows.empty() || !(r.mean_diameter_m > 0.0)) continue;
      const double d = r.mean_diameter_m;
      for (const auto &p : r.rows)
        out << fmt::format("{} {} {} {} {}\n", p.z_over_H, (r.Rs_m - p.Rc_m.value) / d,
                           p.Rc_m.error / d, p.W_m.value / d, p.W_m.error / d);
      out << "\n\n";
      titles += r.bond_number ? fmt::format("Bo={:.2f} ", r.bond_number->value)
                              : fmt::format("kc={:g} ", r.kc_N_per_m);
      ++blocks;
    }
  }
  if (blocks == 0)
    throw std::runtime_error("no run has both a fitted row and a mean grain size: nothing to plot");
  std::string s = fmt::format("titles = {}\n", gp_quote(titles));
  s += "set multiplot layout 2,2\nset key top left\nset xlabel 'Bo'\n";
  s += "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"; // Bo = 0 off the axis
  s += "set ylabel '(R_s - R_c)/<d> at the top'\n";
  s += fmt::format("plot {} using 1:3:2:4 with xyerrorbars pt 7 notitle\n", gp_quote(top.string()));
  s += "set ylabel 'W/<d> at the top'\n";
  s += fmt::format("plot {} using 1:5:2:6 with xyerrorbars pt 7 notitle\n", gp_quote(top.string()));
  s += "set offsets 0, 0, 0, 0\n";
  s += "set xlabel 'z/H'\nset ylabel '(R_s - R_c)/<d>'\nset key top left font ',9'\n";
  s += fmt::format("plot for [i=0:{}] {} index i using 1:2:3 with yerrorbars pt 7 ps 0.6 title "
                   "word(titles, i+1)\n",
                   blocks - 1, gp_quote(heights.string()));
  s += "set ylabel 'W/<d>'\n";
  s += fmt::format("plot for [i=0:{}] {} index i using 1:4:5 with yerrorbars pt 7 ps 0.6 title "
                   "word(titles, i+1)\n",
                   blocks - 1, gp_quote(heights.string()));
  s += "unset multiplot\n";
  return s;
}

} // namespace

CLI::App *add_table_command(CLI::App &app, TableArgs &args)
{
  auto *cmd = app.add_subcommand(
      "table", "Collect the analysis folders of a cohesion sweep into the paper's Table I (Bo, "
               "A1, A2, H, beta, z/H range, Wtop, gamma) and plot the band against Bo and z/H");
  cmd->add_option("--in", args.folders,
                  "Analysis folders, each with fit.json, bond.json and scene.env")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--markdown", args.markdown_out, "Write the table as markdown");
  cmd->add_option("--csv", args.csv_out, "Write the table as CSV");
  cmd->add_option("--plot", args.plot_out,
                  "Plot (Rs - Rc)/d and W/d at the top against Bo, and Rc(z), W(z) (.png or .svg)");
  cmd->add_option("--gnuplot", args.gnuplot, "gnuplot executable")->capture_default_str();
  return cmd;
}

int run_table(const TableArgs &args)
{
  GnuplotJob job;
  if (!args.plot_out.empty()) {
    job.gnuplot = args.gnuplot;
    job.out = args.plot_out;
    job.width_px = 1200;
    job.height_px = 900;
    job.provenance = "sbtool table";
    check_gnuplot(job);
  }
  std::vector<splitbottom::SweepRow> rows;
  for (const auto &f : args.folders) rows.push_back(splitbottom::read_sweep_row(f));
  auto markdown = splitbottom::sweep_table_markdown(rows);
  // only when some run has force statistics: more than the two header lines
  if (const auto forces = splitbottom::force_table_markdown(rows);
      std::count(forces.begin(), forces.end(), '\n') > 2)
    markdown += "\nForce statistics inside the band (layers above the lowest):\n\n" + forces;
  fmt::print("{}", markdown);
  if (!args.markdown_out.empty()) open_file(args.markdown_out) << markdown;
  if (!args.csv_out.empty()) open_file(args.csv_out) << splitbottom::sweep_table_csv(rows);
  if (!args.plot_out.empty()) {
    auto sorted = rows;
    std::sort(sorted.begin(), sorted.end(),
              [](const auto &a, const auto &b) { return a.kc_N_per_m < b.kc_N_per_m; });
    WorkDir dir("");
    run_gnuplot(job, dir, write_sweep_plot(sorted, dir.path()));
    fmt::print("wrote {}\n", fs::absolute(args.plot_out).string());
  }
  bool all_ok = true;
  for (const auto &r : rows) all_ok = all_ok && r.beta && r.gamma && r.bond_number;
  if (!all_ok) {
    fmt::print(stderr, "sbtool table: a fit or a Bond number failed for some run (see the "
                       "table's status entries)\n");
    return exit_fit_failed;
  }
  return exit_ok;
}

} // namespace sbtool
