#include "command_registry.hpp"
#include "gnuplot.hpp"

#include "splitbottom/io/profile_io.hpp"
#include "splitbottom/study/paper_table.hpp"
#include "splitbottom/study/sweep_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace sbtool {
namespace {

struct TableArgs {
  std::vector<std::string> folders;
  std::string markdown_out, csv_out, plot_out, force_plot_out;
  std::string paper_csv, side_by_side_out; // the paper's Table I, and ours next to it
  std::string gnuplot = "gnuplot";
};

// Writes the four panels of a sweep: (Rs - Rc)/d and W/d at the top against Bo (the paper's
// Fig. 5), Rc(z)/d and W(z)/d for every kc (its Fig. 6). Returns the gnuplot commands.
// The paper's top-surface profiles: omega(r) of each run's highest fitted row against r/<d>
// (from the folder's profile.csv, when it is there) with its erf fit.
std::string top_profile_panel(const std::vector<splitbottom::SweepRow> &rows, const fs::path &dir)
{
  const fs::path points = dir / "top_profile.dat";
  std::string plot, titles;
  std::size_t k = 0;
  {
    auto out = open_file(points);
    for (const auto &r : rows) {
      if (!r.A1 || !r.A2 || !r.Rc_top_m || !r.W_top_m || !(r.mean_diameter_m > 0.0)) continue;
      const double d = r.mean_diameter_m,
                   z = r.base_height_m + r.top_z_over_H * (r.H_m - r.base_height_m);
      const fs::path csv = fs::path(r.source) / "profile.csv";
      if (fs::exists(csv)) {
        const auto profile = splitbottom::read_profile_csv(csv);
        double best = 1e300;
        for (const auto &p : profile) best = std::min(best, std::abs(p.z_m - z));
        for (const auto &p : profile)
          if (std::abs(p.z_m - z) <= best + 1e-12)
            out << fmt::format("{} {} {}\n", p.r_m / d, p.omega, p.sigma);
      }
      out << "\n\n";
      const std::string label = r.bond_number ? fmt::format("Bo={:.2f}", r.bond_number->value)
                                              : fmt::format("kc={:g}", r.kc_N_per_m);
      plot += fmt::format("{}{} index {} using 1:2:3 with yerrorbars pt 7 ps 0.4 lc {} title '{}', "
                          "{} + {} * erf((x * {} - {}) / {}) with lines lc {} notitle",
                          k ? ", " : "", gp_quote(points.string()), k, k + 1, label, r.A1->value,
                          r.A2->value, d, r.Rc_top_m->value, r.W_top_m->value, k + 1);
      ++k;
    }
  }
  if (k == 0) return {};
  return "set xlabel 'r/<d>'\nset ylabel '{/Symbol w} at the top (highest fitted row)'\n"
         "set key bottom right font ',8'\nset yrange [-0.1:1.1]\nplot " +
         plot + "\nset yrange [*:*]\n";
}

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
  s += "set multiplot layout 2,3\nset key top left\nset xlabel 'Bo'\n";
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
  s += top_profile_panel(rows, dir);
  s += "unset multiplot\n";
  return s;
}

