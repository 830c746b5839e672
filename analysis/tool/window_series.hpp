#pragma once

// Internal to sbtool: a run's windows of rotation as `sbtool windows` measures them and its CSV
// holds them, read back by `windows-plot` and `steady`, and the steady-state report of them.

#include "splitbottom/steady_state.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sbtool {

struct WindowRow {
  double from_rad = 0.0, to_rad = 0.0;
  std::optional<double> Rc_top_m, W_top_m, beta, gamma, overlap_over_limit;
};

struct WindowSeries {
  std::string label; // LABEL= of --in, or the CSV's folder name
  std::vector<WindowRow> rows;
};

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
