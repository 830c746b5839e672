#include "cell_grid.hpp"
#include "command_registry.hpp"
#include "gnuplot.hpp"
#include "progress.hpp"
#include "snapshot_args.hpp"

#include "splitbottom/contacts/plane_balance.hpp"
#include "splitbottom/fields/stress_field.hpp"
#include "splitbottom/io/contact_sample.hpp"
#include "splitbottom/io/run_info.hpp"
#include "splitbottom/io/run_snapshots.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

namespace sbtool {
namespace {

struct StressArgs {
  std::string run;
  CellGridArgs grid;
  double skip_angle_rad = 0.1;
  std::size_t branch_points = 4;
  double gravity_m_per_s2 = 9.81;
  std::string out, json_out, plot_out;
  std::string gnuplot = "gnuplot";
};

namespace fs = std::filesystem;

void write_csv(const fs::path &path, const splitbottom::StressField &f, const std::string &what)
{
  using splitbottom::kStressComponents;
  using splitbottom::StressComponent;
  const fs::path part = path.string() + ".part";
  {
    std::ofstream out(part);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", path.string()));
    out << "# " << what << "\n# stresses in Pa, compression positive; c_: contacts, k_: kinetic\n";
    out << "r,z,density,omega,v_r,v_z,p,p_error";
    for (const char *part_name : {"c_", "k_"})
      for (std::size_t a = 0; a < kStressComponents; ++a)
        out << ',' << part_name << to_string(static_cast<StressComponent>(a));
    out << '\n';
    const auto &o = f.options.grid;
    for (std::size_t iz = 0; iz < o.n_z; ++iz)
      for (std::size_t ir = 0; ir < o.n_r; ++ir) {
        const std::size_t c = f.index(ir, iz);
        out << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}", f.r_m(ir),
                           f.z_m(iz), f.density_kg_per_m3[c], f.omega_rad_per_s[c],
                           f.v_r_m_per_s[c], f.v_z_m_per_s[c], f.pressure_Pa[c],
                           f.pressure_error_Pa[c]);
        for (std::size_t a = 0; a < kStressComponents; ++a)
          out << fmt::format(",{:.9g}", f.contact_Pa[a][c]);
        for (std::size_t a = 0; a < kStressComponents; ++a)
          out << fmt::format(",{:.9g}", f.kinetic_Pa[a][c]);
        out << '\n';
      }
    if (!out) throw std::runtime_error(fmt::format("{}: write failed", path.string()));
  }
  fs::rename(part, path);
}

std::string plot_body(const splitbottom::StressField &f,
                      const std::vector<splitbottom::StressLayer> &rows, const fs::path &dir)
{
  const auto &o = f.options.grid;
  {
    auto map = open_file(dir / "map.dat");
    for (std::size_t iz = 0; iz < o.n_z; ++iz) {
      for (std::size_t ir = 0; ir < o.n_r; ++ir) {
        const std::size_t c = f.index(ir, iz);
        map << fmt::format("{:.6g} {:.6g} {:.6g}\n", 1e3 * f.r_m(ir), 1e3 * f.z_m(iz),
                           f.density_kg_per_m3[c] > 0.0 ? f.pressure_Pa[c] : 0.0);
      }
      map << '\n';
    }
    auto layer = open_file(dir / "layers.dat");
    for (const auto &l : rows)
      layer << fmt::format("{:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g}\n", 1e3 * l.z_m,
                           l.pressure_Pa, l.pressure_error_Pa, l.contact_pressure_Pa,
                           l.kinetic_pressure_Pa, l.weight_above_Pa, l.sigma_zz_Pa);
  }
  return fmt::format(R"(set multiplot layout 1,2
set title 'pressure p = tr(sigma^c + sigma^k)/3 [Pa]'
set xlabel 'r [mm]'
set ylabel 'z [mm]'
set view map
set size ratio -1
set palette rgb 33,13,10
set cbrange [0:*]
plot {} using 1:2:3 with image notitle
set size noratio
set title 'layer means'
set xlabel 'z [mm]'
set ylabel 'stress [Pa]'
set key top right
set yrange [0:*]
plot {} using 1:2:3 with yerrorlines lw 2 title 'p', \
     '' using 1:5 with lines dt 3 title 'p, kinetic part', \
     '' using 1:7 with linespoints lw 2 title 'sigma_{{zz}}', \
     '' using 1:6 with lines lw 2 lc rgb 'black' title 'g int_z rho dz (weight above)'
unset multiplot
)",
                     gp_quote((dir / "map.dat").string()), gp_quote((dir / "layers.dat").string()));
}

