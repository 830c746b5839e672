#pragma once

// Internal to sbtool: the options `bond` and `forces` share, and the contact set they read.

#include "command_registry.hpp"

#include "splitbottom/core/contact_law.hpp"
#include "splitbottom/io/contact_sample.hpp"
#include "splitbottom/io/run_info.hpp"
#include "splitbottom/io/run_snapshots.hpp"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace sbtool {

// Options shared by `bond` and `forces`: the run folder, which snapshots, the contact law.
struct SnapshotArgs {
  std::string run;
  std::optional<std::int64_t> step; // default: the last step with both dumps
  bool all = false;                 // pool every step with both dumps
  double skip_angle_rad = 0.0;      // with all: leave out the steps before this rotation angle
  // the contact law comes from the run's parameters.txt; these override it (and say so)
  std::optional<double> k1_N_per_m, kp_N_per_m, phi_f, kc_N_per_m;
  std::size_t layers = 5;
};

void add_snapshot_options(CLI::App &cmd, SnapshotArgs &args);

struct LoadedRun {
  splitbottom::RunInfo info;
  splitbottom::LudingParameters law;
  splitbottom::ContactSet set;                    // the snapshots pooled
  std::vector<splitbottom::ContactSet> snapshots; // one per step used
  std::string steps;                              // the steps used, for the summary
};

// The contact law: the run's parameters.txt with the flags given as overrides (each reported);
// without parameters.txt, --k1, --kp and --phi-f are required (std::runtime_error otherwise).
splitbottom::LudingParameters law_of_run(const splitbottom::RunInfo &info,
                                         const SnapshotArgs &args);

// Throws std::runtime_error (exit 2) for a folder without dumps or run information, a step with
// no contact or particle dump, or malformed dumps.
LoadedRun load_run(const SnapshotArgs &args);

std::ofstream open_output_file(const std::string &path);

// The steps with both a particle and a contact dump, ascending.
std::vector<std::int64_t> steps_with_both_dumps(const splitbottom::RunSnapshots &snapshots);

// The steps at or after skip_angle_rad of rotation (half a step of slack: a snapshot exactly at
// the angle is kept).
std::vector<std::int64_t> steps_from_angle(const splitbottom::RunInfo &info,
                                           std::vector<std::int64_t> steps, double skip_angle_rad);

} // namespace sbtool
