#include "splitbottom/io/run_info.hpp"

#include "splitbottom/io/snapshot_h5.hpp"

#include "io/text_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <istream>
#include <regex>
#include <stdexcept>

namespace splitbottom {
namespace {

using detail::excerpt;
using detail::fail;
using detail::parse_integer;
using detail::parse_real;

namespace fs = std::filesystem;

const std::string kNumber = R"(([-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?))";

// The number captured by `pattern` (one group), or nullopt when the pattern does not match.
std::optional<std::string> find_number(const std::string &line, const std::string &pattern)
{
  std::smatch m;
  if (!std::regex_search(line, m, std::regex(pattern))) return std::nullopt;
  return m[1].str();
}

bool same_value(double a, double b)
{
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a));
}

std::string trim(std::string_view s)
{
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

} // namespace

bool operator==(const CellGeometry &a, const CellGeometry &b)
{
  return a.inner_radius_m == b.inner_radius_m && a.split_radius_m == b.split_radius_m &&
         a.outer_radius_m == b.outer_radius_m &&
         a.nominal_filling_height_m == b.nominal_filling_height_m && a.sectors == b.sectors;
}

CellGeometry scaled_cell(double scale, double H0_m)
{
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw std::invalid_argument(fmt::format("cell scale = {} must be > 0", scale));
  if (!(H0_m > 0.0) || !std::isfinite(H0_m))
    throw std::invalid_argument(fmt::format("filling height H0 = {} m must be > 0", H0_m));
  return {scale * kPaperInnerRadius_m, scale * kPaperSplitRadius_m, scale * kPaperOuterRadius_m,
          scale * H0_m};
}

ShearLine parse_shear_line(std::string_view line_view, const std::string &source)
{
  const std::string line = trim(line_view);
  ShearLine s;
  s.source = source;
  s.text = line;
  auto problem = [&](const std::string &what) {
    throw std::runtime_error(fmt::format("{}: SHEAR line '{}': {}", source, excerpt(line), what));
  };
  if (line.rfind("SHEAR:", 0) != 0) problem("does not start with 'SHEAR:'");
  auto number = [&](const std::string &pattern, const char *what) {
    const auto text = find_number(line, pattern);
    if (!text) problem(fmt::format("no {}", what));
    const auto v = parse_real(*text);
    if (!v) problem(fmt::format("malformed {} '{}'", what, *text));
    return *v;
  };
  s.kc_N_per_m = number(R"(\bkc\s*=\s*)" + kNumber, "'kc = <N/m>'");
  s.rotation_rate_rad_per_s =
      number(R"(\brot\s*=\s*)" + kNumber + R"(\s*rad/s)", "'rot = <rad/s> rad/s'");
  s.timestep_s = number(R"(\bdt\s*=\s*)" + kNumber + R"(\s*s\b)", "'dt = <s> s'");
  s.angle_rad =
      number(R"([0-9]+\s+steps\s+for\s+)" + kNumber + R"(\s*rad)", "'<n> steps for <angle> rad'");
  if (const auto text = find_number(line, R"(rad/s\s*\(x)" + kNumber + R"(\))")) {
    const auto v = parse_real(*text);
    if (!v || *v <= 0.0) problem(fmt::format("malformed speed-up '(x{})'", *text));
    s.speedup = *v;
  }
  if (const auto text = find_number(line, R"(\(t_c/)" + kNumber + R"(\))")) {
    const auto v = parse_real(*text);
    if (!v || *v <= 0.0) problem(fmt::format("malformed '(t_c/{})'", *text));
    s.tc_over_dt = *v;
  }
  {
    const auto text = find_number(line, R"(\b([0-9]+)\s+steps\s+for\b)");
    const auto n = text ? parse_integer(*text) : std::nullopt;
    if (!n) problem("no '<n> steps for <angle> rad'");
    s.steps = *n;
  }
  if (s.kc_N_per_m < 0.0) problem(fmt::format("kc = {} N/m is negative", s.kc_N_per_m));
  if (s.rotation_rate_rad_per_s <= 0.0)
    problem(fmt::format("rot = {} rad/s is not positive", s.rotation_rate_rad_per_s));
  if (s.timestep_s <= 0.0) problem(fmt::format("dt = {} s is not positive", s.timestep_s));
  // The deck takes round(angle / (rot dt)) steps.
  const double per_step = s.rotation_rate_rad_per_s * s.timestep_s;
  if (std::abs(static_cast<double>(s.steps) * per_step - s.angle_rad) > per_step * (1.0 + 1e-9))
    problem(fmt::format("{} steps of {} rad do not make {} rad", s.steps, per_step, s.angle_rad));
  return s;
}

