#include "splitbottom/reports/band_report.hpp"

#include "io/json_input.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <ostream>
#include <stdexcept>

namespace splitbottom {
namespace {

nlohmann::json fit_json(const FitResult &fit)
{
  nlohmann::json j;
  j["status"] = std::string(to_string(fit.status));
  if (!fit.ok()) {
    j["reason"] = fit.reason;
    return j;
  }
  nlohmann::json params = nlohmann::json::object();
  for (const auto &p : fit.parameters) params[p.name] = {{"value", p.value}, {"error", p.error}};
  j["parameters"] = std::move(params);
  j["chi2"] = fit.chi2;
  j["dof"] = fit.dof;
  j["sigma_scale"] = fit.sigma_scale == SigmaScale::relative ? "relative" : "absolute";
  return j;
}

std::string csv_quote(const std::string &s)
{
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

} // namespace

BandAnalysisOptions parse_band_options_json(std::istream &in, const std::string &source_name)
{
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw std::runtime_error(fmt::format("{}: not a JSON object", source_name));
  auto number = [&](const char *key) { return detail::json_number(j, key, source_name); };
  BandAnalysisOptions o;
  o.H_m = number("H_m");
  o.Rs_m = number("Rs_m");
  o.base_height_m = number("base_height_m");
  const auto range = j.find("z_over_H_range");
  if (range == j.end() || !range->is_array() || range->size() != 2 || !(*range)[0].is_number() ||
      !(*range)[1].is_number())
    throw std::runtime_error(fmt::format(
        "{}: no 'z_over_H_range' [zmin, zmax] (written by `sbtool fit --json`)", source_name));
  o.zmin_over_H = (*range)[0].get<double>();
  o.zmax_over_H = (*range)[1].get<double>();
  return o;
}

BandAnalysisOptions read_band_options_json(const std::filesystem::path &path)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open fit JSON", path.string()));
  return parse_band_options_json(in, path.string());
}

std::string band_analysis_json(const BandAnalysis &a)
{
  nlohmann::json j;
  j["H_m"] = a.H_m;
  j["base_height_m"] = a.base_height_m; // z0: the laws use z - z0 and H - z0
  j["Rs_m"] = a.Rs_m;
  j["z_over_H_range"] = {a.zmin_over_H, a.zmax_over_H};
  j["rows_fitted"] = a.rows_ok();
  j["rows_in_range"] = a.rows.size();
  j["rows_outside_range"] = a.rows_outside_range;
  nlohmann::json rows = nlohmann::json::array();
  for (const auto &row : a.rows) {
    nlohmann::json r = fit_json(row.erf);
    r["z_m"] = row.z_m;
    r["z_over_H"] = a.z_over_H(row.z_m);
    r["n_points"] = row.n_points;
    rows.push_back(std::move(r));
  }
  j["rows"] = std::move(rows);
  j["unger"] = fit_json(a.unger);
  j["ries"] = fit_json(a.ries);
  auto add_bootstrap = [](nlohmann::json &fit, const std::optional<BootstrapResult> &b) {
    if (!b) return;
    nlohmann::json bj{{"status", std::string(to_string(b->status))},
                      {"block", b->block},
                      {"resamples", b->resamples},
                      {"resamples_ok", b->resamples_ok}};
    if (b->ok())
      for (const auto &p : b->errors) bj["errors"][p.name] = p.error;
    else
      bj["reason"] = b->reason;
    fit["bootstrap"] = bj;
  };
  add_bootstrap(j["unger"], a.unger_bootstrap);
  add_bootstrap(j["ries"], a.ries_bootstrap);
  return j.dump(2);
}

void write_band_rows_csv(std::ostream &out, const BandAnalysis &a)
{
  out << "z,z_over_H,status,A1,A1_err,A2,A2_err,Rc,Rc_err,W,W_err,chi2,dof,reason\n";
  for (const auto &row : a.rows) {
    out << fmt::format("{},{},{}", row.z_m, a.z_over_H(row.z_m), to_string(row.erf.status));
    for (const char *name : {"A1", "A2", "Rc", "W"}) {
      if (const auto *p = row.erf.find(name))
        out << fmt::format(",{},{}", p->value, p->error);
      else
        out << ",,";
    }
    if (row.erf.ok())
      out << fmt::format(",{},{},", row.erf.chi2, row.erf.dof);
    else
      out << ",,," << csv_quote(row.erf.reason);
    out << '\n';
  }
}

std::string band_analysis_summary(const BandAnalysis &a)
{
  std::string s;
  s += fmt::format("H = {:.5g} m, base z0 = {:.5g} m (laws in z - z0, depth {:.5g} m), Rs = "
                   "{:.5g} m, z/H range [{:g}, {:g}]: {} of {} rows fitted",
                   a.H_m, a.base_height_m, a.depth_m(), a.Rs_m, a.zmin_over_H, a.zmax_over_H,
                   a.rows_ok(), a.rows.size());
  if (a.rows_outside_range > 0)
    s += fmt::format(" ({} rows outside the range)", a.rows_outside_range);
  s += "\n\n";
  // Header cells sit over the values (10 wide) followed by room for "+- error" (12 wide).
  s += fmt::format("{:>9} {:>6}  {:<14} {:>10}{:12} {:>10}{:12} {:>9}\n", "z [m]", "z/H", "status",
                   "Rc [m]", "", "W [m]", "", "chi2/dof");
  for (const auto &row : a.rows) {
    s += fmt::format("{:>9.5f} {:>6.3f}  {:<14}", row.z_m, a.z_over_H(row.z_m),
                     to_string(row.erf.status));
    if (row.erf.ok()) {
      const auto &Rc = row.erf.at("Rc");
      const auto &W = row.erf.at("W");
      s += fmt::format(" {:>10.6f} +- {:<8.2g} {:>10.6f} +- {:<8.2g} {:>9.3f}\n", Rc.value,
                       Rc.error, W.value, W.error, row.erf.reduced_chi2());
    } else {
      s += "  " + row.erf.reason + "\n";
    }
  }
  s += "\n";
  if (a.unger.ok()) {
    const auto &beta = a.unger.at("beta");
    s += fmt::format("Unger: beta = {:.4f} +- {:.4f}  (chi2/dof = {:.3f}, dof = {})\n", beta.value,
                     beta.error, a.unger.reduced_chi2(), a.unger.dof);
  } else {
    s += fmt::format("Unger: failed ({}): {}\n", to_string(a.unger.status), a.unger.reason);
  }
  if (a.ries.ok()) {
    const auto &Wtop = a.ries.at("Wtop");
    const auto &gamma = a.ries.at("gamma");
    s += fmt::format("Ries:  Wtop = {:.5f} +- {:.5f} m, gamma = {:.4f} +- {:.4f}  (chi2/dof = "
                     "{:.3f}, dof = {})\n",
                     Wtop.value, Wtop.error, gamma.value, gamma.error, a.ries.reduced_chi2(),
                     a.ries.dof);
  } else {
    s += fmt::format("Ries:  failed ({}): {}\n", to_string(a.ries.status), a.ries.reason);
  }
  for (const auto *b : {&a.unger_bootstrap, &a.ries_bootstrap}) {
    if (!*b) continue;
    const auto &boot = **b;
    s += fmt::format("{} block bootstrap ({} of {} resamples, blocks of {} rows): ",
                     b == &a.unger_bootstrap ? "Unger" : "Ries ", boot.resamples_ok, boot.resamples,
                     boot.block);
    if (boot.ok())
      for (const auto &p : boot.errors) s += fmt::format("{} +- {:.4g}  ", p.name, p.error);
    else
      s += fmt::format("failed ({}): {}", to_string(boot.status), boot.reason);
    s += "\n";
  }

  return s;
}

} // namespace splitbottom
