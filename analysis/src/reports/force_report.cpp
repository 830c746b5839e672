#include "splitbottom/reports/force_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <ostream>

namespace splitbottom {
namespace {

nlohmann::json stress_json(const ContactStress &s)
{
  return {{"volume_m3", s.volume_m3},
          {"frames", s.frames},
          {"n_contacts", s.n_contacts},
          {"n_grains", s.n_grains},
          {"pressure_Pa", s.pressure_Pa},
          {"stress_Pa", s.stress_Pa},
          {"solid_fraction", s.solid_fraction},
          {"coordination", s.coordination},
          {"mean_radius_m", s.mean_radius_m},
          {"mean_radius2_m2", s.mean_radius2_m2},
          {"mean_branch_length_m", s.mean_branch_length_m},
          {"g2", s.g2},
          {"mean_force_N", s.mean_force_N},
          {"shaebani_mean_force_N", s.shaebani_mean_force_N}};
}

nlohmann::json pdf_json(const ForcePdf &pdf)
{
  nlohmann::json bins = nlohmann::json::array();
  for (const auto &b : pdf.bins)
    bins.push_back({{"lo", b.lo},
                    {"hi", b.hi},
                    {"count", b.count},
                    {"density", b.density},
                    {"error", b.error}});
  return {{"n_samples", pdf.n_samples}, {"bin_width", pdf.bin_width}, {"bins", bins}};
}

nlohmann::json fit_json(const FitResult &fit)
{
  nlohmann::json j{{"status", std::string(to_string(fit.status))}};
  if (!fit.ok()) {
    j["reason"] = fit.reason;
    return j;
  }
  for (const auto &p : fit.parameters)
    j["parameters"][p.name] = {{"value", p.value}, {"error", p.error}};
  j["chi2"] = fit.chi2; // the Poisson deviance
  j["dof"] = fit.dof;
  return j;
}

std::string status_text(MeasureStatus status, const std::string &reason)
{
  return fmt::format("{}: {}", to_string(status), reason);
}

} // namespace

std::string bond_summary(const GlobalBondNumber &g, const std::vector<LocalBondNumber> &local)
{
  std::string s;
  if (g.ok())
    s += fmt::format(
        "global Bond number Bo = {:.4g} +- {:.2g}\n  f_m = {:.4g} N at delta^p_max = {:.4g} m "
        "(<a> = {:.4g} m over {} grains)\n  <f> = {:.4g} N over {} contacts with z < "
        "{:.4g} m, {} snapshot(s)\n",
        g.bond_number, g.bond_number_error, g.pulloff_force_N, g.plastic_limit_overlap_m,
        g.mean_radius_m, g.n_grains, g.mean_force_N, g.n_contacts, g.layer_top_m, g.frames);
  else
    s += "global Bond number: " + status_text(g.status, g.reason) + "\n";
  if (local.empty()) return s;
  s += fmt::format("\nlocal Bond numbers\n{:>22} {:>8} {:>10} {:>11} {:>8} {:>8} {:>8}\n",
                   "region z [m]", "contacts", "p [Pa]", "<f> [N]", "Bo^s_l", "Bo^a_l", "p/p_max");
  for (const auto &b : local) {
    s += fmt::format("{:>22} ", b.region.substr(0, b.region.find(" m") + 2));
    if (b.ok())
      s += fmt::format("{:>8} {:>10.4g} {:>11.4g} {:>8.4g} {:>8.4g} {:>8.3g}\n",
                       b.stress.n_contacts, b.stress.pressure_Pa, b.stress.mean_force_N,
                       b.simulation_bond_number, b.analytical_bond_number, b.p_over_p_max);
    else
      s += status_text(b.status, b.reason) + "\n";
  }
  return s;
}

std::string bond_json(const GlobalBondNumber &g, const std::vector<LocalBondNumber> &local)
{
  nlohmann::json j;
  auto &gj = j["global"];
  gj["status"] = std::string(to_string(g.status));
  if (g.ok()) {
    gj["bond_number"] = g.bond_number;
    gj["bond_number_error"] = g.bond_number_error;
    gj["pulloff_force_N"] = g.pulloff_force_N;
    gj["plastic_limit_overlap_m"] = g.plastic_limit_overlap_m;
    gj["mean_radius_m"] = g.mean_radius_m;
    gj["n_grains"] = g.n_grains;
    gj["layer_top_m"] = g.layer_top_m;
    gj["n_contacts"] = g.n_contacts;
    gj["mean_force_N"] = g.mean_force_N;
    gj["frames"] = g.frames;
  } else {
    gj["reason"] = g.reason;
  }
  j["local"] = nlohmann::json::array();
  for (const auto &b : local) {
    nlohmann::json l{{"region", b.region}, {"status", std::string(to_string(b.status))}};
    if (b.ok()) {
      l["stress"] = stress_json(b.stress);
      l["mean_pulloff_force_N"] = b.mean_pulloff_force_N;
      l["strongest_pulloff_force_N"] = b.strongest_pulloff_force_N;
      l["simulation_bond_number"] = b.simulation_bond_number;
      l["mean_reduced_radius_m"] = b.mean_reduced_radius_m;
      l["plastic_limit_overlap_m"] = b.plastic_limit_overlap_m;
      l["representative_area_m2"] = b.representative_area_m2;
      l["p_max_Pa"] = b.p_max_Pa;
      l["p_over_p_max"] = b.p_over_p_max;
      l["analytical_pulloff_force_N"] = b.analytical_pulloff_force_N;
      l["analytical_bond_number"] = b.analytical_bond_number;
    } else {
      l["reason"] = b.reason;
    }
    j["local"].push_back(std::move(l));
  }
  return j.dump(2);
}

std::string force_statistics_summary(const std::vector<ForceStatistics> &regions)
{
  std::string s;
  for (const auto &r : regions) {
    s += r.region + ": ";
    if (!r.ok()) {
      s += status_text(r.status, r.reason) + "\n";
      continue;
    }
    s += fmt::format("{} contacts, {} grains, {} snapshot(s)\n", r.n_contacts, r.stress.n_grains,
                     r.stress.frames);
    s += fmt::format("  p = {:.4g} Pa, phi = {:.3f}, C = {:.3f}, g2 = {:.3f}\n",
                     r.stress.pressure_Pa, r.stress.solid_fraction, r.stress.coordination,
                     r.stress.g2);
    s += fmt::format("  <f> = {:.4g} N, Shaebani {:.4g} N (ratio {:.3f})\n", r.mean_force_N,
                     r.shaebani_mean_force_N,
                     r.shaebani_mean_force_N > 0 ? r.mean_force_N / r.shaebani_mean_force_N : 0.0);
    s += fmt::format("  <f_pos> = {:.4g} N ({:.1f}% repulsive), <f_neg> = {:.4g} N ({:.1f}% "
                     "attractive), <delta>/delta^p_max = {:.4g}\n",
                     r.mean_positive_force_N, 100 * r.fraction_repulsive, r.mean_negative_force_N,
                     100 * r.fraction_attractive, r.mean_overlap_over_plastic_limit);
    if (r.tail.ok())
      s += fmt::format("  tail f/<f> > 1: alpha = {:.3f} +- {:.3f}, f0 = {:.3f} +- {:.3f}\n",
                       r.tail.value("alpha"), r.tail.error("alpha"), r.tail.value("f0"),
                       r.tail.error("f0"));
    else
      s += fmt::format("  tail fit: {} ({})\n", to_string(r.tail.status), r.tail.reason);
    if (r.directions) {
      s += "  directions (|n_c . n| >= " + fmt::format("{:g}", r.directions->threshold) + "):";
      for (const auto &d : r.directions->directions)
        s += fmt::format(" {} {} contacts, <f> - <f>_all = {:.4g} N;", to_string(d.direction),
                         d.contacts.size(), d.relative_mean_force_N);
      if (r.directions->n_without_gradient > 0)
        s += fmt::format(" {} without a gradient", r.directions->n_without_gradient);
      s += "\n";
    }
  }
  return s;
}

void write_force_statistics_csv(std::ostream &out, const std::vector<ForceStatistics> &regions)
{
  out << "region,status,n_contacts,n_grains,frames,pressure_Pa,solid_fraction,coordination,g2,"
         "mean_force_N,shaebani_mean_force_N,mean_positive_force_N,mean_negative_force_N,"
         "fraction_repulsive,fraction_attractive,mean_overlap_over_plastic_limit,tail_status,"
         "alpha,alpha_err,f0,f0_err,n_compressive,rel_force_compressive_N,n_tensile,"
         "rel_force_tensile_N,n_neutral,rel_force_neutral_N,reason\n";
  for (const auto &r : regions) {
    out << '"' << r.region << "\"," << to_string(r.status) << ',';
    if (r.ok())
      out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},", r.n_contacts,
                         r.stress.n_grains, r.stress.frames, r.stress.pressure_Pa,
                         r.stress.solid_fraction, r.stress.coordination, r.stress.g2,
                         r.mean_force_N, r.shaebani_mean_force_N, r.mean_positive_force_N,
                         r.mean_negative_force_N, r.fraction_repulsive, r.fraction_attractive,
                         r.mean_overlap_over_plastic_limit);
    else
      out << std::string(14, ',');
    out << to_string(r.tail.status) << ',';
    if (r.tail.ok())
      out << fmt::format("{},{},{},{},", r.tail.value("alpha"), r.tail.error("alpha"),
                         r.tail.value("f0"), r.tail.error("f0"));
    else
      out << ",,,,";
    for (int k = 0; k < 3; ++k) {
      if (r.directions)
        out << fmt::format("{},{},", r.directions->directions[k].contacts.size(),
                           r.directions->directions[k].relative_mean_force_N);
      else
        out << ",,";
    }
    std::string reason = r.ok() ? std::string() : r.reason;
    for (auto &c : reason)
      if (c == '"') c = '\'';
    out << '"' << reason << "\"\n";
  }
}

