#include "splitbottom/study/sweep_table.hpp"

#include "splitbottom/band/band_analysis.hpp"
#include "splitbottom/io/profile_io.hpp"
#include "splitbottom/io/run_info.hpp"

#include "io/json_input.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fs = std::filesystem;

namespace splitbottom {
namespace {

using detail::read_json;
// the entry `key` of `j` as a double; throws naming the file and the key
constexpr auto number = detail::json_number;

std::string status_of(const nlohmann::json &fit, const fs::path &file, const std::string &what)
{
  if (!fit.is_object() || !fit.contains("status") || !fit["status"].is_string())
    throw std::runtime_error(fmt::format("{}: {} has no status", file.string(), what));
  return fit["status"].get<std::string>();
}

// parameters.<name>.{value, error} of an ok fit, else nothing.
std::optional<Measured> parameter(const nlohmann::json &fit, const std::string &name,
                                  const fs::path &file)
{
  if (!fit.is_object() || fit.value("status", "") != "ok") return std::nullopt;
  if (!fit.contains("parameters") || !fit["parameters"].contains(name))
    throw std::runtime_error(
        fmt::format("{}: an ok fit without parameter '{}'", file.string(), name));
  const auto &p = fit["parameters"][name];
  return Measured{number(p, "value", file), number(p, "error", file)};
}

// a parameter of an ok fit of the library, else nothing
std::optional<Measured> parameter(const FitResult &fit, std::string_view name)
{
  const FitParameter *p = fit.find(name);
  if (!fit.ok() || !p) return std::nullopt;
  return Measured{p->value, p->error};
}

std::string pm(const std::optional<Measured> &m, double scale = 1.0)
{
  if (!m) return "—";
  return fmt::format("{:.4g} ± {:.2g}", m->value * scale, m->error * scale);
}

std::string csv_pair(const std::optional<Measured> &m, double scale = 1.0)
{
  if (!m) return ",";
  return fmt::format("{:.10g},{:.6g}", m->value * scale, m->error * scale);
}

std::vector<SweepRow> by_kc(std::vector<SweepRow> rows)
{
  std::stable_sort(rows.begin(), rows.end(), [](const SweepRow &a, const SweepRow &b) {
    return a.kc_N_per_m < b.kc_N_per_m;
  });
  return rows;
}

// (Rs - Rc) at the top in mean diameters, error that of Rc.
std::optional<Measured> shift_in_diameters(const SweepRow &r)
{
  if (!r.Rc_top_m || !(r.mean_diameter_m > 0.0)) return std::nullopt;
  return Measured{(r.Rs_m - r.Rc_top_m->value) / r.mean_diameter_m,
                  r.Rc_top_m->error / r.mean_diameter_m};
}

std::optional<Measured> width_in_diameters(const SweepRow &r)
{
  if (!r.W_top_m || !(r.mean_diameter_m > 0.0)) return std::nullopt;
  return Measured{r.W_top_m->value / r.mean_diameter_m, r.W_top_m->error / r.mean_diameter_m};
}

// Inverse-variance weighted mean.
struct WeightedMean {
  double sum = 0.0, weight = 0.0;
  void add(const Measured &m)
  {
    if (!(m.error > 0.0)) return;
    sum += m.value / (m.error * m.error);
    weight += 1.0 / (m.error * m.error);
  }
  std::optional<Measured> result() const
  {
    if (!(weight > 0.0)) return std::nullopt;
    return Measured{sum / weight, 1.0 / std::sqrt(weight)};
  }
};

void read_forces(const fs::path &file, SweepRow &row)
{
  const auto layers = read_json(file);
  if (!layers.is_array())
    throw std::runtime_error(fmt::format("{}: not a list of layers", file.string()));
  double contacts = 0.0, ratio = 0.0, attractive = 0.0;
  WeightedMean alpha, f0, f0_repulsive;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto &l = layers[i];
    if (status_of(l, file, "a layer") != "ok") continue;
    ForceLayer fl;
    fl.pressure_Pa = l.contains("stress") ? number(l["stress"], "pressure_Pa", file) : 0.0;
    fl.mean_force_N = number(l, "mean_force_N", file);
    fl.shaebani_mean_force_N = number(l, "shaebani_mean_force_N", file);
    fl.mean_positive_force_N = l.value("mean_positive_force_N", 0.0);
    fl.mean_negative_force_N = l.value("mean_negative_force_N", 0.0);
    fl.fraction_attractive = number(l, "fraction_attractive", file);
    fl.mean_overlap_over_plastic_limit = l.value("mean_overlap_over_plastic_limit", 0.0);
    if (l.contains("tail")) {
      fl.tail_alpha = parameter(l["tail"], "alpha", file);
      fl.tail_f0 = parameter(l["tail"], "f0", file);
      if (l["tail"].contains("parameters") && l["tail"]["parameters"].contains("log_A"))
        if (const auto a = parameter(l["tail"], "log_A", file)) fl.tail_log_A = a->value;
    }
    if (l.contains("pdf") && l["pdf"].contains("bins"))
      for (const auto &b : l["pdf"]["bins"]) {
        fl.pdf_f.push_back(0.5 * (number(b, "lo", file) + number(b, "hi", file)));
        fl.pdf_density.push_back(number(b, "density", file));
        fl.pdf_error.push_back(number(b, "error", file));
      }
    if (l.contains("directions") && l["directions"].is_object()) {
      const char *names[3] = {"compressive", "tensile", "neutral"};
      for (int k = 0; k < 3; ++k) {
        if (!l["directions"].contains(names[k])) continue;
        const auto &d = l["directions"][names[k]];
        auto &out = fl.directions[static_cast<std::size_t>(k)];
        out.n_contacts = static_cast<std::size_t>(number(d, "n_contacts", file));
        out.relative_mean_force_N = d.value("relative_mean_force_N", 0.0);
        if (d.contains("pdf") && d["pdf"].contains("bins"))
          for (const auto &b : d["pdf"]["bins"]) {
            out.pdf_f.push_back(0.5 * (number(b, "lo", file) + number(b, "hi", file)));
            out.pdf_density.push_back(number(b, "density", file));
          }
      }
    }
    row.layers.push_back(std::move(fl));
    if (i == 0) continue; // next to the glued bottom: not in the summary
    const ForceLayer &kept = row.layers.back();
    const double n = number(l, "n_contacts", file);
    ratio += n * kept.mean_force_N / kept.shaebani_mean_force_N;
    attractive += n * kept.fraction_attractive;
    contacts += n;
    ++row.force_layers;
    if (kept.tail_alpha) alpha.add(*kept.tail_alpha);
    if (const auto &f = kept.tail_f0) {
      f0.add(*f);
      // P(x) ~ exp(-(x/f0)^alpha) with x = f/<f> is, with x' = f/<f+>, the same law of f0
      // <f>/<f+>
      if (kept.mean_positive_force_N > 0.0) {
        const double r = kept.mean_force_N / kept.mean_positive_force_N;
        f0_repulsive.add(Measured{f->value * r, f->error * r});
      }
    }
  }
  if (contacts > 0.0) {
    row.force_ratio_to_shaebani = ratio / contacts;
    row.attractive_fraction = attractive / contacts;
  }
  row.tail_alpha = alpha.result();
  row.tail_f0 = f0.result();
  row.tail_f0_repulsive = f0_repulsive.result();
}

// linear in z/H between the two rows around it; errors of the rows as independent
std::optional<Measured> interpolate(const std::vector<BandPoint> &rows, double z_over_H,
                                    Measured BandPoint::*quantity)
{
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const BandPoint &lo = rows[k - 1], &hi = rows[k];
    if (!(lo.z_over_H <= z_over_H && z_over_H <= hi.z_over_H)) continue;
    const double span = hi.z_over_H - lo.z_over_H;
    const double t = span > 0.0 ? (z_over_H - lo.z_over_H) / span : 0.0;
    const Measured &a = lo.*quantity, &b = hi.*quantity;
    return Measured{(1.0 - t) * a.value + t * b.value,
                    std::hypot((1.0 - t) * a.error, t * b.error)};
  }
  return std::nullopt;
}

} // namespace

