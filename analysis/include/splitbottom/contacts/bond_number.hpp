#pragma once

// Granular Bond numbers (Sec. II C and Appendix A of the paper).
//
// Global: Bo = |f_m| / <f>, f_m the pull-off force of the contact law at dm = delta^p_max for the
// mean grain size (a12 = <a>), <f> the mean normal force (attractive forces count negative) of
// the contacts whose contact point is less than `layer_diameters` mean diameters (2 <a>) above
// the bottom z = 0.
//
// Local, per coarse-grained region (a pressure level):
// - simulation based, Bo^s_l = |f^s_m| / <f>: f^s_m the mean pull-off force of the region's
//   actual contacts (the dumped f_m(dm) of each, which can be less than the law's maximum); the
//   strongest one is reported as well;
// - analytical, Bo^a_l = |f_m(p)| / <f>, Appendix A, Eq. (A3):
//     f_m(p) = -kc (kp - k1) (p_max/k1) x^2 / (kc + k1 + (kp - k1) x),   x = p / p_max.
//   As printed, (p_max/k1) is a length only per unit area: it stands for delta^p_max = p_max A/k1
//   (Eq. (A2), p = k1 dm / A with A "a representative area"). We use the dimensionally
//   consistent form, delta^p_max (for the region's mean a12) in place of p_max/k1, and take A =
//   4 pi <a^2> / (phi C g2), the area per contact of Shaebani's relation (contact_stress.hpp), so
//   p_max = k1 delta^p_max / A is the pressure at which the mean force reaches k1 delta^p_max,
//   unless p_max is given. x is capped at 1 (k2 does not exceed kp; Appendix A assumes dm <=
//   delta^p_max); `p_over_p_max` reports the uncapped value.

#include "splitbottom/contacts/contact_region.hpp"
#include "splitbottom/contacts/contact_stress.hpp"
#include "splitbottom/core/contact_law.hpp"
#include "splitbottom/core/measure_status.hpp"
#include "splitbottom/io/contact_sample.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace splitbottom {

struct GlobalBondOptions {
  LudingParameters law;
  double layer_diameters = 2.0; // the bottom layer, in mean grain diameters
  // Grains whose radii give <a>: this type (the deck's mobile grains are type 1), 0 for all.
  std::int64_t size_type = 1;
};

struct GlobalBondNumber {
  MeasureStatus status = MeasureStatus::bad_input;
  std::string reason; // empty when ok
  std::size_t frames = 0;
  std::size_t n_grains = 0;             // grains giving <a>
  double mean_radius_m = 0.0;           // <a>
  double plastic_limit_overlap_m = 0.0; // delta^p_max for a12 = <a>
  double pulloff_force_N = 0.0;         // f_m at dm = delta^p_max, <= 0
  double layer_top_m = 0.0;             // layer_diameters * 2 <a>
  std::size_t n_contacts = 0;           // contacts in the layer
  double mean_force_N = 0.0;            // <f> in the layer
  double bond_number = 0.0;             // |f_m| / <f>
  // Standard error of Bo from the spread of the per-snapshot values (0 for one snapshot).
  double bond_number_error = 0.0;

  bool ok() const { return status == MeasureStatus::ok; }
};

// Throws std::invalid_argument for a bad law or layer_diameters <= 0. Statuses: no_contacts (no
// grains of size_type, or no contacts in the layer), non_positive_mean_force.
GlobalBondNumber global_bond_number(const ContactSet &set, const GlobalBondOptions &options);

// Bo of the snapshots pooled, with bond_number_error = s / sqrt(n) from the n per-snapshot values
// (snapshots 0.1 rad of rotation apart are treated as independent). Statuses as above, of the
// pooled set; a snapshot whose own Bo fails makes the whole fail with its reason.
GlobalBondNumber global_bond_number(const std::vector<ContactSet> &snapshots,
                                    const GlobalBondOptions &options);

// Eq. (A3) in the consistent form above [N], <= 0; x = p / p_max is capped at 1.
double analytical_pulloff_force_N(const LudingParameters &law, double p_over_p_max,
                                  double plastic_limit_overlap_m);

struct LocalBondOptions {
  LudingParameters law;
  std::optional<double> p_max_Pa; // default: k1 delta^p_max / A, A from Shaebani's relation
};

struct LocalBondNumber {
  MeasureStatus status = MeasureStatus::bad_input;
  std::string reason;
  std::string region;   // ContactRegion::description()
  ContactStress stress; // p, phi, C, g2, <f> and the counts
  // simulation based
  double mean_pulloff_force_N = 0.0;      // mean f_m(dm) of the region's contacts, <= 0
  double strongest_pulloff_force_N = 0.0; // the most negative one
  double simulation_bond_number = 0.0;    // |mean f_m| / <f>
  // analytical (Appendix A)
  double mean_reduced_radius_m = 0.0; // <a12> of the contacts
  double plastic_limit_overlap_m = 0.0;
  double representative_area_m2 = 0.0; // A
  double p_max_Pa = 0.0;
  double p_over_p_max = 0.0; // uncapped
  double analytical_pulloff_force_N = 0.0;
  double analytical_bond_number = 0.0;

  bool ok() const { return status == MeasureStatus::ok; }
};

// Statuses: those of contact_stress, non_positive_mean_force (<f> <= 0), bad_input (p_max <= 0,
// or no representative area because phi C g2 = 0 or p <= 0).
LocalBondNumber local_bond_number(const ContactSet &set, const ContactRegion &region,
                                  const LocalBondOptions &options);

} // namespace splitbottom
