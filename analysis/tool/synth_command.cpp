#include "command_registry.hpp"

#include "splitbottom/band/synthetic_profile.hpp"
#include "splitbottom/io/profile_io.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <iostream>
#include <string>

namespace sbtool {
namespace {

struct SynthArgs {
  std::string out;
  double A1 = 0.5, A2 = 0.5;
  double beta = 2.52;
  double Wtop_m = 0.0117, gamma = 0.507;
  double H_m = 0.0365, Rs_m = 0.085;
  double r_min_m = 0.02, r_max_m = 0.105;
  int n_r = 44, n_z = 18;
  double noise = 0.01;
  std::uint64_t seed = 1;
};

CLI::App *add_synth_command(CLI::App &app, SynthArgs &args)
{
  auto *cmd = app.add_subcommand(
      "synth", "Write a synthetic profile CSV: erf per height, Rc(z) from Unger, W(z) from Ries, "
               "plus Gaussian noise");
  cmd->add_option("--out", args.out, "Output CSV ('-' for standard output)")->required();
  cmd->add_option("--A1", args.A1, "erf offset [-]")->capture_default_str();
  cmd->add_option("--A2", args.A2, "erf amplitude [-]")->capture_default_str();
  cmd->add_option("--beta", args.beta, "Unger exponent")->capture_default_str();
  cmd->add_option("--Wtop", args.Wtop_m, "Ries width at the surface [m]")->capture_default_str();
  cmd->add_option("--gamma", args.gamma, "Ries exponent")->capture_default_str();
  cmd->add_option("--H", args.H_m, "Filling height [m]")->capture_default_str();
  cmd->add_option("--Rs", args.Rs_m, "Split radius [m]")->capture_default_str();
  cmd->add_option("--rmin", args.r_min_m, "Innermost radial bin [m]")->capture_default_str();
  cmd->add_option("--rmax", args.r_max_m, "Outermost radial bin [m]")->capture_default_str();
  cmd->add_option("--nr", args.n_r, "Radial bins")->capture_default_str();
  cmd->add_option("--nz", args.n_z, "Height rows")->capture_default_str();
  cmd->add_option("--noise", args.noise, "Noise standard deviation on omega, also written as sigma")
      ->capture_default_str();
  cmd->add_option("--seed", args.seed, "Random seed")->capture_default_str();
  return cmd;
}

int run_synth(const SynthArgs &a)
{
  splitbottom::SyntheticBand band;
  band.A1 = a.A1;
  band.A2 = a.A2;
  band.beta = a.beta;
  band.Wtop_m = a.Wtop_m;
  band.gamma = a.gamma;
  band.H_m = a.H_m;
  band.Rs_m = a.Rs_m;
  band.r_min_m = a.r_min_m;
  band.r_max_m = a.r_max_m;
  band.n_r = a.n_r;
  band.n_z = a.n_z;
  band.noise = a.noise;
  band.seed = a.seed;
  const auto profile = splitbottom::make_synthetic_profile(band);

  // The generating parameters go into the file so it documents itself.
  const std::string comment =
      fmt::format("synthetic profile written by sbtool synth\n"
                  "A1={} A2={} beta={} Wtop={} gamma={} H={} Rs={} noise={} seed={}\n"
                  "units: r, z [m]; omega, sigma [-]",
                  a.A1, a.A2, a.beta, a.Wtop_m, a.gamma, a.H_m, a.Rs_m, a.noise, a.seed);
  if (a.out == "-")
    splitbottom::write_profile_csv(std::cout, profile, comment);
  else
    splitbottom::write_profile_csv(a.out, profile, comment);
  return exit_ok;
}

const CommandRegistrar registrar{"synth", add_synth_command, run_synth};

} // namespace

} // namespace sbtool
