#include "splitbottom/reports/stability_map.hpp"

#include "splitbottom/io/run_info.hpp"
#include "splitbottom/io/thermo_log.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <stdexcept>

namespace splitbottom {

std::vector<StabilityRun> stability_map(const std::vector<std::filesystem::path> &screens,
                                        double blowup, const std::string &ke_column)
{
  if (!(blowup > 1.0))
    throw std::invalid_argument(fmt::format("blow-up factor = {} must be > 1", blowup));
  std::vector<StabilityRun> runs;
  std::map<double, double> reference; // kc -> KE max of its first ok run
  for (const auto &screen : screens) {
    const auto log = read_thermo_log(screen);
    StabilityRun r;
    r.source = screen.string();
    if (const auto shear = find_shear_line(screen)) {
      r.kc_N_per_m = shear->kc_N_per_m;
      r.timestep_s = shear->timestep_s;
      r.steps = shear->steps;
      r.tc_over_dt = shear->tc_over_dt;
    } else if (!log.error) {
      throw std::runtime_error(fmt::format("{}: no SHEAR line and no ERROR: not a run of the "
                                           "shear deck",
                                           r.source));
    }
    for (const auto &w : log.warnings)
      if (w.find("time step") != std::string::npos) r.warned_time_step = true;
    r.ke_max_J = log.max_of(ke_column);
    if (log.error)
      r.status = "failed: " + *log.error;
    else if (!log.completed)
      r.status = "failed: the run stopped without an error message";
    else if (!r.ke_max_J || !std::isfinite(*r.ke_max_J))
      r.status = "failed: kinetic energy not finite";
    if (r.status == "ok") {
      const auto [ref, fresh] = reference.emplace(r.kc_N_per_m, *r.ke_max_J);
      (void)fresh;
      r.ke_over_ref = *r.ke_max_J / ref->second;
      if (*r.ke_over_ref > blowup) r.status = "failed: energy blow-up";
    }
    runs.push_back(std::move(r));
  }
  return runs;
}

std::string stability_table(const std::vector<StabilityRun> &runs)
{
  std::string s = fmt::format("{:>6} {:>7} {:>12} {:>8} {:>9} {:>8}  {}\n", "kc", "t_c/dt", "dt_s",
                              "steps", "KEmax/ref", "warned", "status");
  auto or_dash = [](const auto &v, const char *format) {
    return v ? fmt::format(fmt::runtime(format), *v) : std::string("-");
  };
  for (const auto &r : runs)
    s += fmt::format("{:>6g} {:>7} {:>12} {:>8} {:>9} {:>8}  {}\n", r.kc_N_per_m,
                     or_dash(r.tc_over_dt, "{:g}"), or_dash(r.timestep_s, "{:.6g}"),
                     or_dash(r.steps, "{}"), or_dash(r.ke_over_ref, "{:.3g}"),
                     r.warned_time_step ? "yes" : "no", r.status);
  return s;
}

} // namespace splitbottom
