#include "splitbottom/contacts/contact_region.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace splitbottom {

std::optional<double> BandGeometry::centre_m(double z_m) const
{
  return unger_band_centre(z_m - base_height_m, beta, H_m - base_height_m, Rs_m);
}

std::optional<double> BandGeometry::width_m(double z_m) const
{
  if (!(z_m >= base_height_m && z_m <= H_m)) return std::nullopt;
  return ries_width(z_m - base_height_m, Wtop_m, gamma, H_m - base_height_m);
}

namespace {

double median_sign(std::vector<double> values)
{
  if (values.empty()) return 1.0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2] < 0.0 ? -1.0 : 1.0;
}

} // namespace

BandGeometry band_geometry(const BandAnalysis &analysis)
{
  if (!analysis.ok())
    throw std::invalid_argument("band geometry: the Unger or Ries fit failed: " +
                                analysis.unger.reason + analysis.ries.reason);
  BandGeometry g;
  g.H_m = analysis.H_m;
  g.Rs_m = analysis.Rs_m;
  g.base_height_m = analysis.base_height_m;
  g.beta = analysis.unger.value("beta");
  g.Wtop_m = analysis.ries.value("Wtop");
  g.gamma = analysis.ries.value("gamma");
  std::vector<double> A2;
  for (const auto &row : analysis.rows)
    if (row.erf.ok()) A2.push_back(row.erf.value("A2"));
  g.step_sign = median_sign(A2);
  return g;
}

BandGeometry parse_band_geometry_json(std::istream &in, const std::string &source)
{
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception &e) {
    throw std::runtime_error(fmt::format("{}: not a JSON file: {}", source, e.what()));
  }
  auto need = [&](const nlohmann::json &obj, const char *key,
                  const std::string &where) -> const nlohmann::json & {
    if (!obj.is_object() || !obj.contains(key))
      throw std::runtime_error(
          fmt::format("{}: no '{}'{} (is this `sbtool fit --json` output?)", source, key, where));
    return obj.at(key);
  };
  auto number = [&](const nlohmann::json &v, const std::string &what) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw std::runtime_error(fmt::format("{}: {} is not a finite number", source, what));
    return v.get<double>();
  };
  auto fit_parameter = [&](const char *fit, const char *name) {
    const auto &f = need(j, fit, "");
    const auto status = f.value("status", std::string("missing"));
    if (status != "ok")
      throw std::runtime_error(fmt::format("{}: the {} fit failed ({}): {}", source, fit, status,
                                           f.value("reason", std::string())));
    const auto &p = need(need(f, "parameters", std::string(" in ") + fit), name,
                         std::string(" in ") + fit + ".parameters");
    return number(need(p, "value", std::string(" in ") + fit + "." + name),
                  std::string(fit) + "." + name);
  };
  BandGeometry g;
  g.H_m = number(need(j, "H_m", ""), "H_m");
  g.Rs_m = number(need(j, "Rs_m", ""), "Rs_m");
  // fits written before the base height was recorded measured z from the floor
  g.base_height_m = j.contains("base_height_m") ? number(j["base_height_m"], "base_height_m") : 0.0;
  g.beta = fit_parameter("unger", "beta");
  g.Wtop_m = fit_parameter("ries", "Wtop");
  g.gamma = fit_parameter("ries", "gamma");
  std::vector<double> A2;
  if (j.contains("rows") && j["rows"].is_array())
    for (const auto &row : j["rows"])
      if (row.value("status", std::string()) == "ok" && row.contains("parameters") &&
          row["parameters"].contains("A2"))
        A2.push_back(number(row["parameters"]["A2"].at("value"), "rows[].A2"));
  g.step_sign = median_sign(A2);
  if (!(g.H_m > 0.0) || !(g.Rs_m > g.H_m) || !(g.beta > 0.0) || !(g.Wtop_m > 0.0))
    throw std::runtime_error(fmt::format("{}: H = {} m, Rs = {} m, beta = {}, Wtop = {} m do not "
                                         "describe a band (need 0 < H < Rs, beta, Wtop > 0)",
                                         source, g.H_m, g.Rs_m, g.beta, g.Wtop_m));
  return g;
}

BandGeometry read_band_geometry_json(const std::filesystem::path &path)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open fit JSON", path.string()));
  return parse_band_geometry_json(in, path.string());
}

const char *to_string(BandSide side)
{
  switch (side) {
  case BandSide::all:
    return "all";
  case BandSide::inside:
    return "inside";
  case BandSide::outside:
    return "outside";
  }
  return "?";
}

void ContactRegion::validate() const
{
  if (!(z_max_m > z_min_m) || !(r_max_m > r_min_m) || r_min_m < 0.0)
    throw std::invalid_argument(fmt::format("region: empty range z [{}, {}) m, r [{}, {}] m",
                                            z_min_m, z_max_m, r_min_m, r_max_m));
  if (side != BandSide::all && !band)
    throw std::invalid_argument(
        fmt::format("region: '{}' the band needs the band geometry", to_string(side)));
  if (sectors < 1)
    throw std::invalid_argument(fmt::format("region: sectors = {} must be >= 1", sectors));
}

bool ContactRegion::contains(double r_m, double z_m) const
{
  if (!(z_m >= z_min_m && z_m < z_max_m && r_m >= r_min_m && r_m <= r_max_m)) return false;
  if (side == BandSide::all) return true;
  const auto Rc = band->centre_m(z_m);
  const auto W = band->width_m(z_m);
  if (!Rc || !W) return false; // outside 0 <= z <= H the band is not defined
  const bool inside = std::abs(r_m - *Rc) < *W;
  return side == BandSide::inside ? inside : !inside;
}

double ContactRegion::volume_m3(std::size_t slices) const
{
  // a sector holds 1 / sectors of each annulus
  const double pi = std::acos(-1.0) / static_cast<double>(sectors);
  auto ring = [&](double lo, double hi) {
    lo = std::max(lo, r_min_m), hi = std::min(hi, r_max_m);
    return hi > lo ? pi * (hi * hi - lo * lo) : 0.0;
  };
  if (side == BandSide::all) return ring(r_min_m, r_max_m) * (z_max_m - z_min_m);
  const double dz = (z_max_m - z_min_m) / static_cast<double>(slices);
  double volume = 0.0;
  for (std::size_t i = 0; i < slices; ++i) {
    const double z = z_min_m + (static_cast<double>(i) + 0.5) * dz;
    const auto Rc = band->centre_m(z);
    const auto W = band->width_m(z);
    if (!Rc || !W) continue;
    const double in = ring(*Rc - *W, *Rc + *W);
    volume += (side == BandSide::inside ? in : ring(r_min_m, r_max_m) - in) * dz;
  }
  return volume;
}

std::string ContactRegion::description() const
{
  std::string s = fmt::format("z in [{:.5g}, {:.5g}) m", z_min_m, z_max_m);
  if (side == BandSide::inside) s += ", inside the band";
  if (side == BandSide::outside) s += ", outside the band";
  return s;
}

ContactSet select(const ContactSet &set, const ContactRegion &region)
{
  region.validate();
  ContactSet out;
  out.sources = set.sources;
  out.frames = set.frames;
  for (const auto &c : set.contacts)
    if (region.contains(c.r_m(), c.z_m())) out.contacts.push_back(c);
  for (const auto &g : set.grains)
    if (region.contains(g.r_m(), g.x_m[2])) out.grains.push_back(g);
  return out;
}

} // namespace splitbottom