std::optional<Measured> width_at(const std::vector<BandPoint> &rows, double z_over_H)
{
  return interpolate(rows, z_over_H, &BandPoint::W_m);
}

std::optional<Measured> centre_at(const std::vector<BandPoint> &rows, double z_over_H)
{
  return interpolate(rows, z_over_H, &BandPoint::Rc_m);
}

SweepRow refit_sweep_row(const SweepRow &row, double zmin_over_H, double zmax_over_H)
{
  if (!(zmin_over_H >= 0.0 && zmin_over_H < zmax_over_H))
    throw std::invalid_argument(fmt::format("refit of {}: the z/H range {}-{} is empty or inverted",
                                            row.source, zmin_over_H, zmax_over_H));
  BandAnalysisOptions options; // the geometry of the row's own fit (fit.json), default options
  options.H_m = row.H_m;
  options.Rs_m = row.Rs_m;
  options.base_height_m = row.base_height_m;
  options.zmin_over_H = zmin_over_H;
  options.zmax_over_H = zmax_over_H;
  const BandAnalysis band =
      analyse_band(read_profile_csv(fs::path(row.source) / "profile.csv"), options);
  SweepRow out = row;
  out.zmin_over_H = band.zmin_over_H;
  out.zmax_over_H = band.zmax_over_H;
  out.unger_status = std::string(to_string(band.unger.status));
  out.beta = parameter(band.unger, "beta");
  out.ries_status = std::string(to_string(band.ries.status));
  out.Wtop_m = parameter(band.ries, "Wtop");
  out.gamma = parameter(band.ries, "gamma");
  return out;
}

