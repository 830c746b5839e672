#pragma once

// The full parameter set a shear ran with: `parameters.txt`, written by the shear deck
// (inputs/split-bottom/in.shear) into every run folder, one `section.key=value` line each
// (law.kp_N_per_m=500, grains.mobile=14668, ...; units in the names). It is the one source of
// the contact law for the analysis: no command falls back on a default k1, kp or phi_f.

#include "splitbottom/core/cell_geometry.hpp"
#include "splitbottom/core/contact_law.hpp"

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace splitbottom {

struct RunParameters {
  std::string source;                                       // the file, for messages
  std::vector<std::pair<std::string, std::string>> entries; // every line as read, in file order

  // contact law
  std::string
      normal_model;       // "luding" (friction limit mu |f_n + kc delta|) or "luding/fn" (mu |f_n|)
  std::string tangential; // "viscous" (gamma_t v_t up to the Coulomb limit) or "spring" (kt)
  LudingParameters law;   // k1, kp, kc, phi_f
  double mu = 0.0;        // Coulomb friction [-]
  double gamma_n_kg_per_s = 0.0;
  double gamma_t_kg_per_s = 0.0;
  std::optional<double> kt_N_per_m; // the tangential spring, with tangential == "spring"

  // grains
  double density_kg_per_m3 = 0.0;
  double mean_radius_m = 0.0, min_radius_m = 0.0, max_radius_m = 0.0;
  std::int64_t mobile_grains = 0, static_grains = 0, rotating_grains = 0;
  std::string seed;

  // cell and drive
  double scale = 0.0;
  CellGeometry cell;
  double gravity_m_per_s2 = 0.0;
  double rotation_rate_rad_per_s = 0.0; // speed-up included
  double speedup = 0.0;
  double angle_rad = 0.0;
  std::int64_t steps = 0;
  double timestep_s = 0.0;
  double collision_time_s = 0.0; // t_c of the stiffest branch for the lightest pair

  // "kp500 viscous luding/fn": what sets variants of one kc apart, for table rows
  std::string label() const;
  double glued_fraction() const;
};

// Throws std::runtime_error naming the file and the entry for a missing file, a malformed line, a
// missing or mistyped entry, and values out of range (those of validate(LudingParameters), an
// unknown model name, a non-positive time step or rotation rate, no mobile grain).
RunParameters read_run_parameters(const std::filesystem::path &path);
RunParameters parse_run_parameters(std::istream &in, const std::string &source);

// <run_folder>/parameters.txt when it exists, else nullopt (runs made before the deck wrote it).
std::optional<RunParameters> find_run_parameters(const std::filesystem::path &run_folder);

} // namespace splitbottom
