#include "commands.hpp"

#include "splitbottom/band_analysis.hpp"
#include "splitbottom/profile_io.hpp"
#include "splitbottom/ries_fit.hpp"
#include "splitbottom/unger_fit.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace sbtool {
namespace {

// `name` itself if it contains a slash, otherwise the first executable match on PATH.
std::optional<fs::path> find_program(const std::string &name)
{
  auto executable = [](const fs::path &p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string::npos) {
    if (executable(name)) return fs::path(name);
    return std::nullopt;
  }
  const char *path_env = std::getenv("PATH");
  std::istringstream dirs(path_env ? path_env : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (executable(candidate)) return candidate;
  }
  return std::nullopt;
}

std::string shell_quote(const std::string &s)
{
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// gnuplot single-quoted string: only the quote itself needs escaping (doubled).
std::string gp_quote(const std::string &s)
{
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string terminal_for(const fs::path &out)
{
  const auto ext = out.extension().string();
  if (ext == ".png") return "set terminal pngcairo size 1200,520 enhanced font ',11'";
  if (ext == ".svg") return "set terminal svg size 1200,520 dynamic enhanced font 'sans,11'";
  throw std::runtime_error(
      fmt::format("{}: unsupported plot format '{}' (use .png or .svg)", out.string(), ext));
}

class WorkDir {
 public:
  explicit WorkDir(const std::string &keep) : keep_(!keep.empty())
  {
    if (keep_) {
      path_ = keep;
    } else {
      std::random_device rd;
      path_ = fs::temp_directory_path() / fmt::format("sbtool-plot-{}-{:08x}", ::getpid(), rd());
    }
    fs::create_directories(path_);
  }
  ~WorkDir()
  {
    std::error_code ec;
    if (!keep_) fs::remove_all(path_, ec);
  }
  WorkDir(const WorkDir &) = delete;
  WorkDir &operator=(const WorkDir &) = delete;
  const fs::path &path() const { return path_; }
  // Leave the files behind, e.g. so a failing script can be inspected.
  void keep() { keep_ = true; }

 private:
  fs::path path_;
  bool keep_;
};

std::ofstream open_file(const fs::path &p)
{
  std::ofstream out(p);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", p.string()));
  return out;
}

// Writes the Rc(z) and W(z) data and fitted curves; returns the gnuplot plot commands.
std::string write_band_plot(const PlotArgs &args, const splitbottom::Profile &profile,
                            const fs::path &dir, bool &fit_ok)
{
  splitbottom::BandAnalysisOptions options;
  options.H_m = args.H_m;
  options.Rs_m = args.Rs_m;
  options.zmin_over_H = args.zmin_over_H;
  options.zmax_over_H = args.zmax_over_H;
  const auto a = splitbottom::analyse_band(profile, options);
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
      out << fmt::format("{} {} {} {} {}\n", row.z_m / a.H_m, 1e3 * row.erf.value("Rc"),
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
      const double z = k * a.H_m / 200.0;
      if (const auto Rc = splitbottom::unger_band_centre(z, beta, a.H_m, a.Rs_m))
        out << fmt::format("{} {}\n", z / a.H_m, 1e3 * *Rc);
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
      const double z = k * a.H_m / 200.0;
      out << fmt::format("{} {}\n", z / a.H_m,
                         1e3 * splitbottom::ries_width(z, Wtop, gamma, a.H_m));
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
      titles += args.H_m > 0.0 ? fmt::format("z/H={:.2f} ", row.z_m / args.H_m)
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

} // namespace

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
  cmd->add_option("--H", args.H_m, "Filling height [m] (required for bands)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--Rs", args.Rs_m, "Split radius [m] (required for bands)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--zmin", args.zmin_over_H, "Lowest z/H fitted")->capture_default_str();
  cmd->add_option("--zmax", args.zmax_over_H, "Highest z/H fitted")->capture_default_str();
  cmd->add_option("--gnuplot", args.gnuplot, "gnuplot executable")->capture_default_str();
  cmd->add_option("--keep", args.keep_dir,
                  "Keep the generated gnuplot script and data in this directory");
  return cmd;
}

int run_plot(const PlotArgs &args)
{
  const bool bands = args.what == "bands";
  if (bands && (args.H_m <= 0.0 || args.Rs_m <= 0.0))
    throw std::runtime_error("plot --what bands needs --H and --Rs");
  const auto gnuplot = find_program(args.gnuplot);
  if (!gnuplot)
    throw std::runtime_error(fmt::format(
        "gnuplot not found (looked for '{}'{}); install it (e.g. apt-get install gnuplot-nox) "
        "or pass --gnuplot PATH",
        args.gnuplot, args.gnuplot.find('/') == std::string::npos ? " on PATH" : ""));
  const fs::path out_path = fs::absolute(args.out);
  const std::string terminal = terminal_for(out_path);
  const auto profile = splitbottom::read_profile_csv(args.profile);

  WorkDir dir(args.keep_dir);
  bool fit_ok = true;
  std::string body = bands ? write_band_plot(args, profile, dir.path(), fit_ok)
                           : write_omega_plot(args, profile, dir.path());

  const fs::path script = dir.path() / "plot.gp";
  {
    auto gp = open_file(script);
    gp << "# generated by sbtool plot --profile " << args.profile << " --what " << args.what
       << "\n";
    gp << terminal << "\n";
    gp << "set output " << gp_quote(out_path.string()) << "\n";
    gp << "set encoding utf8\nset grid\n";
    gp << body;
    gp << "unset output\n";
  }

  const std::string command = shell_quote(gnuplot->string()) + " " + shell_quote(script.string());
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    dir.keep();
    throw std::runtime_error(
        fmt::format("gnuplot failed (status {}) on {}", status, script.string()));
  }
  fmt::print("wrote {}\n", out_path.string());
  if (!fit_ok) {
    fmt::print(stderr, "sbtool plot: a global fit failed; plotted the rows that fitted\n");
    return exit_fit_failed;
  }
  return exit_ok;
}

} // namespace sbtool
