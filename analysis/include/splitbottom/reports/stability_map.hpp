#pragma once

// The stability map of the time step: short shears of one packing at dt = t_c / F for several F
// and kc (bench/stability.sh), each judged from its screen output. A run fails when LAMMPS
// stopped (an ERROR, or no "Loop time"), when the kinetic energy of the mobile grains is not a
// finite number, or when its largest value exceeds `blowup` times that of the first run of the
// same kc that did not fail (energy blow-up).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace splitbottom {

struct StabilityRun {
  std::string source;
  double kc_N_per_m = 0.0;
  std::optional<double> tc_over_dt, timestep_s; // from the SHEAR line
  std::optional<std::int64_t> steps;
  std::optional<double> ke_max_J;    // the largest kinetic energy printed
  std::optional<double> ke_over_ref; // over the reference run's (the first ok run of this kc)
  bool warned_time_step = false;     // a WARNING about the time step (the plugin's t_c check)
  std::string status = "ok";         // or "failed: <why>"
};

// `screens`: each run's screen output, in the order runs of one kc are to be compared (the first
// one of a kc that did not fail is its reference). Throws std::runtime_error naming a file that
// cannot be read, or a run without a SHEAR line that did not fail either; std::invalid_argument
// for blowup <= 1.
std::vector<StabilityRun> stability_map(const std::vector<std::filesystem::path> &screens,
                                        double blowup = 10.0,
                                        const std::string &ke_column = "c_kem");

std::string stability_table(const std::vector<StabilityRun> &runs);

} // namespace splitbottom