std::optional<ShearLine> find_shear_line(const fs::path &path)
{
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::optional<ShearLine> found;
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.rfind("SHEAR:", 0) != 0) continue;
    const std::string source = fmt::format("{}:{}", path.string(), number);
    if (!found) {
      found = parse_shear_line(line, source);
    } else if (trim(line) != found->text) {
      throw std::runtime_error(fmt::format(
          "{}: a second SHEAR line differs from the one on line {} (output of two runs in "
          "one folder?)",
          source, found->source.substr(found->source.rfind(':') + 1)));
    }
  }
  if (in.bad()) throw std::runtime_error(fmt::format("{}: read error", path.string()));
  return found;
}

ShearLine read_shear_line(const fs::path &run_folder)
{
  std::vector<std::string> looked_at;
  for (const char *name : {"screen.txt", "log.lammps"}) {
    const fs::path path = run_folder / name;
    if (!std::ifstream(path)) {
      looked_at.push_back(fmt::format("{} (missing)", path.string()));
      continue;
    }
    if (auto found = find_shear_line(path)) return *found;
    looked_at.push_back(fmt::format("{} (no line starting with 'SHEAR:')", path.string()));
  }
  throw std::runtime_error(fmt::format(
      "{}: no SHEAR line of the shear deck (looked at {}, {}): not a run folder of in.shear, or "
      "the run did not get that far",
      run_folder.string(), looked_at[0], looked_at[1]));
}

std::optional<std::string> SceneEnv::find(std::string_view key) const
{
  for (const auto &[k, v] : entries)
    if (k == key) return v;
  return std::nullopt;
}

std::optional<double> SceneEnv::number(std::string_view key) const
{
  const auto text = find(key);
  if (!text) return std::nullopt;
  const auto v = parse_real(trim(*text));
  if (!v)
    throw std::runtime_error(
        fmt::format("{}: {} = '{}' is not a number", source, key, excerpt(*text)));
  return v;
}

SceneEnv parse_scene_env(std::istream &in, const std::string &source)
{
  SceneEnv env;
  env.source = source;
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string trimmed = trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      fail(source, number, fmt::format("expected key=value, found '{}'", excerpt(line)));
    const std::string key = trim(std::string_view(line).substr(0, eq));
    if (key.empty() || key.find_first_of(" \t") != std::string::npos)
      fail(source, number, fmt::format("malformed key in '{}'", excerpt(line)));
    if (env.find(key)) fail(source, number, fmt::format("'{}' is given twice", key));
    env.entries.emplace_back(key, line.substr(eq + 1));
  }
  if (in.bad()) fail(source, number, "read error");
  return env;
}

SceneEnv read_scene_env(const fs::path &path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(fmt::format(
        "{}: cannot open (run folders made by inputs/run-scene have it; it gives the cell "
        "scale)",
        path.string()));
  return parse_scene_env(in, path.string());
}

bool operator==(const RunInfo &a, const RunInfo &b)
{
  return a.folder == b.folder && a.scene == b.scene && a.kc_N_per_m == b.kc_N_per_m &&
         a.scale == b.scale && a.speedup == b.speedup &&
         a.rotation_rate_rad_per_s == b.rotation_rate_rad_per_s && a.timestep_s == b.timestep_s &&
         a.steps == b.steps && a.angle_rad == b.angle_rad && a.cell == b.cell &&
         a.shear_line == b.shear_line && a.scene_env == b.scene_env &&
         a.parameters.has_value() == b.parameters.has_value() &&
         (!a.parameters || a.parameters->entries == b.parameters->entries);
}

