#include "command_registry.hpp"
#include "gnuplot.hpp"
#include "snapshot_args.hpp"

#include "splitbottom/contacts/contact_region.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace sbtool {
namespace {

struct ContactsArgs {
  SnapshotArgs snapshots;
  std::string what = "chains";
  double z_min_m = 0.0, z_max_m = 0.0; // chains: the slab
  double threshold_N = 0.002;          // chains: repulsive forces above this in red
  std::string fit_json;                // overlap: the band
  double slab_m = 0.002;               // overlap: height of each slab
  std::string out;
  std::string gnuplot = "gnuplot";
};

namespace fs = std::filesystem;

// The paper's force-chain figure: a top view of the contacts of one height slab, repulsive ones
// above `threshold` in red and the rest in grey (left), the attractive ones (right).
std::string chains_plot(const splitbottom::ContactSet &set, const ContactsArgs &args,
                        const fs::path &dir, std::size_t &shown)
{
  const fs::path pos = dir / "positive.dat", neg = dir / "negative.dat";
  auto p = open_file(pos), q = open_file(neg);
  shown = 0;
  std::size_t n_pos = 0, n_neg = 0;
  for (const auto &c : set.contacts) {
    if (c.z_m() < args.z_min_m || c.z_m() >= args.z_max_m) continue;
    const auto x2 = c.centre2_m();
    auto &out = c.normal_force_N >= 0.0 ? p : q;
    ++(c.normal_force_N >= 0.0 ? n_pos : n_neg);
    out << fmt::format("{} {} {}\n{} {} {}\n\n", 1e3 * x2[0], 1e3 * x2[1], c.normal_force_N,
                       1e3 * (x2[0] + c.branch_m[0]), 1e3 * (x2[1] + c.branch_m[1]),
                       c.normal_force_N);
    ++shown;
  }
  p.close();
  q.close();
  std::string s = "set multiplot layout 1,2\nset size ratio -1\nset xlabel 'x [mm]'\nset ylabel "
                  "'y [mm]'\n";
  s += fmt::format("set title 'repulsive ({}), {:.3g} <= z < {:.3g} m (red: f > {:g} N)'\n", n_pos,
                   args.z_min_m, args.z_max_m, args.threshold_N);
  s += n_pos ? fmt::format("plot {} using 1:2:($3 > {} ? 0xd62728 : 0xbbbbbb) with lines lc rgb "
                           "variable notitle\n",
                           gp_quote(pos.string()), args.threshold_N)
             : gp_empty_panel("no repulsive contacts");
  s += fmt::format("set title 'attractive ({})'\n", n_neg);
  s += n_neg ? fmt::format("plot {} using 1:2 with lines lc rgb '#1f77b4' notitle\n",
                           gp_quote(neg.string()))
             : gp_empty_panel("no attractive contacts");
  return s + "unset multiplot\n";
}

// The paper's overlap-force figure: f against delta for the contacts inside (left) and outside
// (right) the band, at heights H/5, 2H/5, 3H/5, 4H/5 (+- half a slab).
std::string overlap_plot(const splitbottom::ContactSet &set, const splitbottom::BandGeometry &band,
                         double slab_m, const fs::path &dir, std::size_t &shown)
{
  shown = 0;
  std::string plots[2];
  const char *side_name[2] = {"inside", "outside"};
  for (int side = 0; side < 2; ++side) {
    for (int k = 1; k <= 4; ++k) {
      const double z = band.H_m * k / 5.0;
      splitbottom::ContactRegion region;
      region.z_min_m = z - 0.5 * slab_m;
      region.z_max_m = z + 0.5 * slab_m;
      region.r_min_m = 0.0;
      region.r_max_m = 1e9;
      region.side = side == 0 ? splitbottom::BandSide::inside : splitbottom::BandSide::outside;
      region.band = band;
      const auto selected = splitbottom::select(set, region);
      const fs::path file = dir / fmt::format("{}-{}.dat", side_name[side], k);
      auto out = open_file(file);
      for (const auto &c : selected.contacts)
        out << fmt::format("{} {}\n", 1e6 * c.overlap_m, c.normal_force_N);
      shown += selected.contacts.size();
      if (selected.contacts.empty()) continue;
      plots[side] +=
          fmt::format("{}{} using 1:2 with points pt 7 ps 0.3 title 'z = {:.1f} mm'",
                      plots[side].empty() ? "plot " : ", ", gp_quote(file.string()), 1e3 * z);
    }
  }
  std::string s = "set multiplot layout 1,2\nset xlabel '{/Symbol d} [{/Symbol m}m]'\nset ylabel "
                  "'f_n [N]'\nset key top left\n";
  for (int side = 0; side < 2; ++side)
    s += fmt::format("set title '{} the band'\n", side_name[side]) +
         (plots[side].empty() ? gp_empty_panel("no contacts") : plots[side] + "\n");
  return s + "unset multiplot\n";
}

CLI::App *add_contacts_command(CLI::App &app, ContactsArgs &args)
{
  auto *cmd = app.add_subcommand(
      "contacts", "Plot a snapshot's contacts: the force-chain network of a height slab (top "
                  "view, repulsive and attractive), or f against delta inside and outside the "
                  "band at four heights");
  add_snapshot_options(*cmd, args.snapshots);
  cmd->add_option("--what", args.what, "chains or overlap")
      ->capture_default_str()
      ->check(CLI::IsMember({"chains", "overlap"}));
  cmd->add_option("--z-min", args.z_min_m, "chains: bottom of the slab [m]")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--z-max", args.z_max_m, "chains: top of the slab [m]")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threshold", args.threshold_N, "chains: repulsive forces above this in red [N]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--fit", args.fit_json, "overlap: the band (`sbtool fit --json`)");
  cmd->add_option("--slab", args.slab_m, "overlap: height of each slab [m]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", args.out, "Plot (.png or .svg)")->required();
  cmd->add_option("--gnuplot", args.gnuplot, "gnuplot executable")->capture_default_str();
  return cmd;
}

int run_contacts(const ContactsArgs &args)
{
  const auto job =
      checked_job(args.gnuplot, args.out, 1400, 640,
                  "sbtool contacts --run " + args.snapshots.run + " --what " + args.what);
  const bool chains = args.what == "chains";
  if (chains && !(args.z_max_m > args.z_min_m))
    throw std::runtime_error(fmt::format("--what chains needs a slab --z-min < --z-max (got {} "
                                         "and {} m)",
                                         args.z_min_m, args.z_max_m));
  if (!chains && args.fit_json.empty())
    throw std::runtime_error("--what overlap needs the band: --fit FIT.json");
  const auto band =
      chains ? splitbottom::BandGeometry{} : splitbottom::read_band_geometry_json(args.fit_json);
  const auto run = load_run(args.snapshots);
  WorkDir dir("");
  std::size_t shown = 0;
  const auto body = chains ? chains_plot(run.set, args, dir.path(), shown)
                           : overlap_plot(run.set, band, args.slab_m, dir.path(), shown);
  if (shown == 0) {
    fmt::print(stderr, "sbtool contacts: no contact in the slabs asked for ({})\n", run.steps);
    return exit_fit_failed;
  }
  run_gnuplot(job, dir, body);
  fmt::print("{} contacts of {} ({}) -> {}\n", shown, args.snapshots.run, run.steps,
             fs::absolute(args.out).string());
  return exit_ok;
}

const CommandRegistrar registrar{"contacts", add_contacts_command, run_contacts};

} // namespace

} // namespace sbtool
