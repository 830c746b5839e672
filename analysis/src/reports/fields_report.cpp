#include "splitbottom/reports/fields_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <ostream>
#include <stdexcept>

namespace splitbottom {
namespace {

nlohmann::json height_json(const FillingHeight &h)
{
  nlohmann::json j;
  j["status"] = std::string(to_string(h.status));
  if (!h.ok()) {
    j["reason"] = h.reason;
    return j;
  }
  j["H_m"] = h.H_m;
  j["bulk_density_kg_per_m3"] = h.bulk_density_kg_per_m3;
  j["bulk_rows"] = h.bulk_rows;
  return j;
}

std::string steps_text(const AxisymmetricFields &f)
{
  std::string s = fmt::format("steps {}-{}", f.first_timestep, f.last_timestep);
  if (f.timestep_s > 0.0)
    s += fmt::format(" (t = {:.6g}-{:.6g} s)", f.first_timestep * f.timestep_s,
                     f.last_timestep * f.timestep_s);
  return s;
}

std::string height_text(const FillingHeight &h)
{
  if (!h.ok()) return fmt::format("H: not found ({}: {})", to_string(h.status), h.reason);
  return fmt::format("H = {:.6g} m (half of the bulk density {:.6g} kg/m^3, the median of {} rows)",
                     h.H_m, h.bulk_density_kg_per_m3, h.bulk_rows);
}

} // namespace

void write_fields_csv(std::ostream &out, const AxisymmetricFields &f, double min_sigma)
{
  const auto profile = to_profile(f, min_sigma); // validates min_sigma
  out << fmt::format("# time-averaged fields of {}\n", f.source);
  out << fmt::format("# {} of {} blocks, {}; rotation rate {} rad/s\n", f.blocks_used,
                     f.blocks_in_file, steps_text(f), f.rotation_rate_rad_per_s);
  out << fmt::format("# {} of {} bins kept (occupied in >= {} blocks); sigma >= {}\n",
                     f.bins_kept(), f.bins_total, f.min_blocks, min_sigma);
  out << "# units: r, z [m]; omega, sigma [-]; v_phi [m/s]; density [kg/m^3]; count [grains]\n";
  out << "r,z,omega,sigma,v_phi,density,count,n_blocks\n";
  for (std::size_t i = 0; i < f.bins.size(); ++i) {
    const auto &b = f.bins[i];
    out << fmt::format("{},{},{},{},{},{},{},{}\n", b.r_m, b.z_m, b.omega, profile[i].sigma,
                       b.v_phi_m_per_s, b.density_kg_per_m3, b.mean_count, b.n_blocks);
  }
}

void write_fields_csv(const std::filesystem::path &path, const AxisymmetricFields &f,
                      double min_sigma)
{
  std::ofstream out(path);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", path.string()));
  write_fields_csv(out, f, min_sigma);
  out.flush();
  if (!out) throw std::runtime_error(fmt::format("{}: write failed", path.string()));
}

std::string axisymmetric_fields_json(const AxisymmetricFields &f)
{
  nlohmann::json j;
  j["source"] = f.source;
  j["rotation_rate_rad_per_s"] = f.rotation_rate_rad_per_s;
  j["timestep_s"] = f.timestep_s;
  nlohmann::json blocks;
  blocks["in_file"] = f.blocks_in_file;
  blocks["skipped"] = f.blocks_skipped;
  blocks["used"] = f.blocks_used;
  blocks["first_timestep"] = f.first_timestep;
  blocks["last_timestep"] = f.last_timestep;
  if (f.timestep_s > 0.0) {
    blocks["first_time_s"] = f.first_timestep * f.timestep_s;
    blocks["last_time_s"] = f.last_timestep * f.timestep_s;
  }
  if (f.dropped_block)
    blocks["dropped_incomplete_block"] = {{"line", f.dropped_block->line},
                                          {"reason", f.dropped_block->reason}};
  j["blocks"] = std::move(blocks);
  j["bins"] = {{"total", f.bins_total},
               {"kept", f.bins_kept()},
               {"never_occupied", f.bins_never_occupied},
               {"too_few_blocks", f.bins_too_few_blocks},
               {"min_blocks", f.min_blocks}};
  j["filling_height"] = height_json(f.filling_height);
  nlohmann::json rows = nlohmann::json::array();
  for (const auto &row : f.density_profile)
    rows.push_back({{"z_m", row.z_m}, {"density_kg_per_m3", row.density_kg_per_m3}});
  j["density_profile"] = std::move(rows);
  return j.dump(2);
}

std::string axisymmetric_fields_summary(const AxisymmetricFields &f)
{
  std::string s = fmt::format("chunks: {} ({} blocks{})\n", f.source, f.blocks_in_file,
                              f.dropped_block ? ", incomplete last block dropped" : "");
  s += fmt::format("blocks used: {} (skipped {}), {}\n", f.blocks_used, f.blocks_skipped,
                   steps_text(f));
  s += fmt::format("bins kept: {} of {} (never occupied {}, occupied in fewer than {} blocks {})\n",
                   f.bins_kept(), f.bins_total, f.bins_never_occupied, f.min_blocks,
                   f.bins_too_few_blocks);
  s += height_text(f.filling_height) + "\n";
  return s;
}

FillingHeight parse_filling_height_json(std::istream &in, const std::string &source)
{
  auto fail = [&](const std::string &problem) -> FillingHeight {
    throw std::runtime_error(fmt::format("{}: {}", source, problem));
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception &e) {
    return fail(fmt::format("not valid JSON ({})", e.what()));
  }
  if (!j.is_object() || !j.contains("filling_height") || !j["filling_height"].is_object())
    return fail("no \"filling_height\" object (not written by sbtool fields?)");
  const auto &h = j["filling_height"];
  if (!h.contains("status") || !h["status"].is_string())
    return fail("\"filling_height\" has no \"status\"");
  const auto status = h["status"].get<std::string>();

  FillingHeight out;
  for (auto s : {HeightStatus::ok, HeightStatus::no_material, HeightStatus::too_few_rows,
                 HeightStatus::no_surface}) {
    if (to_string(s) != status) continue;
    out.status = s;
    if (s != HeightStatus::ok) {
      out.reason = h.contains("reason") && h["reason"].is_string() ? h["reason"].get<std::string>()
                                                                   : std::string(to_string(s));
      return out;
    }
    const bool numbers = h.contains("H_m") && h["H_m"].is_number() &&
                         h.contains("bulk_density_kg_per_m3") &&
                         h["bulk_density_kg_per_m3"].is_number();
    if (!numbers) return fail("\"filling_height\" is ok but lacks H_m or its bulk density");
    out.H_m = h["H_m"].get<double>();
    out.bulk_density_kg_per_m3 = h["bulk_density_kg_per_m3"].get<double>();
    if (h.contains("bulk_rows") && h["bulk_rows"].is_number_unsigned())
      out.bulk_rows = h["bulk_rows"].get<std::size_t>();
    if (!(out.H_m > 0.0) || !std::isfinite(out.H_m))
      return fail(fmt::format("\"filling_height\" has H_m = {}, not a height > 0", out.H_m));
    return out;
  }
  return fail(fmt::format("unknown filling_height status '{}'", status));
}

FillingHeight read_filling_height_json(const std::filesystem::path &path)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open fields JSON", path.string()));
  return parse_filling_height_json(in, path.string());
}

} // namespace splitbottom
