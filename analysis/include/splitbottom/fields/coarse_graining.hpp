#pragma once

// Axisymmetric coarse-graining of particle snapshots on an (r, z) grid: density and the
// mass-weighted angular velocity, with a Gaussian kernel of width w (plain binning as w -> 0),
// averaged over snapshots with standard errors from the scatter between them.
//
// Each grain i (mass m_i at r_i, z_i, angular velocity about the axis w_i = v_phi,i / r_i) is
// smeared over the torus through (r, z) by
//   phi_i(r, z) = g(r - r_i) g(z - z_i) / (2 pi r),   g(x) = exp(-x^2 / 2w^2) / (sqrt(2 pi) w),
// so that the sum of m_i phi_i is a density [kg/m^3] whose integral over the cell is the mass.
//   rho(r, z)   = sum_i m_i phi_i(r, z)
//   omega(r, z) = sum_i m_i w_i phi_i / sum_i m_i phi_i     (exact for a rigid rotation)
// Boundaries (the domain's r_min, r_max, z_min, z_max, walls of the cell): the kernel's part
// beyond a wall is folded back by an image grain, mirrored at the wall with the mass m_i r*/r_i
// (r* its radius), which makes a uniform packing come out uniform up to the wall, to the order
// of the width's curvature corrections. At the axis (r_min = 0) the image is subtracted instead:
// rho r is odd in r, so a uniform packing stays exactly uniform down to r = 0.
// Cost: evaluated directly (fine_cell_m = 0), the kernel is cut at `cutoff` widths and
// separable, so each grain touches about (2 cutoff w / bin)^2 cells with four exponentials. On a
// fine grid (fine_cell_m > 0, at most w/2) each grain costs four additions per field whatever w
// is: the grains are spread over the fine cells by linear weights and the fine grid is convolved
// with the Gaussian onto the cells (the mean widening by the linear weights, h^2/6, is taken off
// the width; a grain's own is t (1 - t) h^2 with t its place in the fine cell). On a random
// packing the two differ by 2e-3 of the density at h = w/4 and 4e-4 at w/8
// (coarse_graining_test); bench/coarse-graining.sh compares their speed.

#include "splitbottom/core/profile.hpp"
#include "splitbottom/io/dump_io.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace splitbottom {

struct CoarseGrainOptions {
  // The domain (the cell's walls) and its cells: n_r x n_z bins of equal width.
  double r_min_m = 0.0, r_max_m = 0.0, z_min_m = 0.0, z_max_m = 0.0;
  std::size_t n_r = 0, n_z = 0;
  double width_m = 0.0;     // Gaussian width w; 0: plain binning (each grain in its bin)
  double cutoff = 3.0;      // kernel support, in widths
  double fine_cell_m = 0.0; // > 0: convolve on a fine grid of this cell size (<= w/2); 0: direct
  bool images = true;       // fold the kernel back at the walls (see above)
  std::int64_t type = 1;    // grains of this type (the deck's mobile grains), 0 for all
  int sectors = 1;          // the cell is 2 pi / sectors of the ring: volumes are that share

  // The cells: their sizes and centres.
  double cell_r_m() const { return (r_max_m - r_min_m) / static_cast<double>(n_r); }
  double cell_z_m() const { return (z_max_m - z_min_m) / static_cast<double>(n_z); }
  double r_centre_m(std::size_t ir) const
  {
    return r_min_m + (static_cast<double>(ir) + 0.5) * cell_r_m();
  }
  double z_centre_m(std::size_t iz) const
  {
    return z_min_m + (static_cast<double>(iz) + 0.5) * cell_z_m();
  }
};

struct CoarseGrainedField {
  CoarseGrainOptions options;
  std::size_t snapshots = 0;
  std::size_t grain_samples = 0; // grains coarse-grained, summed over the snapshots
  // n_r x n_z values, r fastest: index ir + n_r * iz; cell centres below.
  std::vector<double> density_kg_per_m3, density_error_kg_per_m3;
  // omega of the mass in the cell: its mass-weighted mean over the snapshots; 0 where no mass
  std::vector<double> omega_rad_per_s, omega_error_rad_per_s;

  double r_m(std::size_t ir) const { return options.r_centre_m(ir); }
  double z_m(std::size_t iz) const { return options.z_centre_m(iz); }
  std::size_t index(std::size_t ir, std::size_t iz) const { return ir + options.n_r * iz; }
};

// Throws std::invalid_argument naming the option for an empty or inverted domain, no cells, a
// negative width or cutoff, a fine cell wider than w/2, and for frames without grains of the
// type.
CoarseGrainedField coarse_grain(const std::vector<ParticleFrame> &snapshots,
                                const CoarseGrainOptions &options);

// The profile `sbtool fit` reads: omega / rotation rate and its standard error, for the cells
// whose density is at least `min_density_fraction` of the median density of the occupied cells
// and whose error is known (two snapshots or more); sigma is at least min_sigma.
// The checks of coarse_grain on the options alone.
void validate(const CoarseGrainOptions &options);

Profile to_profile(const CoarseGrainedField &field, double rotation_rate_rad_per_s,
                   double min_density_fraction = 0.1, double min_sigma = 1e-6);

} // namespace splitbottom