SweepRow read_sweep_row(const fs::path &folder)
{
  SweepRow row;
  row.source = folder.string();

  const auto env = read_scene_env(folder / "scene.env");
  const auto kc = env.find("kc");
  if (!kc) throw std::runtime_error(fmt::format("{}: no kc", env.source));
  try {
    row.kc_N_per_m = std::stod(*kc);
  } catch (const std::exception &) {
    throw std::runtime_error(fmt::format("{}: kc = '{}' is not a number", env.source, *kc));
  }
  row.scene = env.find("scene").value_or("");
  if (const auto np = env.find("np"), wall = env.find("shear_wall_seconds"); np && wall) {
    try {
      row.shear_core_seconds = std::stod(*np) * std::stod(*wall);
    } catch (const std::exception &) {
      throw std::runtime_error(fmt::format(
          "{}: np = '{}' or shear_wall_seconds = '{}' is not a number", env.source, *np, *wall));
    }
  }

  const fs::path fit_file = folder / "fit.json";
  const auto fit = read_json(fit_file);
  row.H_m = number(fit, "H_m", fit_file);
  row.Rs_m = number(fit, "Rs_m", fit_file);
  if (fit.contains("base_height_m")) row.base_height_m = number(fit, "base_height_m", fit_file);
  if (const fs::path params = folder / "parameters.txt"; fs::exists(params))
    row.parameters = read_run_parameters(params).label();
  if (!fit.contains("z_over_H_range") || !fit["z_over_H_range"].is_array() ||
      fit["z_over_H_range"].size() != 2)
    throw std::runtime_error(fmt::format("{}: no z_over_H_range [min, max]", fit_file.string()));
  row.zmin_over_H = fit["z_over_H_range"][0].get<double>();
  row.zmax_over_H = fit["z_over_H_range"][1].get<double>();
  if (!fit.contains("rows") || !fit["rows"].is_array())
    throw std::runtime_error(fmt::format("{}: no rows", fit_file.string()));
  for (const auto &r : fit["rows"]) {
    if (status_of(r, fit_file, "a row") != "ok") continue;
    BandPoint p;
    p.z_over_H = number(r, "z_over_H", fit_file);
    p.Rc_m = *parameter(r, "Rc", fit_file);
    p.W_m = *parameter(r, "W", fit_file);
    row.rows.push_back(p);
    if (!row.A1 || p.z_over_H > row.top_z_over_H) {
      row.top_z_over_H = p.z_over_H;
      row.A1 = parameter(r, "A1", fit_file);
      row.A2 = parameter(r, "A2", fit_file);
      row.Rc_top_m = p.Rc_m;
      row.W_top_m = p.W_m;
    }
  }
  std::sort(row.rows.begin(), row.rows.end(),
            [](const BandPoint &a, const BandPoint &b) { return a.z_over_H < b.z_over_H; });
  row.W_mid_m = width_at(row.rows, kPaperWidthHeight);
  row.unger_status = status_of(fit.value("unger", nlohmann::json{}), fit_file, "unger");
  row.beta = parameter(fit["unger"], "beta", fit_file);
  row.ries_status = status_of(fit.value("ries", nlohmann::json{}), fit_file, "ries");
  row.Wtop_m = parameter(fit["ries"], "Wtop", fit_file);
  row.gamma = parameter(fit["ries"], "gamma", fit_file);

  const fs::path bond_file = folder / "bond.json";
  const auto bond = read_json(bond_file);
  if (!bond.contains("global"))
    throw std::runtime_error(fmt::format("{}: no global Bond number", bond_file.string()));
  const auto &g = bond["global"];
  row.bond_status = status_of(g, bond_file, "the global Bond number");
  if (row.bond_status == "ok") {
    row.bond_number =
        Measured{number(g, "bond_number", bond_file), g.value("bond_number_error", 0.0)};
    row.mean_diameter_m = 2.0 * number(g, "mean_radius_m", bond_file);
  }
  if (bond.contains("local") && bond["local"].is_array()) {
    double s = 0.0, a = 0.0, n = 0.0;
    for (const auto &l : bond["local"])
      if (l.value("status", "") == "ok") {
        s += std::abs(number(l, "simulation_bond_number", bond_file));
        a += std::abs(number(l, "analytical_bond_number", bond_file));
        n += 1.0;
      }
    if (n > 0.0) {
      row.mean_simulation_local_bond = s / n;
      row.mean_analytical_local_bond = a / n;
    }
  }
  const fs::path forces_file = folder / "forces.json";
  if (fs::exists(forces_file)) read_forces(forces_file, row);
  return row;
}

