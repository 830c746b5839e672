#pragma once

// What a run folder of the split-bottom shear deck says about its run:
//
// - `screen.txt` (or `log.lammps`): the deck prints one line
//     SHEAR: kc = 0 N/m, rot = 0.251327412287184 rad/s (x4), dt = 1.54421678173572e-05 s
//     (t_c/25), 64416 steps for 0.25 rad, I ~ 0.0245
//   with the rotation rate (already multiplied by the speed-up), the time step and the length of
//   the run;
// - `scene.env` (written by inputs/run-scene): key=value lines, scene, kc, np, scale, speedup,
//   angle, profile_every, snapshot_every, any --var given, packing and the costs.
//
// The cell is the paper's times `scale` (inputs/split-bottom/parameters.lmp).

#include "splitbottom/core/cell_geometry.hpp"
#include "splitbottom/io/run_parameters.hpp"

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace splitbottom {

// The deck's SHEAR line.
struct ShearLine {
  std::string source; // "<file>:<line>"
  std::string text;   // the line as printed
  double kc_N_per_m = 0.0;
  double rotation_rate_rad_per_s = 0.0; // rot, speed-up included
  std::optional<double> speedup;        // the "(x4)", when printed
  double timestep_s = 0.0;
  std::optional<double> tc_over_dt; // the "(t_c/25)" after dt, when printed
  std::int64_t steps = 0;
  double angle_rad = 0.0;
};

// Throws std::runtime_error("<source>: ...") naming the item that is missing or malformed
// (rot and dt must be > 0, kc >= 0), or when steps * rot * dt is not the angle to within a step.
ShearLine parse_shear_line(std::string_view line, const std::string &source);
// The first line starting with "SHEAR:" of one file (a screen output or a log); empty when there
// is none. Throws std::runtime_error as parse_shear_line, when a later SHEAR line says something
// else (two runs in one file), or for a read error; a missing file has no line.
std::optional<ShearLine> find_shear_line(const std::filesystem::path &file);
// The first line starting with "SHEAR:" of <folder>/screen.txt, or of <folder>/log.lammps when
// there is no screen.txt. Throws std::runtime_error naming the files looked at when there is no
// such line, or when a later SHEAR line says something else (two runs in one folder).
ShearLine read_shear_line(const std::filesystem::path &run_folder);

// key=value lines; blank lines and lines starting with '#' are skipped.
struct SceneEnv {
  std::string source;
  std::vector<std::pair<std::string, std::string>> entries; // in file order

  std::optional<std::string> find(std::string_view key) const;
  // The entry as a number; empty when absent. Throws std::runtime_error naming the file, the key
  // and the text when it is not a number.
  std::optional<double> number(std::string_view key) const;
};

// Throws std::runtime_error("<source>:<line>: ...") for a missing file, a line without '=', an
// empty key, or a key given twice.
SceneEnv read_scene_env(const std::filesystem::path &path);
SceneEnv parse_scene_env(std::istream &in, const std::string &source_name);

struct RunInfo {
  std::string folder; // the run folder, as given
  std::string scene;  // scene.env `scene` ("" if absent)
  double kc_N_per_m = 0.0;
  double scale = 1.0;
  double speedup = 1.0;
  double rotation_rate_rad_per_s = 0.0;
  double timestep_s = 0.0;
  std::int64_t steps = 0;
  double angle_rad = 0.0; // of the whole run
  CellGeometry cell;
  std::string shear_line;                                     // as printed, for provenance
  std::vector<std::pair<std::string, std::string>> scene_env; // every entry, in file order
  // parameters.txt: the full parameter set (absent in runs made before the deck wrote it)
  std::optional<RunParameters> parameters;
};

bool operator==(const RunInfo &a, const RunInfo &b);
inline bool operator!=(const RunInfo &a, const RunInfo &b)
{
  return !(a == b);
}

// kc, rot, the speed-up, dt, steps and the angle from the SHEAR line; scale (required, > 0), the
// scene and H0 (when a --var changed it) from scene.env. Throws std::runtime_error naming the file
// for a missing scene.env or SHEAR line, a missing or malformed scale, and a scene.env whose kc,
// speedup or angle contradict the SHEAR line (files of two different runs). parameters.txt,
// when present, is read too and must agree with the SHEAR line (kc, rot, dt, steps). A regular
// file is taken as a snapshot file (`sbtool convert`), whose attributes hold the same.
RunInfo read_run_info(const std::filesystem::path &run_folder);
RunInfo make_run_info(const std::string &folder, const SceneEnv &env, const ShearLine &shear);

} // namespace splitbottom
