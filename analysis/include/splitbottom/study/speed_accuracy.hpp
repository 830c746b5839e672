#pragma once

// Cost against accuracy: analyses of variants of one run (another scale, time step, rotation rate,
// averaging window or coarse-graining) set against a reference analysis, each with the cost of
// the run it needed. bench/speed-accuracy.sh makes its table and chart with this.

#include "splitbottom/study/sweep_table.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace splitbottom {

// The cost of the run an analysis needed [core s]. An analysis that skipped the run's first s rad
// and averaged the last W = angle - s rad needed a run of transient + W rad only, so it is charged
// that fraction of the run's shear cost (never more than the whole run): an analysis that skipped
// just the transient costs the run.
struct AnalysisCost {
  double run_core_seconds = 0.0; // ranks x wall-clock seconds of the shear (scene.env)
  double run_angle_rad = 0.0;    // the run's rotation (scene.env `angle`)
  double averaged_rad = 0.0;     // W: the run's angle after the skipped blocks (fields.json)
  double needed_core_seconds = 0.0;
};

// From <folder>/scene.env and <folder>/fields.json. Throws std::runtime_error naming the file
// and the entry when one is missing or malformed, std::invalid_argument for transient_rad < 0.
AnalysisCost read_analysis_cost(const std::filesystem::path &folder, double transient_rad);

struct AccuracyTolerance {
  double beta = 0.1;   // |beta - beta_ref|
  double gamma = 0.05; // |gamma - gamma_ref|
};

struct SpeedAccuracyRow {
  std::string label; // the folder's name
  double cost_core_seconds = 0.0;
  // Unger's beta, Ries' gamma, (Rs - Rc)/<d> and W/<d> at the top fitted height, and their
  // differences from the reference's; empty where a fit failed
  std::optional<double> beta, gamma, shift_over_d, width_over_d;
  std::optional<double> d_beta, d_gamma, d_shift_over_d, d_width_over_d;
  bool within = false; // both |d beta| and |d gamma| within the tolerance
};

struct SpeedAccuracyTable {
  AccuracyTolerance tolerance;
  std::vector<SpeedAccuracyRow> rows; // the reference first
  // the cheapest row other than the reference within the tolerance
  std::optional<std::size_t> cheapest_within;
};

// `costs` in the order of `variants`. Throws std::invalid_argument for a size mismatch, a
// negative tolerance, or a reference without beta and gamma.
SpeedAccuracyTable speed_accuracy(const SweepRow &reference, double reference_cost_core_seconds,
                                  const std::vector<SweepRow> &variants,
                                  const std::vector<double> &costs,
                                  const AccuracyTolerance &tolerance = {});

std::string speed_accuracy_csv(const SpeedAccuracyTable &t);
std::string speed_accuracy_text(const SpeedAccuracyTable &t);

} // namespace splitbottom
