#pragma once

// The touching contacts of a snapshot joined with the grains they connect: where each contact
// is, its signed normal force, its overlap and the radii, as the force statistics and Bond numbers
// need them. Several snapshots can be pooled into one set (`append`). SI units; the cell axis is
// the z axis and the bottom is z = 0 (inputs/split-bottom/in.shear).

#include "splitbottom/io/dump_io.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace splitbottom {

struct ContactSample {
  std::int64_t id1 = 0, id2 = 0;
  // The contact point: x(id2) + n (a2 - overlap/2), n = branch / |branch|.
  std::array<double, 3> point_m{};
  std::array<double, 3> branch_m{}; // x(id1) - x(id2)
  double distance_m = 0.0;          // |x(id1) - x(id2)| as dumped
  double overlap_m = 0.0;           // a1 + a2 - distance
  double radius1_m = 0.0, radius2_m = 0.0;
  double normal_force_N = 0.0;     // fn . n: > 0 repulsive, < 0 attractive
  std::array<double, 3> force_N{}; // normal + tangential force on id1
  double max_overlap_m = 0.0;      // dm
  double pulloff_force_N = 0.0;    // <= 0, from the dump
  ContactBranch branch = ContactBranch::loading;

  double r_m() const { return std::hypot(point_m[0], point_m[1]); }
  double z_m() const { return point_m[2]; }
  std::array<double, 3> unit_normal() const; // branch / |branch|
  std::array<double, 3> centre2_m() const;   // x(id2), back from the contact point; x(id1) =
                                             // centre2_m() + branch_m
};

struct GrainSample {
  std::int64_t id = 0;
  std::int64_t type = 0;
  double radius_m = 0.0;
  std::array<double, 3> x_m{};
  std::size_t n_contacts = 0; // touching contacts in the whole frame

  double r_m() const { return std::hypot(x_m[0], x_m[1]); }
};

struct ContactSet {
  std::vector<std::string> sources;    // the contact dumps (or snapshot frames) used
  std::size_t frames = 0;              // snapshots pooled
  std::size_t wall_pairs_left_out = 0; // touching pairs of two wall grains, not in `contacts`
  std::vector<ContactSample> contacts;
  std::vector<GrainSample> grains;
};

// The touching contacts (branch != none) of `contacts` and every grain of `particles`. A pair
// of two grains that are not of `mobile_type` (two glued wall grains, moved as prescribed) is
// left out and counted: its force acts on nothing that moves, and at the split, where the static
// and the rotating bottom grind past each other, it is large (mobile_type 0 keeps every pair).
// Throws std::runtime_error naming both sources when the timesteps differ, and naming the
// contact row when a grain of a contact is not in the particle frame or a contact has zero
// length.
ContactSet make_contact_set(const ContactFrame &contacts, const ParticleFrame &particles,
                            std::int64_t mobile_type = 1);

// Pools `more` into `into` (frames add up).
void append(ContactSet &into, const ContactSet &more);

} // namespace splitbottom