CLI::App *add_stress_command(CLI::App &app, StressArgs &args)
{
  auto *cmd = app.add_subcommand(
      "stress", "Coarse-grain a run's particle and contact snapshots into the stress field on "
                "the (r, z) cells: contact and kinetic parts in cylindrical components, the "
                "pressure with its error, and per height row the pressure against the weight of "
                "the grains above");
  cmd->add_option("--run", args.run, "Run folder (dumps or an HDF5 file, scene.env)")->required();
  add_cell_grid_options(*cmd, args.grid);
  cmd->add_option("--skip-angle", args.skip_angle_rad,
                  "Leave out the snapshots before this rotation angle [rad]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--branch-points", args.branch_points,
                  "Points along each contact's branch vector for its share of the stress")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--gravity", args.gravity_m_per_s2, "g [m/s^2] for the weight of the layers")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", args.out, "Field CSV, one line per cell")->required();
  cmd->add_option("--json", args.json_out, "Layer means and the run's summary as JSON");
  cmd->add_option("--plot", args.plot_out, "Pressure map and layer means (.png or .svg)");
  cmd->add_option("--gnuplot", args.gnuplot, "gnuplot executable")->capture_default_str();
  return cmd;
}

int run_stress(const StressArgs &args)
{
  const auto job =
      checked_job(args.gnuplot, args.plot_out, 1400, 560, "sbtool stress --run " + args.run);

  const auto info = splitbottom::read_run_info(args.run);
  const splitbottom::RunSnapshots snapshots(args.run);
  const auto steps =
      steps_after(info, steps_with_both_dumps(snapshots), args.skip_angle_rad, args.run);
  std::vector<splitbottom::ParticleFrame> frames;
  std::vector<splitbottom::ContactSet> contacts;
  Progress progress("stress: reading snapshots", steps.size());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    frames.push_back(snapshots.particles(steps[k]));
    contacts.push_back(splitbottom::make_contact_set(snapshots.contacts(steps[k]), frames.back()));
    progress.done(k, fmt::format("step {}", steps[k]));
  }
  splitbottom::StressFieldOptions options;
  options.grid = cell_grid(info, frames, args.grid);
  options.branch_points = args.branch_points;

  const auto t0 = std::chrono::steady_clock::now();
  const auto field = splitbottom::coarse_grain_stress(frames, contacts, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto rows = splitbottom::layer_means(field, args.gravity_m_per_s2);
  const auto &o = options.grid;
  const std::string what =
      fmt::format("sbtool stress --run {} --width {} --bin {} --fine {} --skip-angle {} "
                  "--branch-points {}: {} snapshots (steps {}-{}), w = {:.4g} m, {} x {} cells",
                  args.run, args.grid.width_radii, args.grid.bin_radii, args.grid.fine_widths,
                  args.skip_angle_rad, args.branch_points, steps.size(), steps.front(),
                  steps.back(), o.width_m, o.n_r, o.n_z);
  write_csv(args.out, field, what);

  // half-way up (away from the bottom, whose wall forces are not in the dumps): sigma_zz
  // against the weight above
  const double H = info.cell.nominal_filling_height_m;
  const auto probe = std::min_element(rows.begin(), rows.end(), [&](const auto &a, const auto &b) {
    return std::abs(a.z_m - 0.5 * H) < std::abs(b.z_m - 0.5 * H);
  });
  fmt::print("{}\n{} grain and {} contact samples in {:.3g} s ({:.3g} samples/s); {} contacts "
             "between two glued grains left out\n",
             what, field.grain_samples, field.contact_samples, seconds,
             static_cast<double>(field.grain_samples + field.contact_samples) /
                 std::max(seconds, 1e-9),
             field.wall_pairs_left_out);
  fmt::print("at z = {:.4g} m: p = {:.4g} +- {:.2g} Pa (kinetic part {:.3g}), sigma_zz = {:.4g} "
             "Pa; weight above {:.4g} Pa, sigma_zz / weight = {:.3f}\n",
             probe->z_m, probe->pressure_Pa, probe->pressure_error_Pa, probe->kinetic_pressure_Pa,
             probe->sigma_zz_Pa, probe->weight_above_Pa,
             probe->sigma_zz_Pa / std::max(probe->weight_above_Pa, 1e-300));
  // the same plane exactly, from the contacts: what holds the weight, and what the row mean adds
  // (not for a scene without mobile grains above that height, such as a synthetic lattice)
  std::optional<splitbottom::PlaneBalance> balance;
  try {
    balance = splitbottom::plane_balance(frames, contacts, probe->z_m, args.gravity_m_per_s2);
  } catch (const std::invalid_argument &e) {
    fmt::print("no momentum balance there: {}\n", e.what());
  }
  const double area = std::acos(-1.0) * (o.r_max_m * o.r_max_m - o.r_min_m * o.r_min_m);
  if (balance)
    fmt::print("momentum balance there: weight above {:.4g} N = {:.4g} N through contacts across "
               "the plane + {:.3g} N from the glued walls, ratio {:.4f}. The row mean of sigma_zz "
               "times the area ({:.4g} m^2), {:.4g} N, counts the glued walls' contacts across the "
               "plane as well ({:.3g} N, {:.2f} % of the weight): a grain pressed into a rough "
               "wall pushes the glued grains above and below it apart\n",
               balance->weight_N, balance->across_N, balance->walls_N, balance->ratio(), area,
               probe->sigma_zz_Pa * area, balance->walls_across_N,
               100.0 * balance->walls_across_N / balance->weight_N);
  if (!args.json_out.empty()) {
    nlohmann::json j;
    j["command"] = what;
    if (balance)
      j["balance"] = {{"z_m", balance->z_m},
                      {"weight_N", balance->weight_N},
                      {"across_N", balance->across_N},
                      {"walls_N", balance->walls_N},
                      {"walls_across_N", balance->walls_across_N},
                      {"row_mean_sigma_zz_times_area_N", probe->sigma_zz_Pa * area}};
    j["snapshots"] = field.snapshots;
    j["width_m"] = o.width_m;
    j["gravity_m_per_s2"] = args.gravity_m_per_s2;
    auto &ls = j["layers"] = nlohmann::json::array();
    for (const auto &l : rows)
      ls.push_back({{"z_m", l.z_m},
                    {"density_kg_per_m3", l.density_kg_per_m3},
                    {"pressure_Pa", l.pressure_Pa},
                    {"pressure_error_Pa", l.pressure_error_Pa},
                    {"contact_pressure_Pa", l.contact_pressure_Pa},
                    {"kinetic_pressure_Pa", l.kinetic_pressure_Pa},
                    {"sigma_zz_Pa", l.sigma_zz_Pa},
                    {"weight_above_Pa", l.weight_above_Pa}});
    open_output_file(args.json_out) << j.dump(1) << '\n';
  }
  if (!args.plot_out.empty()) {
    WorkDir dir("");
    run_gnuplot(job, dir, plot_body(field, rows, dir.path()));
    fmt::print("wrote {}\n", fs::absolute(args.plot_out).string());
  }
  return exit_ok;
}

const CommandRegistrar registrar{"stress", add_stress_command, run_stress};

} // namespace

} // namespace sbtool
