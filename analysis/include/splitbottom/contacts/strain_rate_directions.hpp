#pragma once

// The eigen-directions of the strain rate of an azimuthal flow v = Omega omega(r, z) r e_phi
// (Sec. IV C of the paper, docs/design.md). With n = grad(omega) / |grad(omega)| in the (r, z)
// plane, D = sym(grad v) = (Omega r |grad omega| / 2) (n e_phi + e_phi n): eigenvalue
// +Omega r |grad omega| / 2 along (e_phi + n)/sqrt(2), the opposite one along (e_phi - n)/sqrt(2),
// and 0 along e_phi x n (tangent to the band, in the (r, z) plane).
//
// Which of the first two is "compressive": for Omega > 0 the material line along (e_phi + n) is
// stretched (simple shear v_x = g y stretches (1, 1)/sqrt(2)), so we call (e_phi - n)/sqrt(2)
// compressive and (e_phi + n)/sqrt(2) tensile. The paper names the directions after the sign of
// the eigenvalue with compression counted positive, which is the same assignment. Contacts are
// unoriented: a contact of unit normal n_c belongs to direction d when |n_c . d| >= threshold
// (0.9 in the paper); with threshold > 1/sqrt(2) no contact belongs to two directions.

#include "splitbottom/contacts/contact_region.hpp"
#include "splitbottom/contacts/force_pdf.hpp"
#include "splitbottom/core/profile.hpp"
#include "splitbottom/io/contact_sample.hpp"

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace splitbottom {

enum class EigenDirection { compressive = 0, tensile = 1, neutral = 2 };
const char *to_string(EigenDirection direction);

struct StrainRateDirections {
  std::array<double, 3> compressive{}; // (e_phi - n) / sqrt(2)
  std::array<double, 3> tensile{};     // (e_phi + n) / sqrt(2)
  std::array<double, 3> neutral{};     // e_phi x n

  const std::array<double, 3> &operator[](EigenDirection d) const;
};

// The gradient (d omega/dr, d omega/dz) [1/m] of the dimensionless angular velocity at (r, z),
// or nullopt where it is not known.
using OmegaGradient = std::function<std::optional<std::array<double, 2>>(double r_m, double z_m)>;

// The gradient of the fitted erf profile omega = A1 + A2 erf((r - Rc(z))/W(z)) with Rc, W from
// the band's Unger and Ries laws (derivatives in z by central differences), for 0 < z < H:
// grad omega is along sign(A2) (1, -Rc'(z) - u W'(z)), u = (r - Rc)/W. Its magnitude carries
// A2 = 1/2 (the paper's amplitude); only its direction is used.
OmegaGradient band_omega_gradient(const BandGeometry &band);

// The gradient of a measured field (`sbtool fields` or `sbtool coarse`): central differences
// between neighbouring cells of the profile's grid (one-sided at an edge or next to a missing
// cell), interpolated bilinearly between the cell centres; nullopt outside the grid (beyond half
// a cell) or where neither neighbour along an axis is known. Noise in omega goes into the
// direction where the gradient is small, i.e. outside the band; inside it the direction is
// measured rather than taken from the fitted laws. Throws std::invalid_argument for a profile
// with fewer than two radii or two heights.
OmegaGradient measured_omega_gradient(const Profile &profile);

// At a point of the cell (x, y, z); nullopt on the axis or where the gradient vanishes.
std::optional<StrainRateDirections> strain_rate_directions(const std::array<double, 3> &point_m,
                                                           double domega_dr_per_m,
                                                           double domega_dz_per_m);

// The direction a contact of unit normal n belongs to, if any.
std::optional<EigenDirection> classify_contact(const std::array<double, 3> &unit_normal,
                                               const StrainRateDirections &directions,
                                               double threshold = 0.9);

struct DirectionForces {
  EigenDirection direction = EigenDirection::compressive;
  std::vector<std::size_t> contacts;  // indices into the contact list given
  double mean_force_N = 0.0;          // 0 when there are none
  double relative_mean_force_N = 0.0; // f' = <f_dir> - <f> (the paper's Fig. 13)
  ForcePdf pdf;                       // of f / <f> (overall <f>), normalised over this direction
};

struct DirectionSplit {
  double threshold = 0.9;
  double overall_mean_force_N = 0.0;         // <f> the forces are normalised by
  std::size_t n_contacts = 0;                // contacts given
  std::size_t n_without_gradient = 0;        // contacts where the gradient was not known
  std::array<DirectionForces, 3> directions; // compressive, tensile, neutral

  const DirectionForces &operator[](EigenDirection d) const
  {
    return directions[static_cast<int>(d)];
  }
};

// Each contact is classified at its contact point. Throws std::invalid_argument for a threshold
// outside (1/sqrt(2), 1] or a non-positive overall mean force.
DirectionSplit split_by_direction(const std::vector<ContactSample> &contacts,
                                  const OmegaGradient &gradient, double overall_mean_force_N,
                                  double threshold = 0.9, const ForcePdfOptions &pdf = {});

} // namespace splitbottom