std::string sweep_table_markdown(const std::vector<SweepRow> &rows)
{
  std::string s = "| kc (N/m) | set | Bo | A1 | A2 | H (m) | z0 (m) | beta | z/H range | Wtop (m) "
                  "| gamma | W at z/H 0.6 (m) | (Rs - Rc)/d top | W/d top | shear (core s) |\n";
  s += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto &r : by_kc(rows))
    s += fmt::format("| {:g} | {} | {} | {} | {} | {:.4f} | {:.5f} | {} | {:g}-{:g} | {} | {} | {} "
                     "| {} | {} | {:.0f} |\n",
                     r.kc_N_per_m, r.parameters.empty() ? "-" : r.parameters,
                     r.bond_number ? pm(r.bond_number) : r.bond_status, pm(r.A1), pm(r.A2), r.H_m,
                     r.base_height_m, r.beta ? pm(r.beta) : r.unger_status, r.zmin_over_H,
                     r.zmax_over_H, r.Wtop_m ? pm(r.Wtop_m) : r.ries_status,
                     r.gamma ? pm(r.gamma) : r.ries_status, pm(r.W_mid_m),
                     pm(shift_in_diameters(r)), pm(width_in_diameters(r)), r.shear_core_seconds);
  return s;
}

std::string force_table_markdown(const std::vector<SweepRow> &rows)
{
  std::string s =
      "| kc (N/m) | Bo | layers | <f>/<f>_Shaebani | attractive contacts | alpha | f0 |\n";
  s += "|---|---|---|---|---|---|---|\n";
  for (const auto &r : by_kc(rows)) {
    if (r.force_layers == 0) continue;
    s += fmt::format("| {:g} | {} | {} | {:.3f} | {:.2f} % | {} | {} |\n", r.kc_N_per_m,
                     r.bond_number ? pm(r.bond_number) : r.bond_status, r.force_layers,
                     r.force_ratio_to_shaebani, 100.0 * r.attractive_fraction, pm(r.tail_alpha),
                     pm(r.tail_f0));
  }
  return s;
}

std::string sweep_table_csv(const std::vector<SweepRow> &rows)
{
  std::string s =
      "kc_N_per_m,Bo,Bo_err,A1,A1_err,A2,A2_err,H_m,Rs_m,d_m,zmin_over_H,zmax_over_H,"
      "beta,beta_err,Wtop_m,Wtop_err_m,gamma,gamma_err,top_z_over_H,Rc_top_m,"
      "Rc_top_err_m,W_top_m,W_top_err_m,unger_status,ries_status,bond_status,"
      "shear_core_seconds,force_layers,force_ratio_to_shaebani,attractive_fraction,alpha,"
      "alpha_err,f0,f0_err,source,base_height_m,parameters,W_mid_m,W_mid_err_m\n";
  for (const auto &r : by_kc(rows))
    s += fmt::format(
        "{:g},{},{},{},{:.10g},{:.10g},{:.10g},{:g},{:g},{},{},{},{:.6g},{},{},{},{},{},"
        "{:.1f},{},{:.6g},{:.6g},{},{},{},{:.10g},{},{}\n",
        r.kc_N_per_m, csv_pair(r.bond_number), csv_pair(r.A1), csv_pair(r.A2), r.H_m, r.Rs_m,
        r.mean_diameter_m, r.zmin_over_H, r.zmax_over_H, csv_pair(r.beta), csv_pair(r.Wtop_m),
        csv_pair(r.gamma), r.top_z_over_H, csv_pair(r.Rc_top_m), csv_pair(r.W_top_m),
        r.unger_status, r.ries_status, r.bond_status, r.shear_core_seconds, r.force_layers,
        r.force_ratio_to_shaebani, r.attractive_fraction, csv_pair(r.tail_alpha),
        csv_pair(r.tail_f0), r.source, r.base_height_m, r.parameters, csv_pair(r.W_mid_m));
  return s;
}

} // namespace splitbottom