std::string force_statistics_json(const std::vector<ForceStatistics> &regions)
{
  nlohmann::json j = nlohmann::json::array();
  for (const auto &r : regions) {
    nlohmann::json o{{"region", r.region}, {"status", std::string(to_string(r.status))}};
    if (!r.ok()) o["reason"] = r.reason;
    if (r.stress.ok()) o["stress"] = stress_json(r.stress);
    if (r.ok()) {
      o["n_contacts"] = r.n_contacts;
      o["mean_force_N"] = r.mean_force_N;
      o["shaebani_mean_force_N"] = r.shaebani_mean_force_N;
      o["mean_positive_force_N"] = r.mean_positive_force_N;
      o["mean_negative_force_N"] = r.mean_negative_force_N;
      o["fraction_repulsive"] = r.fraction_repulsive;
      o["fraction_attractive"] = r.fraction_attractive;
      o["mean_overlap_over_plastic_limit"] = r.mean_overlap_over_plastic_limit;
      o["pdf"] = pdf_json(r.pdf);
      o["tail"] = fit_json(r.tail);
      if (r.directions) {
        nlohmann::json d{{"threshold", r.directions->threshold},
                         {"n_without_gradient", r.directions->n_without_gradient}};
        for (const auto &dir : r.directions->directions)
          d[to_string(dir.direction)] = {{"n_contacts", dir.contacts.size()},
                                         {"mean_force_N", dir.mean_force_N},
                                         {"relative_mean_force_N", dir.relative_mean_force_N},
                                         {"pdf", pdf_json(dir.pdf)}};
        o["directions"] = std::move(d);
      }
    }
    j.push_back(std::move(o));
  }
  return j.dump(2);
}

} // namespace splitbottom
