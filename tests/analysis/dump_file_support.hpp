#pragma once

// Writes synthetic LAMMPS text dumps and run folders as the split-bottom shear deck does
// (particles.<step>.dump from `dump custom`, contacts.<step>.dump from `dump local`, scene.env,
// screen.txt). Header-only and library-free, so the CLI tests can use it too. Values are written
// at full precision (%.17g) so that read-back values are exact.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace splitbottom::test {

inline std::string full_precision(double x)
{
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// A frame's header through the ITEM: <label> line. `label` is ATOMS or ENTRIES.
inline std::string dump_header(std::int64_t step, std::size_t n, const std::string &label,
                               const std::string &columns)
{
  return "ITEM: TIMESTEP\n" + std::to_string(step) + "\nITEM: NUMBER OF " + label + "\n" +
         std::to_string(n) +
         "\nITEM: BOX BOUNDS ff ff fm\n"
         "-3.0433333333333298e-02 3.0433333333333298e-02\n"
         "-3.0433333333333298e-02 3.0433333333333298e-02\n"
         "0.0000000000000000e+00 4.4478289745201079e-02\n"
         "ITEM: " +
         label + " " + columns + "\n";
}

inline const char *kParticleColumns = "id type radius mass x y z vx vy vz omegax omegay omegaz";
inline const char *kContactColumns = "c_pid[1] c_pid[2] c_pf[1] c_pf[2] c_pf[3] c_pf[4] c_pf[5] "
                                     "c_pf[6] c_pf[7] c_pf[8] c_pf[9] c_pf[10] c_pf[11] c_pf[12] "
                                     "c_pf[13]";

// The value of column c (0-12) of grain `id` at `step`: distinct, irregular, exactly known.
inline double particle_value(std::int64_t step, std::int64_t id, int c)
{
  if (c == 0) return static_cast<double>(id);
  if (c == 1) return static_cast<double>(1 + id % 3);
  return (c - 1) * 1e-3 + id * 1.234567890123e-4 + step * 1e-9 - (c % 2 ? 0.0 : 0.01);
}

// Grains 1..n, sorted by id, one row per grain.
inline std::string particle_dump_text(std::int64_t step, int n)
{
  std::string text = dump_header(step, static_cast<std::size_t>(n), "ATOMS", kParticleColumns);
  for (int id = 1; id <= n; ++id) {
    text += std::to_string(id) + " " + std::to_string(1 + id % 3);
    for (int c = 2; c < 13; ++c) text += " " + full_precision(particle_value(step, id, c));
    text += "\n";
  }
  return text;
}

// Pair k (0-based) of a contact frame: ids, then dist dx dy dz fx fy fz p1 p2 p3 p13 p14 p15 as
// LAMMPS writes them (dx from the higher to the lower id). Pairs with odd k have id1 > id2, every
// fourth pair is not touching (branch 0, zero forces).
struct SyntheticPair {
  std::int64_t id1 = 0, id2 = 0;
  double values[13] = {};
};

inline SyntheticPair contact_pair(std::int64_t step, int k)
{
  SyntheticPair p;
  p.id1 = k % 2 ? 10 + k : 1 + k;
  p.id2 = k % 2 ? 1 + k : 10 + k;
  const int branch = k % 4 == 3 ? 0 : 1 + k % 4;
  for (int c = 0; c < 13; ++c) p.values[c] = (c + 1) * 1e-4 + k * 1e-6 + step * 1e-10;
  if (branch == 0)
    for (int c = 4; c < 13; ++c) p.values[c] = 0.0;
  p.values[10] = branch;
  p.values[12] = branch == 0 ? 0.0 : -p.values[12];
  return p;
}

inline std::string contact_dump_text(std::int64_t step, int n,
                                     const std::string &columns = kContactColumns)
{
  std::string text = dump_header(step, static_cast<std::size_t>(n), "ENTRIES", columns);
  for (int k = 0; k < n; ++k) {
    const auto p = contact_pair(step, k);
    text += std::to_string(p.id1) + " " + std::to_string(p.id2);
    for (double v : p.values) text += " " + full_precision(v);
    text += " \n"; // dump local ends its rows with a blank
  }
  return text;
}

inline void write_text(const std::filesystem::path &path, const std::string &text)
{
  std::ofstream(path, std::ios::binary) << text;
}

// The SHEAR line the deck prints, for rot [rad/s], dt [s] and a run of `steps`.
inline std::string shear_line(double kc, double rot, double dt, std::int64_t steps,
                              const std::string &angle)
{
  return "SHEAR: kc = " + full_precision(kc) + " N/m, rot = " + full_precision(rot) +
         " rad/s (x4), dt = " + full_precision(dt) + " s (t_c/24.999999999999996447), " +
         std::to_string(steps) + " steps for " + angle + " rad, I ~ 0.024554271626889400543\n";
}

// parameters.txt as in.shear writes it, for a run of `steps` steps at rot [rad/s] and dt [s]
// with the law k1 = 100, kp, kc, phi_f = 0.05 (viscous tangential force, luding/fn).
inline std::string run_parameters_text(double kc, double rot, double dt, std::int64_t steps,
                                       double kp = 110.0, double scale = 0.25)
{
  const auto f = [](double x) { return full_precision(x); };
  return "# in.shear: the parameter set of this run\nlaw.normal_model=luding/fn\n"
         "law.tangential=viscous\nlaw.k1_N_per_m=100\nlaw.kp_N_per_m=" +
         f(kp) + "\nlaw.kc_N_per_m=" + f(kc) +
         "\nlaw.phi_f=0.05\nlaw.mu=0.01\nlaw.gamma_n_kg_per_s=0.002\n"
         "law.gamma_t_kg_per_s=0.0005\nlaw.kt_N_per_m=none\ngrains.density_kg_per_m3=2000\n"
         "grains.mean_radius_m=0.0011\ngrains.min_radius_m=0.000733333333333333\n"
         "grains.max_radius_m=0.00146666666666667\ngrains.mobile=1439\ngrains.static=296\n"
         "grains.rotating=395\ngrains.seed=4711\ncell.scale=" +
         f(scale) + "\ncell.inner_radius_m=" + f(scale * 0.0147) +
         "\ncell.split_radius_m=" + f(scale * 0.085) + "\ncell.outer_radius_m=" + f(scale * 0.11) +
         "\ncell.nominal_filling_height_m=" + f(scale * 0.0365) +
         "\ncell.gravity_m_per_s2=9.81\ndrive.rotation_rate_rad_per_s=" + f(rot) +
         "\ndrive.speedup=4\ndrive.angle_rad=" + f(rot * dt * static_cast<double>(steps)) +
         "\ndrive.steps=" + std::to_string(steps) + "\ntime.timestep_s=" + f(dt) +
         "\ntime.collision_time_s=" + f(25 * dt) + "\ntime.stiffest_N_per_m=110\n";
}

// A run folder: scene.env, screen.txt with the SHEAR line, parameters.txt, and particle and contact
// dumps at the given steps (n_atoms grains, n_pairs pairs each). rot = 0.5 rad/s, dt = 1e-4 s, 6000
// steps for 0.3 rad, scale 0.25, kc 5.
inline void write_run_folder(const std::filesystem::path &dir,
                             const std::vector<std::int64_t> &steps, int n_atoms, int n_pairs)
{
  std::filesystem::create_directories(dir);
  write_text(dir / "scene.env", "scene=tiny\nkc=5\nnp=2\nscale=0.25\nspeedup=4\nangle=0.3\n"
                                "profile_every=0.025\nsnapshot_every=0.125\n"
                                "packing=/tmp/packings/tiny-0123456789.restart\n"
                                "fill_wall_seconds=13.2\nshear_wall_seconds=22.8\n");
  write_text(dir / "screen.txt", "LAMMPS (4 Feb 2025)\n  2130 atoms\n" +
                                     shear_line(5, 0.5, 1e-4, 6000, "0.3") +
                                     "GRAINS: mobile 1439, static 296, rotating 395\n");
  write_text(dir / "parameters.txt", run_parameters_text(5, 0.5, 1e-4, 6000));
  for (const auto step : steps) {
    write_text(dir / ("particles." + std::to_string(step) + ".dump"),
               particle_dump_text(step, n_atoms));
    write_text(dir / ("contacts." + std::to_string(step) + ".dump"),
               contact_dump_text(step, n_pairs));
  }
}

} // namespace splitbottom::test
