#include "command_registry.hpp"
#include "gnuplot.hpp"

#include "splitbottom/band/band_analysis.hpp"
#include "splitbottom/band/ries_fit.hpp"
#include "splitbottom/band/unger_fit.hpp"
#include "splitbottom/io/profile_io.hpp"
#include "splitbottom/reports/band_report.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace sbtool {
namespace {

struct PlotArgs {
  std::string profile;
  std::string out;
  std::string what = "bands";
  double H_m = 0.0;
  double Rs_m = 0.0;
  double base_height_m = 0.0; // z0, as `fit --base`
  double zmin_over_H = 0.1;
  double zmax_over_H = 1.0;
  std::string fit_json; // H, Rs, base and z/H range from `sbtool fit --json` instead
  std::string gnuplot = "gnuplot";
  std::string keep_dir;
};

// Writes the Rc(z) and W(z) data and fitted curves; returns the gnuplot plot commands.
std::string write_band_plot(const PlotArgs &args, const splitbottom::Profile &profile,
                            const fs::path &dir, bool &fit_ok)
{
  splitbottom::BandAnalysisOptions options;
  options.H_m = args.H_m;
  options.Rs_m = args.Rs_m;
  options.base_height_m = args.base_height_m;
  options.zmin_over_H = args.zmin_over_H;
  options.zmax_over_H = args.zmax_over_H;
  const auto a = splitbottom::analyse_band(profile, options);
  const double D = a.depth_m(); // the laws see z - z0 over the depth H - z0
  fit_ok = a.ok();
  if (a.rows_ok() == 0)
    throw std::runtime_error(
        fmt::format("{}: no height row could be fitted, nothing to plot", args.profile));

  // Lengths in mm: the band moves by millimetres, metres would hide it in tick labels.
  const fs::path bands = dir / "bands.dat";
  {
    auto out = open_file(bands);
    out << "# z/H  Rc[mm]  Rc_err[mm]  W[mm]  W_err[mm]\n";
    for (const auto &row : a.rows) {
      if (!row.erf.ok()) continue;
      out << fmt::format("{} {} {} {} {}\n", a.z_over_H(row.z_m), 1e3 * row.erf.value("Rc"),
                         1e3 * row.erf.error("Rc"), 1e3 * row.erf.value("W"),
                         1e3 * row.erf.error("W"));
    }
  }
  std::string rc_plot = fmt::format("plot {} using 1:2:3 with yerrorbars pt 7 ps 0.7 title 'erf "
                                    "fits'",
                                    gp_quote(bands.string()));
  std::string w_plot = fmt::format("plot {} using 1:4:5 with yerrorbars pt 7 ps 0.7 title 'erf "
                                   "fits'",
                                   gp_quote(bands.string()));
  if (a.unger.ok()) {
    const double beta = a.unger.value("beta");
    const fs::path curve = dir / "unger.dat";
    auto out = open_file(curve);
    for (int k = 0; k <= 200; ++k) {
      const double z = k * D / 200.0;
      if (const auto Rc = splitbottom::unger_band_centre(z, beta, D, a.Rs_m))
        out << fmt::format("{} {}\n", z / D, 1e3 * *Rc);
    }
    rc_plot += fmt::format(", {} using 1:2 with lines lw 2 title 'Unger, {{/Symbol b}} = {:.3f} "
                           "± {:.3f}'",
                           gp_quote(curve.string()), beta, a.unger.error("beta"));
  }
  if (a.ries.ok()) {
    const double Wtop = a.ries.value("Wtop"), gamma = a.ries.value("gamma");
    const fs::path curve = dir / "ries.dat";
    auto out = open_file(curve);
    for (int k = 1; k <= 200; ++k) {
      const double z = k * D / 200.0;
      out << fmt::format("{} {}\n", z / D, 1e3 * splitbottom::ries_width(z, Wtop, gamma, D));
    }
    w_plot += fmt::format(", {} using 1:2 with lines lw 2 title 'Ries, W_{{top}} = {:.2f} mm, "
                          "{{/Symbol g}} = {:.3f} ± {:.3f}'",
                          gp_quote(curve.string()), 1e3 * Wtop, gamma, a.ries.error("gamma"));
  }
  std::string s;
  s += "set multiplot layout 1,2\n";
  s += "set xlabel 'z/H'\nset ylabel 'R_c [mm]'\nset key bottom left\nset xrange [0:1.05]\n";
  s += rc_plot + "\n";
  s += "set ylabel 'W [mm]'\nset key top left\n";
  s += w_plot + "\n";
  s += "unset multiplot\n";
  return s;
}

// Writes omega(r) per height row; returns the gnuplot plot commands.
std::string write_omega_plot(const PlotArgs &args, const splitbottom::Profile &profile,
                             const fs::path &dir)
{
  const auto rows = splitbottom::rows_by_height(profile);
  const fs::path data = dir / "omega.dat";
  std::string titles;
  {
    auto out = open_file(data);
    for (const auto &row : rows) {
      // gnuplot addresses data blocks separated by two blank lines with `index`.
      for (const auto &s : row.samples)
        out << fmt::format("{} {} {}\n", 1e3 * s.r_m, s.omega, s.sigma);
      out << "\n\n";
      // z/H as the fit counts it: (z - z0) / (H - z0)
      titles += args.H_m > args.base_height_m
                    ? fmt::format("z/H={:.2f} ",
                                  (row.z_m - args.base_height_m) / (args.H_m - args.base_height_m))
                    : fmt::format("z={:.1f}mm ", 1e3 * row.z_m);
    }
  }
  std::string s = fmt::format("titles = {}\n", gp_quote(titles));
  s += "set xlabel 'r [mm]'\nset ylabel '{/Symbol w} / {/Symbol W}'\nset key outside right\n";
  s += fmt::format("plot for [i=0:{}] {} index i using 1:2 with linespoints pt 7 ps 0.4 "
                   "title word(titles, i+1)\n",
                   rows.size() - 1, gp_quote(data.string()));
  return s;
}

CLI::App *add_plot_command(CLI::App &app, PlotArgs &args)
{
  auto *cmd = app.add_subcommand(
      "plot", "Plot Rc(z) and W(z) with the fitted Unger and Ries laws, or the omega(r) profiles, "
              "with gnuplot");
  cmd->add_option("--profile", args.profile, "Profile CSV with columns r, z, omega, sigma")
      ->required();
  cmd->add_option("--out", args.out, "Output image (.png or .svg)")->required();
  cmd->add_option("--what", args.what, "bands: Rc(z), W(z) and the fits; omega: the profiles")
      ->capture_default_str()
      ->check(CLI::IsMember({"bands", "omega"}));
  auto *fit = cmd->add_option("--fit", args.fit_json,
                              "Fit JSON (`sbtool fit --json`): plot with its H, Rs, base and z/H "
                              "range, in place of the five options below");
  std::vector<CLI::Option *> by_hand{
      cmd->add_option("--H", args.H_m, "Filling height [m] (bands: this or --fit)")
          ->check(CLI::PositiveNumber),
      cmd->add_option("--Rs", args.Rs_m, "Split radius [m] (bands: this or --fit)")
          ->check(CLI::PositiveNumber),
      cmd->add_option("--base", args.base_height_m,
                      "Base z0 of the flow [m] (as `fit --base`; z/H is (z - z0) / (H - z0))")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber),
      cmd->add_option("--zmin", args.zmin_over_H, "Lowest z/H fitted")->capture_default_str(),
      cmd->add_option("--zmax", args.zmax_over_H, "Highest z/H fitted")->capture_default_str()};
  for (auto *o : by_hand) fit->excludes(o);
  cmd->add_option("--gnuplot", args.gnuplot, "gnuplot executable")->capture_default_str();
  cmd->add_option("--keep", args.keep_dir,
                  "Keep the generated gnuplot script and data in this directory");
  return cmd;
}