// The paper's force figures over a sweep: Bond numbers against kc (its Fig. 3), <f> against p
// with Shaebani's prediction (Fig. 10), <f_pos>, |<f_neg>| (Fig. 11), the attractive fraction
// (Fig. 12), <delta>/delta^p_max (Fig. 13) against p, and the PDFs of f/<f> of the lowest and
// the highest kc in the middle layer with their tail fits (Fig. 14).
// The paper's eigen-direction figures and its tail parameters against Bo: <f_dir> - <f> against
// p per run (compressive filled, tensile open, neutral crosses; the layers above the lowest),
// alpha and f0 against Bo, and the direction PDFs of the most cohesive run's middle layer.
std::string direction_panels(const std::vector<splitbottom::SweepRow> &rows, const fs::path &dir,
                             const std::string &titles)
{
  const fs::path dirs = dir / "directions.dat", tails = dir / "tails.dat",
                 dpdf = dir / "direction_pdf.dat";
  std::size_t blocks = 0;
  const splitbottom::SweepRow *last = nullptr;
  {
    auto d = open_file(dirs);
    for (const auto &r : rows) {
      if (r.layers.empty()) continue;
      // the layers above the lowest, as in the table's summary (the lowest touches the bottom)
      for (std::size_t i = 1; i < r.layers.size(); ++i)
        if (const auto &x = r.layers[i];
            x.directions[0].n_contacts + x.directions[1].n_contacts > 0)
          d << fmt::format("{} {} {} {}\n", x.pressure_Pa, x.directions[0].relative_mean_force_N,
                           x.directions[1].relative_mean_force_N,
                           x.directions[2].relative_mean_force_N);
      d << "\n\n";
      ++blocks;
      last = &r;
    }
    auto t = open_file(tails);
    for (const auto &r : rows)
      if (r.bond_number && r.tail_alpha && r.tail_f0)
        t << fmt::format("{} {} {} {} {}\n", r.bond_number->value, r.tail_alpha->value,
                         r.tail_alpha->error, r.tail_f0->value, r.tail_f0->error);
    auto p = open_file(dpdf);
    if (last) {
      const auto &x = last->layers[last->layers.size() / 2];
      for (const auto &k : x.directions) {
        for (std::size_t i = 0; i < k.pdf_f.size(); ++i)
          if (k.pdf_density[i] > 0.0) p << fmt::format("{} {}\n", k.pdf_f[i], k.pdf_density[i]);
        p << "\n\n";
      }
      for (std::size_t i = 0; i < x.pdf_f.size(); ++i)
        if (x.pdf_density[i] > 0.0) p << fmt::format("{} {}\n", x.pdf_f[i], x.pdf_density[i]);
    }
  }
  std::string s = "set xlabel 'p [Pa]'\nset ylabel '<f_{dir}> - <f> [N]'\n";
  s += fmt::format("plot for [i=0:{0}] {1} index i using 1:2 with points pt 7 ps 0.7 lc i+1 title "
                   "word({2}, i+1), for [i=0:{0}] {1} index i using 1:3 with points pt 6 ps 0.7 "
                   "lc i+1 notitle, for [i=0:{0}] {1} index i using 1:4 with points pt 2 ps 0.7 "
                   "lc i+1 notitle, 0 with lines lc black notitle\n",
                   blocks - 1, gp_quote(dirs.string()), gp_quote(titles));
  s += "set xlabel 'Bo'\nset ylabel 'tail parameter'\nset key top right\nset yrange [1:1.8]\n";
  s += fmt::format("plot {0} using 1:2:3 with yerrorbars pt 7 title '{{/Symbol a}}', {0} using "
                   "1:4:5 with yerrorbars pt 5 title 'f_0', 1.6 with lines dt 2 lc 1 title "
                   "'paper {{/Symbol a}}', 1.4 with lines dt 2 lc 2 title 'paper f_0'\n",
                   gp_quote(tails.string()));
  s += "set yrange [*:*]\n";
  const std::string label = last && last->bond_number
                                ? fmt::format("Bo={:.2f}", last->bond_number->value)
                            : last ? fmt::format("kc={:g}", last->kc_N_per_m)
                                   : std::string("?");
  s += "set logscale y\nset xlabel 'f/<f>'\nset ylabel 'P(f/<f>)'\n";
  s += fmt::format("plot {0} index 0 with linespoints pt 7 ps 0.5 title 'compressive, {1}', {0} "
                   "index 1 with linespoints pt 6 ps 0.5 title 'tensile', {0} index 2 with "
                   "linespoints pt 2 ps 0.5 title 'neutral', {0} index 3 with lines dt 2 lc black "
                   "title 'all'\nunset logscale y\n",
                   gp_quote(dpdf.string()), label);
  return s;
}

