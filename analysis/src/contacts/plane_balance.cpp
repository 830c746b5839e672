#include "splitbottom/contacts/plane_balance.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace splitbottom {

PlaneBalance plane_balance(const ParticleFrame &particles, const ContactSet &contacts, double z_m,
                           double g_m_per_s2, std::int64_t mobile_type)
{
  if (!(g_m_per_s2 > 0.0) || !std::isfinite(g_m_per_s2))
    throw std::invalid_argument(fmt::format("plane_balance: g = {} m/s^2 must be > 0", g_m_per_s2));
  if (!std::isfinite(z_m))
    throw std::invalid_argument(fmt::format("plane_balance: z = {} m is not finite", z_m));
  PlaneBalance b;
  b.z_m = z_m;
  std::unordered_map<std::int64_t, std::size_t> index;
  index.reserve(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    index.emplace(particles.id[i], i);
    if (particles.type[i] == mobile_type && particles.z_m[i] > z_m) {
      b.weight_N += g_m_per_s2 * particles.mass_kg[i];
      ++b.grains_above;
    }
  }
  if (b.grains_above == 0)
    throw std::invalid_argument(
        fmt::format("plane_balance: no grain of type {} above z = {} m in {}", mobile_type, z_m,
                    particles.source));
  auto grain = [&](std::int64_t id) {
    const auto it = index.find(id);
    if (it == index.end())
      throw std::runtime_error(
          fmt::format("plane_balance: grain {} of a contact is not in {}", id, particles.source));
    return it->second;
  };
  for (const auto &c : contacts.contacts) {
    const std::size_t i1 = grain(c.id1), i2 = grain(c.id2);
    const bool mobile1 = particles.type[i1] == mobile_type;
    const bool mobile2 = particles.type[i2] == mobile_type;
    if (!mobile1 && !mobile2) continue; // two glued grains: moved as prescribed
    const double z1 = particles.z_m[i1], z2 = particles.z_m[i2];
    const double fz1 = c.force_N[2]; // on id1; id2 feels -fz1
    if (mobile1 != mobile2) {        // a wall contact: the glued grain's force on the mobile one
      const bool one_moves = mobile1;
      const double z_mobile = one_moves ? z1 : z2;
      if (z_mobile > z_m) b.walls_N += one_moves ? fz1 : -fz1;
    }
    if ((z1 > z_m) == (z2 > z_m)) continue; // both on one side of the plane
    const double on_upper = z1 > z_m ? fz1 : -fz1;
    (mobile1 && mobile2 ? b.across_N : b.walls_across_N) += on_upper;
  }
  return b;
}

PlaneBalance mean_balance(const std::vector<PlaneBalance> &balances)
{
  if (balances.empty()) throw std::invalid_argument("mean_balance: no balance");
  PlaneBalance m;
  m.z_m = balances.front().z_m;
  double grains = 0.0;
  const double n = static_cast<double>(balances.size());
  for (const auto &b : balances) {
    if (b.z_m != m.z_m)
      throw std::invalid_argument(
          fmt::format("mean_balance: balances at z = {} and {} m", m.z_m, b.z_m));
    grains += static_cast<double>(b.grains_above) / n;
    m.weight_N += b.weight_N / n;
    m.across_N += b.across_N / n;
    m.walls_N += b.walls_N / n;
    m.walls_across_N += b.walls_across_N / n;
  }
  m.grains_above = static_cast<std::size_t>(std::lround(grains));
  return m;
}

PlaneBalance plane_balance(const std::vector<ParticleFrame> &frames,
                           const std::vector<ContactSet> &contacts, double z_m, double g_m_per_s2,
                           std::int64_t mobile_type)
{
  if (frames.size() != contacts.size())
    throw std::invalid_argument(fmt::format("plane_balance: {} particle frames but {} contact sets",
                                            frames.size(), contacts.size()));
  std::vector<PlaneBalance> per_snapshot;
  per_snapshot.reserve(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k)
    per_snapshot.push_back(plane_balance(frames[k], contacts[k], z_m, g_m_per_s2, mobile_type));
  return mean_balance(per_snapshot);
}

} // namespace splitbottom
