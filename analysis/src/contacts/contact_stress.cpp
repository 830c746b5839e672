#include "splitbottom/contacts/contact_stress.hpp"

#include <fmt/format.h>

#include <cmath>

namespace splitbottom {

ContactStress contact_stress(const ContactSet &region, double volume_m3)
{
  ContactStress s;
  s.volume_m3 = volume_m3;
  s.frames = region.frames;
  s.n_contacts = region.contacts.size();
  s.n_grains = region.grains.size();
  if (!(volume_m3 > 0.0) || !std::isfinite(volume_m3) || region.frames == 0) {
    s.reason = fmt::format("region volume {} m^3 over {} snapshots: need a volume > 0 and at "
                           "least one snapshot",
                           volume_m3, region.frames);
    return s;
  }
  if (region.contacts.empty() || region.grains.empty()) {
    s.status = MeasureStatus::no_contacts;
    s.reason = fmt::format("{} contacts and {} grains in the region", region.contacts.size(),
                           region.grains.size());
    return s;
  }
  const double pi = std::acos(-1.0);
  const double total_volume = volume_m3 * static_cast<double>(region.frames);
  double f_sum = 0.0, l_sum = 0.0;
  for (const auto &c : region.contacts) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) s.stress_Pa[3 * i + j] += c.force_N[i] * c.branch_m[j];
    f_sum += c.normal_force_N;
    l_sum += std::sqrt(c.branch_m[0] * c.branch_m[0] + c.branch_m[1] * c.branch_m[1] +
                       c.branch_m[2] * c.branch_m[2]);
  }
  for (auto &v : s.stress_Pa) v /= total_volume;
  s.pressure_Pa = (s.stress_Pa[0] + s.stress_Pa[4] + s.stress_Pa[8]) / 3.0;
  const double nc = static_cast<double>(region.contacts.size());
  s.mean_force_N = f_sum / nc;
  s.mean_branch_length_m = l_sum / nc;

  double a1 = 0.0, a2 = 0.0, a3 = 0.0, contacts = 0.0;
  for (const auto &g : region.grains) {
    a1 += g.radius_m;
    a2 += g.radius_m * g.radius_m;
    a3 += g.radius_m * g.radius_m * g.radius_m;
    contacts += static_cast<double>(g.n_contacts);
  }
  const double ng = static_cast<double>(region.grains.size());
  s.mean_radius_m = a1 / ng;
  s.mean_radius2_m2 = a2 / ng;
  s.solid_fraction = 4.0 / 3.0 * pi * a3 / total_volume;
  s.coordination = contacts / ng;
  s.g2 = 0.5 * s.mean_branch_length_m * (a2 / ng) / (a3 / ng);
  const double denominator = s.solid_fraction * s.coordination * s.g2;
  s.shaebani_mean_force_N =
      denominator > 0.0 ? 4.0 * pi * s.mean_radius2_m2 * s.pressure_Pa / denominator : 0.0;
  s.status = MeasureStatus::ok;
  return s;
}

} // namespace splitbottom
