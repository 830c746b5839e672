#pragma once

// Time-averaged axisymmetric fields on an (r, z) grid of toroidal bins, from the blocks of a
// `fix ave/chunk` file (compute chunk/atom bin/cylinder, `norm all`): the mass-weighted azimuthal
// velocity, the dimensionless angular velocity with its standard error from the scatter between
// blocks, the density, and the filling height from the density profile.

#include "splitbottom/core/profile.hpp"
#include "splitbottom/fields/filling_height.hpp"
#include "splitbottom/io/chunk_io.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace splitbottom {

// Names of the columns used, as in the file's third header line. For bin/cylinder LAMMPS writes
// the radial bin centre as Coord1 and the axial one as Coord2 (compute_chunk_atom.cpp,
// setup_cylinder_bins); rename here if a deck orders or names them differently.
struct ChunkColumns {
  std::string r = "Coord1";             // radial bin centre [m]
  std::string z = "Coord2";             // axial bin centre [m]
  std::string count = "Ncount";         // mean number of grains in the bin
  std::string density = "density/mass"; // bin mass density [kg/m^3]
  std::string mass = "mass";            // mean grain mass <m> [kg]
  std::string momentum = "v_mvphi";     // mean azimuthal momentum <m v_phi> [kg m/s]
};

struct FieldOptions {
  double rotation_rate_rad_per_s = 0.0; // omega is divided by this; > 0
  // Start-up transient: a block is used when it is at index >= skip_blocks and its averaging
  // interval starts at or after skip_time_s. Block k's interval starts where block k-1's ended;
  // the first block's is taken as long as the second's. Times are timestep * timestep_s, so
  // skip_time_s > 0 needs timestep_s > 0 (0: time step unknown).
  std::size_t skip_blocks = 0;
  double skip_time_s = 0.0;
  double timestep_s = 0.0;
  // > 0: only blocks whose interval ends at or before this time (a window of the run, for the
  // approach to the steady state); needs timestep_s > 0
  double until_time_s = 0.0;
  // Bins occupied (Ncount > 0) in fewer of the blocks used are left out of the fields.
  std::size_t min_blocks = 3;
  // the cell is 2 pi / sectors of the ring: fix ave/chunk's cylinder bins are whole annuli, so a
  // bin's density is sectors times the chunk's
  int sectors = 1;
  ChunkColumns columns;
  FillingHeightOptions height;
};

// One bin of the time-averaged field. With w_k = N_k <m>_k the bin's mass in block k:
//   v_phi = sum_k N_k <m v_phi>_k / sum_k w_k     (mass-weighted over grains and blocks)
//   omega = v_phi / (r * rotation rate)           = sum_k w_k omega_k / sum_k w_k
//   omega_sigma^2 = n/(n-1) sum_k w_k^2 (omega_k - omega)^2 / (sum_k w_k)^2
// over the n blocks in which the bin is occupied: the standard error of that weighted mean of
// the block values omega_k (s/sqrt(n) for equal weights; N_k weights for grains of equal mass).
// It treats blocks as independent, so blocks should be longer than the velocity correlation
// time (the decks write one per 0.02 rad of rotation).
struct FieldBin {
  double r_m = 0.0;
  double z_m = 0.0;
  double v_phi_m_per_s = 0.0;
  double omega = 0.0;             // [-]
  double omega_sigma = 0.0;       // [-], >= 0 (0 when every block agrees, e.g. rigid rotation)
  double density_kg_per_m3 = 0.0; // mean over the blocks used (empty blocks count as 0)
  double mean_count = 0.0;        // grains in the bin, mean over the blocks used
  std::size_t n_blocks = 0;       // blocks used in which the bin was occupied (>= min_blocks)
};

struct AxisymmetricFields {
  std::string source;
  double rotation_rate_rad_per_s = 0.0;
  double timestep_s = 0.0;                   // 0 when not given
  std::size_t blocks_in_file = 0;            // complete blocks
  std::optional<DroppedBlock> dropped_block; // an incomplete last block the reader left out
  std::size_t blocks_skipped = 0;
  std::size_t blocks_used = 0;
  std::int64_t first_timestep = 0; // of the blocks used
  std::int64_t last_timestep = 0;
  std::size_t min_blocks = 0;
  std::size_t bins_total = 0;          // chunks per block
  std::size_t bins_never_occupied = 0; // empty in every block used
  std::size_t bins_too_few_blocks = 0; // occupied in 1 to min_blocks - 1 blocks
  std::vector<FieldBin> bins;          // the bins kept, ascending in z, then in r
  // Every height of the grid (all bins, kept or not), ascending: the density averaged over the
  // radial bins weighted by their volume (2 pi r dr dz, equal dr), i.e. mass / volume of the layer.
  std::vector<DensityRow> density_profile;
  FillingHeight filling_height; // from density_profile

  std::size_t bins_kept() const { return bins.size(); }
};

// Throws std::invalid_argument for bad options (rotation rate <= 0, skip_time_s without
// timestep_s, min_blocks < 2) and std::runtime_error naming the file for data it cannot use: no
// blocks, none left after skipping, blocks without chunks, a missing column, blocks whose chunk
// count or bin coordinates differ, a bin at r <= 0, negative counts, masses or densities.
AxisymmetricFields average_fields(const ChunkFile &file, const FieldOptions &options);

// The kept bins as the profile the band fits read. Each sigma is at least min_sigma (> 0), so a
// bin whose blocks all agree still has a usable weight.
Profile to_profile(const AxisymmetricFields &fields, double min_sigma = 1e-6);

} // namespace splitbottom
