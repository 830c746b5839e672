#pragma once

// The contact stress of a region and Shaebani's mean-force prediction from it.
//
//   sigma = (1 / (n_frames V)) sum_c f_c (x) l_c,   p = tr(sigma) / 3
//
// over the region's contacts (placed by their contact point) pooled over n_frames snapshots, with
// f_c the total force on grain id1 and l_c = x(id1) - x(id2) the branch vector (compression
// counts positive). Only grain-grain contacts are in the dumps: contacts with the smooth walls
// (wall/gran/region) are not, so layers touching the bottom or the cylinders miss their share.
//
// Shaebani et al. (PRE 2012; Eq. (5) of the paper): <f> = 4 pi <a^2> p / (phi C g2), where, over
// the grains whose centre is in the region,
//   phi = sum 4/3 pi a^3 / (n_frames V)     (solid fraction)
//   C   = mean number of touching contacts per grain (rattlers count as 0)
//   g2  = (<l>_c / 2) <a^2> / <a^3>          (<l>_c: mean branch length of the region's contacts)
// This g2 is our estimator: it makes the formula exact for uncorrelated f and l (N_c = N C / 2
// contacts, V = N 4/3 pi <a^3> / phi, p = N_c <f> <l> / (3 V)), and g2 = 1 for equal grains that
// just touch. Shaebani's own g2 models <l> from the size distribution; ours measures it.

#include "splitbottom/core/measure_status.hpp"
#include "splitbottom/io/contact_sample.hpp"

#include <array>
#include <cstddef>
#include <string>

namespace splitbottom {

struct ContactStress {
  MeasureStatus status = MeasureStatus::bad_input;
  std::string reason;     // empty when ok
  double volume_m3 = 0.0; // of one snapshot's region
  std::size_t frames = 0;
  std::size_t n_contacts = 0;
  std::size_t n_grains = 0;
  std::array<double, 9> stress_Pa{}; // row-major sigma_ij = sum f_i l_j / (n_frames V)
  double pressure_Pa = 0.0;          // tr(sigma) / 3
  double solid_fraction = 0.0;       // phi
  double coordination = 0.0;         // C
  double mean_radius_m = 0.0;        // <a>
  double mean_radius2_m2 = 0.0;      // <a^2>
  double mean_branch_length_m = 0.0; // <l>_c
  double g2 = 0.0;
  double mean_force_N = 0.0;          // <f_n>, the measured mean normal force
  double shaebani_mean_force_N = 0.0; // 4 pi <a^2> p / (phi C g2)

  bool ok() const { return status == MeasureStatus::ok; }
};

// `region` holds the contacts and grains of the region (contact_region.hpp `select`) and its
// snapshot count; volume_m3 is the region's volume in one snapshot. Statuses: bad_input (volume
// <= 0 or no frames), no_contacts (no contacts or no grains). A region whose p or C is 0 has a
// Shaebani force of 0.
ContactStress contact_stress(const ContactSet &region, double volume_m3);

} // namespace splitbottom
