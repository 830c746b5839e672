#pragma once

// LAMMPS's own timing of a run, read from its log or screen output: the "Loop time of T on P
// procs for S steps with N atoms" line and the task timing breakdown below it (Pair, Neigh,
// Comm, Output, Modify, Other: average seconds over the ranks). LIGGGHTS prints the older form
// "Pair  time (%) = T (share)", which is read too.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace splitbottom {

struct LoopTiming {
  double loop_s = 0.0; // wall-clock seconds of the run's loop
  int procs = 0;
  std::int64_t steps = 0, atoms = 0;
  std::vector<std::pair<std::string, double>> sections_s; // average over ranks, printed order

  std::optional<double> section_s(std::string_view name) const;
  // Core-microseconds per atom-step of the whole loop (section empty) or of one section: the
  // cost that ranks x wall time share out, comparable between rank counts and system sizes.
  std::optional<double> core_us_per_atom_step(std::string_view section = {}) const;
};

// The runs of one job as one run (a fill: drop, settle, cut, settle): loop and section times and
// steps add up, atoms are the step-weighted mean (the cost per atom-step stays the job's). Throws
// std::invalid_argument when there is no run or the runs have different rank counts.
LoopTiming combined_runs(const std::vector<LoopTiming> &runs);

// Every run's timing in a file, in order. Throws std::runtime_error naming the file when it
// cannot be read or a Loop time line is malformed.
std::vector<LoopTiming> read_loop_timings(const std::filesystem::path &file);

} // namespace splitbottom
