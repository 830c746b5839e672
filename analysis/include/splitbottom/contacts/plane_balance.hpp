#pragma once

// Vertical momentum balance of the mobile grains above a horizontal plane in one snapshot: their
// weight is held by the contacts that cross the plane and by the glued wall grains, and what is
// left over is their total mass times mean acceleration (zero in steady flow). Exact, with no
// coarse-graining, so it checks the force signs of the contact dumps and tells apart what the
// row mean of a coarse-grained sigma_zz adds: a mobile grain pressed sideways into a rough wall
// pushes the glued grains above and below it apart, and those contacts cross the plane too,
// although they hold none of the weight. SI units, z up, gravity along -z.

#include "splitbottom/io/contact_sample.hpp"
#include "splitbottom/io/dump_io.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace splitbottom {

struct PlaneBalance {
  double z_m = 0.0;
  std::size_t grains_above = 0; // mobile grains whose centre lies above z
  double weight_N = 0.0;        // g times their mass
  double across_N = 0.0;        // f_z on the upper grain, over mobile-mobile contacts crossing z
  double walls_N = 0.0;         // f_z of glued grains on the mobile grains above z
  // f_z on the upper grain over mobile-glued contacts crossing z, whichever grain is above: the
  // part of the plane's sigma_zz integral that lies in the walls' layer of glued grains
  double walls_across_N = 0.0;

  // Total mass times mean vertical acceleration of the grains above z [N].
  double residual_N() const { return across_N + walls_N - weight_N; }
  // (across + walls) / weight: 1 in steady flow.
  double ratio() const { return weight_N > 0.0 ? (across_N + walls_N) / weight_N : 0.0; }
};

// The balance at height z of the grains of `mobile_type` in `particles`, from `contacts` (made
// from the same snapshot by make_contact_set; force_N acts on id1). Throws std::invalid_argument
// for g <= 0 or a non-finite z, and when no mobile grain lies above z; std::runtime_error naming
// the grain when a contact's grain is not in `particles`.
PlaneBalance plane_balance(const ParticleFrame &particles, const ContactSet &contacts, double z_m,
                           double g_m_per_s2, std::int64_t mobile_type = 1);

// Mean of several snapshots' balances at the same height (grains_above: the mean, rounded).
PlaneBalance mean_balance(const std::vector<PlaneBalance> &balances);

// The mean balance at height z over snapshots: frames[k] with contacts[k]. Throws
// std::invalid_argument when the two differ in length or are empty, and as plane_balance.
PlaneBalance plane_balance(const std::vector<ParticleFrame> &frames,
                           const std::vector<ContactSet> &contacts, double z_m, double g_m_per_s2,
                           std::int64_t mobile_type = 1);

} // namespace splitbottom
