#include "splitbottom/io/run_parameters.hpp"

#include "splitbottom/io/run_info.hpp"

#include "io/text_input.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace splitbottom {
namespace {

using detail::excerpt;
using detail::parse_integer;
using detail::parse_real;

// The entry `section.key`, which must be present and of the requested kind.
class Reader {
 public:
  explicit Reader(const SceneEnv &env) : env_(env) {}

  std::string text(const char *section, const char *key) const
  {
    const std::string name = fmt::format("{}.{}", section, key);
    const auto v = env_.find(name);
    if (!v) fail(fmt::format("no entry '{}'", name));
    return *v;
  }
  double number(const char *section, const char *key) const
  {
    const auto t = text(section, key);
    const auto v = parse_real(t);
    if (!v || !std::isfinite(*v))
      fail(fmt::format("{}.{} = '{}' is not a number", section, key, excerpt(t)));
    return *v;
  }
  double positive(const char *section, const char *key) const
  {
    const double v = number(section, key);
    if (!(v > 0.0)) fail(fmt::format("{}.{} = {} must be > 0", section, key, v));
    return v;
  }
  std::int64_t count(const char *section, const char *key) const
  {
    const auto t = text(section, key);
    const auto v = parse_integer(t);
    if (!v || *v < 0) fail(fmt::format("{}.{} = '{}' is not a count", section, key, excerpt(t)));
    return *v;
  }
  bool has(const char *section, const char *key) const
  {
    return env_.find(fmt::format("{}.{}", section, key)).has_value();
  }
  [[noreturn]] void fail(const std::string &problem) const
  {
    throw std::runtime_error(fmt::format("{}: {}", env_.source, problem));
  }

 private:
  const SceneEnv &env_;
};

} // namespace

std::string RunParameters::label() const
{
  return fmt::format("kp{:g} {} {}", law.kp_N_per_m, tangential, normal_model);
}

double RunParameters::glued_fraction() const
{
  const auto glued = static_grains + rotating_grains;
  return static_cast<double>(glued) / static_cast<double>(glued + mobile_grains);
}

RunParameters parse_run_parameters(std::istream &in, const std::string &source)
{
  const SceneEnv env = parse_scene_env(in, source);
  const Reader r(env);

  RunParameters p;
  p.source = source;
  p.entries = env.entries;
  p.normal_model = r.text("law", "normal_model");
  if (p.normal_model != "luding" && p.normal_model != "luding/fn")
    r.fail(fmt::format("law.normal_model = '{}' is not luding or luding/fn", p.normal_model));
  p.tangential = r.text("law", "tangential");
  if (p.tangential != "viscous" && p.tangential != "spring")
    r.fail(fmt::format("law.tangential = '{}' is not viscous or spring", p.tangential));
  p.law.k1_N_per_m = r.number("law", "k1_N_per_m");
  p.law.kp_N_per_m = r.number("law", "kp_N_per_m");
  p.law.kc_N_per_m = r.number("law", "kc_N_per_m");
  p.law.phi_f = r.number("law", "phi_f");
  try {
    validate(p.law);
  } catch (const std::invalid_argument &e) {
    r.fail(e.what());
  }
  p.mu = r.number("law", "mu");
  if (p.mu < 0.0) r.fail(fmt::format("law.mu = {} must be >= 0", p.mu));
  p.gamma_n_kg_per_s = r.number("law", "gamma_n_kg_per_s");
  p.gamma_t_kg_per_s = r.number("law", "gamma_t_kg_per_s");
  if (p.tangential == "spring")
    p.kt_N_per_m = r.positive("law", "kt_N_per_m");
  else if (r.text("law", "kt_N_per_m") != "none")
    r.fail("law.kt_N_per_m must be 'none' for a viscous tangential force");

  p.density_kg_per_m3 = r.positive("grains", "density_kg_per_m3");
  p.mean_radius_m = r.positive("grains", "mean_radius_m");
  p.min_radius_m = r.positive("grains", "min_radius_m");
  p.max_radius_m = r.positive("grains", "max_radius_m");
  p.mobile_grains = r.count("grains", "mobile");
  p.static_grains = r.count("grains", "static");
  p.rotating_grains = r.count("grains", "rotating");
  if (p.mobile_grains == 0) r.fail("grains.mobile = 0: no grain to shear");
  p.seed = r.text("grains", "seed");

  p.scale = r.positive("cell", "scale");
  p.cell.inner_radius_m = r.positive("cell", "inner_radius_m");
  p.cell.split_radius_m = r.positive("cell", "split_radius_m");
  p.cell.outer_radius_m = r.positive("cell", "outer_radius_m");
  p.cell.nominal_filling_height_m = r.positive("cell", "nominal_filling_height_m");
  // (absent in runs made before the decks had sectors: the whole ring)
  if (r.has("cell", "sectors")) {
    const auto n = r.count("cell", "sectors");
    if (n < 1) r.fail(fmt::format("cell.sectors = {} must be >= 1", n));
    p.cell.sectors = static_cast<int>(n);
  }
  p.gravity_m_per_s2 = r.positive("cell", "gravity_m_per_s2");

  p.rotation_rate_rad_per_s = r.positive("drive", "rotation_rate_rad_per_s");
  p.speedup = r.positive("drive", "speedup");
  p.angle_rad = r.positive("drive", "angle_rad");
  p.steps = r.count("drive", "steps");
  p.timestep_s = r.positive("time", "timestep_s");
  p.collision_time_s = r.positive("time", "collision_time_s");
  return p;
}

RunParameters read_run_parameters(const std::filesystem::path &path)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", path.string()));
  return parse_run_parameters(in, path.string());
}

std::optional<RunParameters> find_run_parameters(const std::filesystem::path &run_folder)
{
  const auto path = run_folder / "parameters.txt";
  if (!std::filesystem::exists(path)) return std::nullopt;
  return read_run_parameters(path);
}

} // namespace splitbottom
