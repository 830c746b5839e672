#pragma once

// Internal to sbtool: a run's windows of rotation as `sbtool windows` measures them and its CSV
// holds them (written and read back here: one home for the format, which `windows-plot` and
// `steady` read), and the steady-state report of them.

#include "splitbottom/band/steady_state.hpp"

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace sbtool {

// The header line of `windows --csv`, which `windows-plot` and `steady` read back.
inline constexpr const char *kWindowsCsvHeader =
    "from_rad,to_rad,H_m,Rc_top_m,W_top_m,beta,gamma,overlap_over_plastic_limit,snapshots,status";

// The relative tolerance of `steady` by default, and of the report `windows` ends with.
inline constexpr double kSteadyRelativeTolerance = 0.01;

// One window of rotation: the band at the top, the laws and the mean overlap, each absent when it
// could not be measured (status says why).
struct WindowRow {
  double from_rad = 0.0, to_rad = 0.0;
  double H_m = 0.0;                                     // filling height of the window
  std::optional<double> Rc_top_m, W_top_m, beta, gamma; // the highest fitted row, the laws
  std::optional<double> overlap_over_limit;             // mean delta / delta^p_max of contacts
  std::size_t snapshots = 0;                            // contact snapshots behind it
  std::string status = "ok";                            // or why the band was not measured
};

struct WindowSeries {
  std::string label; // LABEL= of --in, or the CSV's folder name
  std::vector<WindowRow> rows;
};

// The CSV of `sbtool windows --csv`: a header line (kWindowsCsvHeader), then one line per window.
void write_windows_csv(std::ostream &out, const WindowSeries &series);

// One CSV of `sbtool windows --csv`, given as [LABEL=]PATH. Throws std::runtime_error naming the
// file and line of anything malformed.
WindowSeries read_windows_csv(const std::string &spec);

// Markdown: per quantity (Rc and W at the top, beta, gamma, <delta>/delta^p_max) its approach to
// the steady state (splitbottom::steady_state), and the angle from which every one of them is
// settled, the averaging window the run supports. Windows without a value are left out; the
// relative tolerance of `options` does not apply to Rc, a position.
std::string steady_state_markdown(const WindowSeries &series,
                                  const splitbottom::SteadyStateOptions &options);

} // namespace sbtool