std::string write_force_plot(const std::vector<splitbottom::SweepRow> &rows, const fs::path &dir)
{
  const fs::path bond = dir / "bond.dat", layers = dir / "layers.dat", pdf = dir / "pdf.dat";
  std::string titles;
  std::size_t blocks = 0;
  {
    auto b = open_file(bond);
    b << "# kc Bo Bo_err Bo_s_l Bo_a_l\n";
    for (const auto &r : rows)
      if (r.bond_number)
        b << fmt::format("{} {} {} {} {}\n", r.kc_N_per_m, r.bond_number->value,
                         r.bond_number->error, r.mean_simulation_local_bond,
                         r.mean_analytical_local_bond);
    auto l = open_file(layers);
    for (const auto &r : rows) {
      if (r.layers.empty()) continue;
      for (const auto &x : r.layers)
        l << fmt::format("{} {} {} {} {} {} {}\n", x.pressure_Pa, x.mean_force_N,
                         x.shaebani_mean_force_N, x.mean_positive_force_N, -x.mean_negative_force_N,
                         x.fraction_attractive, x.mean_overlap_over_plastic_limit);
      l << "\n\n";
      titles += r.bond_number ? fmt::format("Bo={:.2f} ", r.bond_number->value)
                              : fmt::format("kc={:g} ", r.kc_N_per_m);
      ++blocks;
    }
  }
  if (blocks == 0) throw std::runtime_error("no run has force statistics (forces.json)");
  // PDFs: the first and the last run with layers, middle layer
  std::vector<const splitbottom::SweepRow *> ends;
  for (const auto &r : rows)
    if (!r.layers.empty()) ends.push_back(&r);
  if (ends.size() > 1) ends.erase(ends.begin() + 1, ends.end() - 1);
  std::string pdf_plot = "plot ";
  {
    auto p = open_file(pdf);
    std::size_t k = 0;
    for (const auto *r : ends) {
      const auto &x = r->layers[r->layers.size() / 2];
      for (std::size_t i = 0; i < x.pdf_f.size(); ++i)
        if (x.pdf_density[i] > 0.0)
          p << fmt::format("{} {} {}\n", x.pdf_f[i], x.pdf_density[i], x.pdf_error[i]);
      p << "\n\n";
      const std::string label = r->bond_number ? fmt::format("Bo={:.2f}", r->bond_number->value)
                                               : fmt::format("kc={:g}", r->kc_N_per_m);
      pdf_plot +=
          fmt::format("{}{} index {} using 1:2:3 with yerrorbars pt 7 ps 0.5 lc {} title "
                      "'{}, p = {:.0f} Pa'",
                      k ? ", " : "", gp_quote(pdf.string()), k, k + 1, label, x.pressure_Pa);
      if (x.tail_alpha && x.tail_f0)
        pdf_plot += fmt::format(", x >= 1 ? exp({}) * exp(-(x / {})**{}) : 1/0 with lines lw 2 lc "
                                "{} title 'tail: {{/Symbol a}} = {:.2f}, f_0 = {:.2f}'",
                                x.tail_log_A, x.tail_f0->value, x.tail_alpha->value, k + 1,
                                x.tail_alpha->value, x.tail_f0->value);
      ++k;
    }
  }
  const auto each = [&](const std::string &using_, const std::string &style) {
    return fmt::format("plot for [i=0:{}] {} index i using {} {} title word(titles, i+1)",
                       blocks - 1, gp_quote(layers.string()), using_, style);
  };
  std::string s = fmt::format("titles = {}\n", gp_quote(titles));
  s += "set multiplot layout 3,3\nset key top left font ',8'\nset format y '%g'\n";
  s += "set logscale y\nset xlabel 'k_c [N/m]'\nset ylabel 'Bond number'\n";
  // a log axis needs a positive value (a sweep of kc = 0 alone has none)
  const bool any_bond = std::any_of(rows.begin(), rows.end(), [](const auto &r) {
    return r.bond_number && r.bond_number->value > 0.0;
  });
  s += any_bond
           ? fmt::format("plot {0} using 1:($2 > 0 ? $2 : 1/0) with linespoints pt 7 title 'Bo "
                         "(global)', {0} using 1:($4 > 0 ? $4 : 1/0) with linespoints pt 9 title "
                         "'<Bo^s_l>', {0} using 1:($5 > 0 ? $5 : 1/0) with linespoints pt 5 title "
                         "'<Bo^a_l>'\n",
                         gp_quote(bond.string()))
           : "unset logscale y\n" + gp_empty_panel("no positive Bond number (kc = 0 only)");
  s += "unset logscale y\nset xlabel 'p [Pa]'\nset ylabel '<f> [N]'\n";
  s += each("1:2", "with points pt 7 ps 0.7") +
       fmt::format(", {} using 1:3 with lines lc black dt 2 title 'Shaebani'\n",
                   gp_quote(layers.string()));
  s += "set logscale y\nset ylabel '<f_{pos}>, |<f_{neg}>| [N]'\n";
  s += each("1:4", "with points pt 7 ps 0.7") + ", " +
       fmt::format("for [i=0:{}] {} index i using 1:($5 > 0 ? $5 : 1/0) with points pt 6 ps 0.7 "
                   "notitle\n",
                   blocks - 1, gp_quote(layers.string()));
  s += "unset logscale y\nset ylabel 'attractive fraction'\n";
  s += each("1:6", "with linespoints pt 7 ps 0.7") + "\n";
  s += "set ylabel '<{/Symbol d}>/{/Symbol d}^p_{max}'\n";
  s += each("1:7", "with linespoints pt 7 ps 0.7") + "\n";
  s += "set logscale y\nset xlabel 'f/<f>'\nset ylabel 'P(f/<f>)'\nset key top right\n";
  s += pdf_plot + "\n";
  s += "unset logscale y\n" + direction_panels(rows, dir, titles);
  s += "unset multiplot\n";
  return s;
}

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
  cmd->add_option("--force-plot", args.force_plot_out,
                  "Plot the force statistics of the sweep: Bond numbers against kc, <f> with "
                  "Shaebani's prediction, <f_pos>, <f_neg>, the attractive fraction and "
                  "<delta>/delta^p_max against p, force PDFs, <f_dir> - <f> per eigen-direction "
                  "against p, alpha and f0 against Bo, direction PDFs (.png or .svg)");
  auto *paper = cmd->add_option("--paper", args.paper_csv,
                                "The paper's Table I as CSV (studies/paper/table1.csv): with "
                                "--side-by-side, its rows next to ours and its claims judged");
  cmd->add_option("--side-by-side", args.side_by_side_out,
                  "Write Table I side by side and the verdict on each claim (markdown)")
      ->needs(paper);
  cmd->add_option("--gnuplot", args.gnuplot, "gnuplot executable")->capture_default_str();
  return cmd;
}

