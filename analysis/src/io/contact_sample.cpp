#include "splitbottom/io/contact_sample.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <unordered_map>

namespace splitbottom {

std::array<double, 3> ContactSample::unit_normal() const
{
  const double d =
      std::sqrt(branch_m[0] * branch_m[0] + branch_m[1] * branch_m[1] + branch_m[2] * branch_m[2]);
  return {branch_m[0] / d, branch_m[1] / d, branch_m[2] / d};
}

std::array<double, 3> ContactSample::centre2_m() const
{
  const auto n = unit_normal();
  const double back = radius2_m - 0.5 * overlap_m;
  return {point_m[0] - n[0] * back, point_m[1] - n[1] * back, point_m[2] - n[2] * back};
}

ContactSet make_contact_set(const ContactFrame &contacts, const ParticleFrame &particles,
                            std::int64_t mobile_type)
{
  if (contacts.timestep != particles.timestep)
    throw std::runtime_error(fmt::format("{} (step {}) and {} (step {}) are different snapshots",
                                         contacts.source, contacts.timestep, particles.source,
                                         particles.timestep));
  std::unordered_map<std::int64_t, std::size_t> index;
  index.reserve(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) index.emplace(particles.id[i], i);

  ContactSet set;
  set.sources.push_back(contacts.source);
  set.frames = 1;
  std::vector<std::size_t> counts(particles.size(), 0);
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    if (!contacts.touching(k)) continue;
    const auto i1 = index.find(contacts.id1[k]), i2 = index.find(contacts.id2[k]);
    if (i1 == index.end() || i2 == index.end())
      throw std::runtime_error(
          fmt::format("{}: contact row {} ({} - {}): grain {} is not in the particle frame {}",
                      contacts.source, k, contacts.id1[k], contacts.id2[k],
                      i1 == index.end() ? contacts.id1[k] : contacts.id2[k], particles.source));
    const std::size_t p2 = i2->second;
    if (mobile_type != 0 && particles.type[i1->second] != mobile_type &&
        particles.type[p2] != mobile_type) {
      ++set.wall_pairs_left_out;
      continue;
    }
    ContactSample c;
    c.id1 = contacts.id1[k];
    c.id2 = contacts.id2[k];
    c.branch_m = {contacts.dx_m[k], contacts.dy_m[k], contacts.dz_m[k]};
    const double length = std::sqrt(c.branch_m[0] * c.branch_m[0] + c.branch_m[1] * c.branch_m[1] +
                                    c.branch_m[2] * c.branch_m[2]);
    if (!(length > 0.0))
      throw std::runtime_error(fmt::format("{}: contact row {} ({} - {}) has zero length",
                                           contacts.source, k, c.id1, c.id2));
    c.distance_m = contacts.distance_m[k];
    c.radius1_m = particles.radius_m[i1->second];
    c.radius2_m = particles.radius_m[p2];
    c.overlap_m = c.radius1_m + c.radius2_m - c.distance_m;
    const auto n = c.unit_normal();
    const double to_point = c.radius2_m - 0.5 * c.overlap_m;
    c.point_m = {particles.x_m[p2] + n[0] * to_point, particles.y_m[p2] + n[1] * to_point,
                 particles.z_m[p2] + n[2] * to_point};
    c.normal_force_N =
        contacts.fnx_N[k] * n[0] + contacts.fny_N[k] * n[1] + contacts.fnz_N[k] * n[2];
    c.force_N = {contacts.fnx_N[k] + contacts.ftx_N[k], contacts.fny_N[k] + contacts.fty_N[k],
                 contacts.fnz_N[k] + contacts.ftz_N[k]};
    c.max_overlap_m = contacts.max_overlap_m[k];
    c.pulloff_force_N = contacts.pulloff_force_N[k];
    c.branch = contacts.branch[k];
    set.contacts.push_back(c);
    ++counts[i1->second];
    ++counts[p2];
  }
  set.grains.reserve(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i)
    set.grains.push_back({particles.id[i],
                          particles.type[i],
                          particles.radius_m[i],
                          {particles.x_m[i], particles.y_m[i], particles.z_m[i]},
                          counts[i]});
  return set;
}

void append(ContactSet &into, const ContactSet &more)
{
  into.sources.insert(into.sources.end(), more.sources.begin(), more.sources.end());
  into.frames += more.frames;
  into.wall_pairs_left_out += more.wall_pairs_left_out;
  into.contacts.insert(into.contacts.end(), more.contacts.begin(), more.contacts.end());
  into.grains.insert(into.grains.end(), more.grains.begin(), more.grains.end());
}

} // namespace splitbottom
