#pragma once

// The stress field on the (r, z) cells: its contact and kinetic parts in cylindrical components,
// coarse-grained with the kernel phi of coarse_graining.hpp (the same width, images and fine
// grid), averaged over snapshots with standard errors from the scatter between them.
//
//   sigma^c(x) = sum_c f_c (x) l_c  int_0^1 phi(x - x_2 - s l_c) ds      (Goldhirsch 2010)
//   sigma^k(x) = sum_i m_i v'_i (x) v'_i phi(x - x_i),   v'_i = v_i - V(x_i)
//   p = tr(sigma^c + sigma^k) / 3
// with f_c the force on grain 1 of the contact, l_c = x_1 - x_2 its branch vector (compression
// counts positive, as in contact_stress.hpp), the branch integral taken by `branch_points`
// midpoints. The contact part is stored symmetrised. V is the snapshots' mean velocity field
// (mass-weighted v_r and v_z, and omega r for v_phi, so a rigid rotation has no fluctuation),
// interpolated bilinearly between the cell centres. Each sample is projected on e_r, e_phi, e_z
// at its own azimuth. Integrated over a region, sigma^c gives sum f (x) l / V of contact_stress.
// Only grain-grain contacts are in the dumps: the smooth walls' forces are not counted, nor those
// between two glued grains (make_contact_set leaves them out).

#include "splitbottom/fields/coarse_graining.hpp"
#include "splitbottom/io/contact_sample.hpp"
#include "splitbottom/io/dump_io.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace splitbottom {

// Symmetric tensor components in the cylindrical basis.
enum class StressComponent { rr = 0, phiphi, zz, rphi, rz, phiz };
constexpr std::size_t kStressComponents = 6;
const char *to_string(StressComponent c);

struct StressFieldOptions {
  CoarseGrainOptions grid; // cells, kernel; `type` selects the grains of the kinetic part
  std::size_t branch_points = 4;
};

struct StressField {
  StressFieldOptions options;
  std::size_t snapshots = 0;
  std::size_t grain_samples = 0, contact_samples = 0; // summed over the snapshots
  std::size_t wall_pairs_left_out = 0; // by make_contact_set, summed over the snapshots
  // n_r x n_z values, r fastest (index ir + n_r * iz), as in CoarseGrainedField.
  std::vector<double> density_kg_per_m3;
  std::vector<double> v_r_m_per_s, omega_rad_per_s, v_z_m_per_s; // the mean velocity field V
  using Tensor = std::array<std::vector<double>, kStressComponents>;
  Tensor contact_Pa, contact_error_Pa, kinetic_Pa, kinetic_error_Pa;
  std::vector<double> pressure_Pa, pressure_error_Pa; // total

  double r_m(std::size_t ir) const { return options.grid.r_centre_m(ir); }
  double z_m(std::size_t iz) const { return options.grid.z_centre_m(iz); }
  std::size_t index(std::size_t ir, std::size_t iz) const { return ir + options.grid.n_r * iz; }
  double contact(StressComponent c, std::size_t cell) const
  {
    return contact_Pa[static_cast<std::size_t>(c)][cell];
  }
  double kinetic(StressComponent c, std::size_t cell) const
  {
    return kinetic_Pa[static_cast<std::size_t>(c)][cell];
  }
};

// contacts[k] holds the touching contacts of particles[k] (make_contact_set). Throws
// std::invalid_argument as coarse_grain does, for no snapshots, a different number of contact
// sets and particle frames, and branch_points = 0.
StressField coarse_grain_stress(const std::vector<ParticleFrame> &particles,
                                const std::vector<ContactSet> &contacts,
                                const StressFieldOptions &options);

// One height row of the field, averaged over the row's volume (all radial cells). In a static
// packing its sigma_zz carries the weight of the grains above, g int_z^top rho dz', less what the
// cylinders hold by friction (Janssen).
struct StressLayer {
  double z_m = 0.0;
  double density_kg_per_m3 = 0.0;
  double pressure_Pa = 0.0;
  double pressure_error_Pa = 0.0; // from the cells' errors taken as independent: a lower bound
  double contact_pressure_Pa = 0.0, kinetic_pressure_Pa = 0.0;
  double sigma_zz_Pa = 0.0;
  double weight_above_Pa = 0.0; // g int_z^top rho dz', rows above plus half this one
};

// Throws std::invalid_argument for g <= 0.
std::vector<StressLayer> layer_means(const StressField &field, double gravity_m_per_s2);

} // namespace splitbottom