int run_plot(const PlotArgs &given)
{
  PlotArgs args = given;
  if (!args.fit_json.empty()) {
    const auto fit = splitbottom::read_band_options_json(args.fit_json);
    args.H_m = fit.H_m;
    args.Rs_m = fit.Rs_m;
    args.base_height_m = fit.base_height_m;
    args.zmin_over_H = fit.zmin_over_H;
    args.zmax_over_H = fit.zmax_over_H;
  }
  const bool bands = args.what == "bands";
  if (bands && args.fit_json.empty() && (args.H_m <= 0.0 || args.Rs_m <= 0.0))
    throw std::runtime_error("plot --what bands needs --fit, or --H and --Rs");
  GnuplotJob job;
  job.gnuplot = args.gnuplot;
  job.out = args.out;
  job.provenance = "sbtool plot --profile " + args.profile + " --what " + args.what;
  check_gnuplot(job);
  const auto profile = splitbottom::read_profile_csv(args.profile);

  WorkDir dir(args.keep_dir);
  bool fit_ok = true;
  std::string body = bands ? write_band_plot(args, profile, dir.path(), fit_ok)
                           : write_omega_plot(args, profile, dir.path());
  run_gnuplot(job, dir, body);
  fmt::print("wrote {}\n", fs::absolute(args.out).string());
  if (!fit_ok) {
    fmt::print(stderr, "sbtool plot: a global fit failed; plotted the rows that fitted\n");
    return exit_fit_failed;
  }
  return exit_ok;
}

const CommandRegistrar registrar{"plot", add_plot_command, run_plot};

} // namespace

} // namespace sbtool
