#include "splitbottom/study/speed_accuracy.hpp"

#include "splitbottom/io/run_info.hpp"

#include "io/json_input.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splitbottom {
namespace {

namespace fs = std::filesystem;

using detail::json_number;

double env_number(const SceneEnv &env, const std::string &key)
{
  const auto v = env.number(key);
  if (!v) throw std::runtime_error(fmt::format("{}: no {}", env.source, key));
  return *v;
}

std::optional<double> value(const std::optional<Measured> &m)
{
  return m ? std::optional<double>(m->value) : std::nullopt;
}

std::optional<double> over_d(const std::optional<Measured> &m, double d)
{
  return m && d > 0.0 ? std::optional<double>(m->value / d) : std::nullopt;
}

std::optional<double> minus(std::optional<double> a, std::optional<double> b)
{
  return a && b ? std::optional<double>(*a - *b) : std::nullopt;
}

SpeedAccuracyRow measures(const SweepRow &r, double cost)
{
  SpeedAccuracyRow out;
  out.label = fs::path(r.source).filename().string();
  out.cost_core_seconds = cost;
  out.beta = value(r.beta);
  out.gamma = value(r.gamma);
  const double d = r.mean_diameter_m;
  if (r.Rc_top_m && d > 0.0) out.shift_over_d = (r.Rs_m - r.Rc_top_m->value) / d;
  out.width_over_d = over_d(r.W_top_m, d);
  return out;
}

std::string cell(std::optional<double> v, const char *format)
{
  return v ? fmt::format(fmt::runtime(format), *v) : std::string();
}

} // namespace

AnalysisCost read_analysis_cost(const fs::path &folder, double transient_rad)
{
  if (!(transient_rad >= 0.0))
    throw std::invalid_argument(fmt::format("transient = {} rad must be >= 0", transient_rad));
  AnalysisCost c;
  const auto env = read_scene_env(folder / "scene.env");
  c.run_core_seconds = env_number(env, "np") * env_number(env, "shear_wall_seconds");
  c.run_angle_rad = env_number(env, "angle");
  if (!(c.run_angle_rad > 0.0))
    throw std::runtime_error(
        fmt::format("{}: angle = {} must be > 0", env.source, c.run_angle_rad));

  const fs::path file = folder / "fields.json";
  const auto j = detail::read_json(file);
  const double rate = json_number(j, "rotation_rate_rad_per_s", file);
  const auto &blocks = j.contains("blocks") ? j["blocks"] : nlohmann::json();
  const double used = json_number(blocks, "used", file);
  const double skipped = json_number(blocks, "skipped", file);
  const double first = json_number(blocks, "first_time_s", file);
  const double last = json_number(blocks, "last_time_s", file);
  // the averaging began after the skipped blocks and ran to the end of the run (block times are
  // the blocks' ends, so n blocks are n - 1 block lengths apart)
  const double block_rad = used >= 2 ? rate * (last - first) / (used - 1) : 0.0;
  c.averaged_rad = c.run_angle_rad - skipped * block_rad;
  const double needed = std::min(1.0, (transient_rad + c.averaged_rad) / c.run_angle_rad);
  c.needed_core_seconds = c.run_core_seconds * needed;
  return c;
}

SpeedAccuracyTable speed_accuracy(const SweepRow &reference, double reference_cost_core_seconds,
                                  const std::vector<SweepRow> &variants,
                                  const std::vector<double> &costs,
                                  const AccuracyTolerance &tolerance)
{
  if (costs.size() != variants.size())
    throw std::invalid_argument(
        fmt::format("{} costs for {} variants", costs.size(), variants.size()));
  if (!(tolerance.beta >= 0.0) || !(tolerance.gamma >= 0.0))
    throw std::invalid_argument(fmt::format("tolerances beta = {}, gamma = {} must be >= 0",
                                            tolerance.beta, tolerance.gamma));
  if (!reference.beta || !reference.gamma)
    throw std::invalid_argument(
        fmt::format("the reference {} has no beta or gamma (a fit failed)", reference.source));
  SpeedAccuracyTable t;
  t.tolerance = tolerance;
  const auto ref = measures(reference, reference_cost_core_seconds);
  for (std::size_t i = 0; i <= variants.size(); ++i) {
    auto row = i == 0 ? ref : measures(variants[i - 1], costs[i - 1]);
    row.d_beta = minus(row.beta, ref.beta);
    row.d_gamma = minus(row.gamma, ref.gamma);
    row.d_shift_over_d = minus(row.shift_over_d, ref.shift_over_d);
    row.d_width_over_d = minus(row.width_over_d, ref.width_over_d);
    row.within = row.d_beta && row.d_gamma && std::abs(*row.d_beta) <= tolerance.beta &&
                 std::abs(*row.d_gamma) <= tolerance.gamma;
    if (i > 0 && row.within &&
        (!t.cheapest_within ||
         row.cost_core_seconds < t.rows[*t.cheapest_within].cost_core_seconds))
      t.cheapest_within = t.rows.size();
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string speed_accuracy_csv(const SpeedAccuracyTable &t)
{
  std::string s = fmt::format("variant,cost_core_s,beta,gamma,Rs_minus_Rc_top_over_d,W_top_over_d,"
                              "d_beta,d_gamma,d_shift_over_d,d_W_over_d,within_{:g}_{:g}\n",
                              t.tolerance.beta, t.tolerance.gamma);
  for (const auto &r : t.rows) {
    const bool fitted = r.beta && r.gamma;
    s += fmt::format("{},{:.0f},{},{},{},{},{},{},{},{},{}\n", r.label, r.cost_core_seconds,
                     cell(r.beta, "{:.4f}"), cell(r.gamma, "{:.4f}"),
                     cell(r.shift_over_d, "{:.3f}"), cell(r.width_over_d, "{:.3f}"),
                     cell(r.d_beta, "{:.4f}"), cell(r.d_gamma, "{:.4f}"),
                     cell(r.d_shift_over_d, "{:.3f}"), cell(r.d_width_over_d, "{:.3f}"),
                     fitted ? (r.within ? "yes" : "no") : "fit failed");
  }
  return s;
}

std::string speed_accuracy_text(const SpeedAccuracyTable &t)
{
  std::string s =
      fmt::format("{:<12} {:>11} {:>7} {:>7} {:>8} {:>8} {:>8} {:>8}  within\n", "variant",
                  "cost core s", "beta", "gamma", "d beta", "d gamma", "d shift/d", "d W/d");
  for (const auto &r : t.rows)
    s += fmt::format("{:<12} {:>11.0f} {:>7} {:>7} {:>8} {:>8} {:>8} {:>8}  {}\n", r.label,
                     r.cost_core_seconds, cell(r.beta, "{:.3f}"), cell(r.gamma, "{:.3f}"),
                     cell(r.d_beta, "{:+.3f}"), cell(r.d_gamma, "{:+.3f}"),
                     cell(r.d_shift_over_d, "{:+.2f}"), cell(r.d_width_over_d, "{:+.2f}"),
                     r.beta && r.gamma ? (r.within ? "yes" : "no") : "fit failed");
  s += fmt::format("cheapest variant within {:g} in beta and {:g} in gamma of the reference: {}\n",
                   t.tolerance.beta, t.tolerance.gamma,
                   t.cheapest_within ? t.rows[*t.cheapest_within].label : "none");
  return s;
}

} // namespace splitbottom
