#pragma once

// Synthetic contact sets for the force-statistics and Bond-number tests: contacts placed and
// loaded by hand, without going through dumps.

#include "splitbottom/io/contact_sample.hpp"

#include <array>
#include <cmath>
#include <cstdint>

namespace splitbottom::test {

// A contact at `point` whose normal (id2 -> id1) is `normal` (need not be unit), of two grains of
// radius a at centre distance 2a - overlap, with normal force f (> 0 repulsive) along it.
inline ContactSample make_contact(std::array<double, 3> point, std::array<double, 3> normal,
                                  double f_N, double a_m = 1e-3, double overlap_m = 0.0,
                                  double pulloff_N = 0.0)
{
  const double len =
      std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  ContactSample c;
  c.id1 = 1;
  c.id2 = 2;
  c.point_m = point;
  c.distance_m = 2.0 * a_m - overlap_m;
  for (int i = 0; i < 3; ++i) {
    c.branch_m[i] = normal[i] / len * c.distance_m;
    c.force_N[i] = normal[i] / len * f_N;
  }
  c.overlap_m = overlap_m;
  c.radius1_m = c.radius2_m = a_m;
  c.normal_force_N = f_N;
  c.max_overlap_m = overlap_m;
  c.pulloff_force_N = pulloff_N;
  return c;
}

inline GrainSample make_grain(std::int64_t id, std::array<double, 3> x, double a_m = 1e-3,
                              std::size_t n_contacts = 0, std::int64_t type = 1)
{
  GrainSample g;
  g.id = id;
  g.type = type;
  g.radius_m = a_m;
  g.x_m = x;
  g.n_contacts = n_contacts;
  return g;
}

} // namespace splitbottom::test
