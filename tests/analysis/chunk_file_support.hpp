#pragma once

// Writes synthetic `fix ave/chunk` files as the split-bottom shear deck does (bin/cylinder,
// values density/mass mass v_mvphi v_omega, norm all). Header-only and library-free, so the CLI
// tests can use it too.

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace splitbottom::test {

// One bin in one block, as fix ave/chunk reports it.
struct ChunkBinValues {
  double count = 0.0;   // Ncount: mean number of grains
  double density = 0.0; // density/mass [kg/m^3]
  double mass = 0.0;    // mean grain mass [kg]
  double mvphi = 0.0;   // mean m v_phi [kg m/s]
};

// Bins at every (r, z); chunk ids run over z fastest, as compute chunk/atom bin/cylinder numbers
// them.
struct ChunkGrid {
  std::vector<double> r_m;
  std::vector<double> z_m;
};

inline std::string chunk_header()
{
  return "# Chunk-averaged data for fix prof and group mobile\n"
         "# Timestep Number-of-chunks Total-count\n"
         "# Chunk Coord1 Coord2 Ncount density/mass mass v_mvphi v_omega\n";
}

inline std::string format_number(double x)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// values(block, ir, iz) -> ChunkBinValues. Block k is written at timestep
// first_step + k * step_interval. Values at full precision (LAMMPS uses %g for coordinates and a
// user format for values; full precision keeps the tests exact).
template <class Values>
std::string chunk_file_text(const ChunkGrid &grid, int n_blocks, std::int64_t first_step,
                            std::int64_t step_interval, Values values)
{
  std::string text = chunk_header();
  const std::size_t n_chunks = grid.r_m.size() * grid.z_m.size();
  for (int k = 0; k < n_blocks; ++k) {
    std::string rows;
    double total = 0.0;
    std::size_t id = 0;
    for (std::size_t ir = 0; ir < grid.r_m.size(); ++ir)
      for (std::size_t iz = 0; iz < grid.z_m.size(); ++iz) {
        const ChunkBinValues v = values(k, ir, iz);
        const double r = grid.r_m[ir];
        const double omega = v.mass > 0.0 && r > 0.0 ? v.mvphi / v.mass / r : 0.0;
        total += v.count;
        rows += "  " + std::to_string(++id) + " " + format_number(r) + " " +
                format_number(grid.z_m[iz]) + " " + format_number(v.count) + " " +
                format_number(v.density) + " " + format_number(v.mass) + " " +
                format_number(v.mvphi) + " " + format_number(omega) + "\n";
      }
    text += std::to_string(first_step + k * step_interval) + " " + std::to_string(n_chunks) + " " +
            format_number(total) + "\n" + rows;
  }
  return text;
}

// Evenly spaced bin centres: n bins of width `width` starting at `lower`.
inline std::vector<double> bin_centres(double lower, double width, int n)
{
  std::vector<double> c;
  for (int i = 0; i < n; ++i) c.push_back(lower + (i + 0.5) * width);
  return c;
}

} // namespace splitbottom::test