int run_table(const TableArgs &args)
{
  // gnuplot and the formats are checked before anything is read or written
  const auto sweep_job = checked_job(args.gnuplot, args.plot_out, 1500, 900, "sbtool table --plot");
  const auto force_job =
      checked_job(args.gnuplot, args.force_plot_out, 1500, 1300, "sbtool table --force-plot");

  if (!args.paper_csv.empty() && args.side_by_side_out.empty())
    throw std::invalid_argument("--paper is read for --side-by-side FILE");
  const auto paper = args.paper_csv.empty() ? std::vector<splitbottom::PaperRow>{}
                                            : splitbottom::read_paper_table_csv(args.paper_csv);
  std::vector<splitbottom::SweepRow> rows;
  for (const auto &f : args.folders) rows.push_back(splitbottom::read_sweep_row(f));
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto &a, const auto &b) { return a.kc_N_per_m < b.kc_N_per_m; });
  auto markdown = splitbottom::sweep_table_markdown(rows);
  // only when some run has force statistics: more than the two header lines
  if (const auto forces = splitbottom::force_table_markdown(rows);
      std::count(forces.begin(), forces.end(), '\n') > 2)
    markdown += "\nForce statistics inside the band (layers above the lowest):\n\n" + forces;
  fmt::print("{}", markdown);
  if (!args.markdown_out.empty()) open_file(args.markdown_out) << markdown;
  if (!args.csv_out.empty()) open_file(args.csv_out) << splitbottom::sweep_table_csv(rows);
  if (!args.side_by_side_out.empty()) {
    // the laws also over the paper's z/H range of each kc, where it differs from ours
    const auto as_paper = splitbottom::fitted_as_paper(rows, paper);
    auto side = open_file(args.side_by_side_out);
    side << "Table I, ours and the paper's (Wtop: Ries' law below Bo = 1, W at z/H = 0.6 above, "
            "as the paper takes it):\n\n"
         << splitbottom::side_by_side_markdown(rows, paper, as_paper) << "\nThe paper's claims:\n\n"
         << splitbottom::claims_markdown(splitbottom::judge_claims(rows, paper));
    const bool refitted =
        !std::equal(rows.begin(), rows.end(), as_paper.begin(), [](const auto &a, const auto &b) {
          return a.zmin_over_H == b.zmin_over_H && a.zmax_over_H == b.zmax_over_H;
        });
    if (refitted)
      side << "\nThe same claims with the laws of every row fitted over the paper's z/H range of "
              "its kc:\n\n"
           << splitbottom::claims_markdown(splitbottom::judge_claims(as_paper, paper));
    if (const auto heights = splitbottom::height_response_side_by_side(rows, paper);
        !heights.empty())
      side << "\nWhere in height cohesion widens the band and moves it, every kc against the "
              "lowest: ours from the erf rows, the paper's from the Ries laws of its rows (where "
              "it has both and fitted them):\n\n"
           << heights;
  }
  for (const auto *job : {&force_job, &sweep_job}) {
    if (job->out.empty()) continue;
    WorkDir dir("");
    run_gnuplot(*job, dir,
                job == &force_job ? write_force_plot(rows, dir.path())
                                  : write_sweep_plot(rows, dir.path()));
    fmt::print("wrote {}\n", fs::absolute(job->out).string());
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

const CommandRegistrar registrar{"table", add_table_command, run_table};

} // namespace

} // namespace sbtool