RunInfo make_run_info(const std::string &folder, const SceneEnv &env, const ShearLine &shear)
{
  RunInfo run;
  run.folder = folder;
  run.scene = env.find("scene").value_or("");
  run.kc_N_per_m = shear.kc_N_per_m;
  run.rotation_rate_rad_per_s = shear.rotation_rate_rad_per_s;
  run.timestep_s = shear.timestep_s;
  run.steps = shear.steps;
  run.angle_rad = shear.angle_rad;
  run.shear_line = shear.text;
  run.scene_env = env.entries;

  auto contradiction = [&](const char *key, double in_env, double in_shear) {
    throw std::runtime_error(fmt::format("{}: {} = {} contradicts {} ({}): files of two "
                                         "different runs?",
                                         env.source, key, in_env, shear.source, in_shear));
  };

  const auto scale = env.number("scale");
  if (!scale) throw std::runtime_error(fmt::format("{}: no 'scale' entry", env.source));
  if (!(*scale > 0.0))
    throw std::runtime_error(fmt::format("{}: scale = {} must be > 0", env.source, *scale));
  run.scale = *scale;
  run.cell = scaled_cell(run.scale, env.number("H0").value_or(kPaperFillingHeight_m));

  if (const auto kc = env.number("kc"); kc && !same_value(*kc, shear.kc_N_per_m))
    contradiction("kc", *kc, shear.kc_N_per_m);
  // scene.env has the requested angle; the deck runs a whole number of snapshot intervals and
  // its SHEAR line says the angle actually run, so they may differ by half an interval
  const auto angle = env.number("angle");
  const double slack = 0.5 * env.number("snapshot_every").value_or(0.0);
  if (angle && !same_value(*angle, shear.angle_rad) &&
      std::abs(*angle - shear.angle_rad) > slack * (1.0 + 1e-9))
    contradiction("angle", *angle, shear.angle_rad);
  const auto speedup = env.number("speedup");
  if (shear.speedup && speedup && !same_value(*speedup, *shear.speedup))
    contradiction("speedup", *speedup, *shear.speedup);
  run.speedup = shear.speedup ? *shear.speedup : speedup.value_or(1.0);
  return run;
}

RunInfo read_run_info(const fs::path &run_folder)
{
  // a snapshot file carries the run's information in its attributes
  if (fs::is_regular_file(run_folder)) return SnapshotFile(run_folder).run_info();
  if (!fs::is_directory(run_folder))
    throw std::runtime_error(
        fmt::format("{}: neither a run folder nor a snapshot file", run_folder.string()));
  const auto shear = read_shear_line(run_folder);
  const auto env = read_scene_env(run_folder / "scene.env");
  auto run = make_run_info(run_folder.string(), env, shear);
  run.parameters = find_run_parameters(run_folder);
  if (const auto &p = run.parameters) {
    run.cell.sectors = p->cell.sectors;
    auto check = [&](const char *what, double in_file, double in_shear) {
      if (!same_value(in_file, in_shear))
        throw std::runtime_error(fmt::format("{}: {} = {} contradicts {} ({}): files of two "
                                             "different runs?",
                                             p->source, what, in_file, shear.source, in_shear));
    };
    check("law.kc_N_per_m", p->law.kc_N_per_m, shear.kc_N_per_m);
    check("drive.rotation_rate_rad_per_s", p->rotation_rate_rad_per_s,
          shear.rotation_rate_rad_per_s);
    check("time.timestep_s", p->timestep_s, shear.timestep_s);
    check("drive.steps", static_cast<double>(p->steps), static_cast<double>(shear.steps));
  }
  return run;
}

} // namespace splitbottom
