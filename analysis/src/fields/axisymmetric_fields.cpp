#include "splitbottom/fields/axisymmetric_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace splitbottom {
namespace {

// Index of the first block whose averaging interval starts at or after the skip time.
std::size_t first_block_after(const std::vector<ChunkBlock> &blocks, const FieldOptions &o)
{
  if (o.skip_time_s <= 0.0) return 0;
  // Compare in timesteps, allowing for round-off in skip_time / timestep.
  const double skip_steps = o.skip_time_s / o.timestep_s;
  const double tol = 1e-9 * std::max(1.0, skip_steps);
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    double start = 0.0;
    if (k > 0)
      start = static_cast<double>(blocks[k - 1].timestep);
    else if (blocks.size() > 1)
      start = std::max(0.0, 2.0 * static_cast<double>(blocks[0].timestep) -
                                static_cast<double>(blocks[1].timestep));
    if (start >= skip_steps - tol) return k;
  }
  return blocks.size();
}

// One past the last block whose interval ends at or before the window end (all without one).
std::size_t end_of_window(const std::vector<ChunkBlock> &blocks, const FieldOptions &o)
{
  if (o.until_time_s <= 0.0) return blocks.size();
  const double end_steps = o.until_time_s / o.timestep_s;
  const double tol = 1e-9 * std::max(1.0, end_steps);
  std::size_t k = 0;
  while (k < blocks.size() && static_cast<double>(blocks[k].timestep) <= end_steps + tol) ++k;
  return k;
}

// Running sums for one bin over the blocks used.
struct BinSums {
  double mass = 0.0;     // sum_k w_k, w_k = N_k <m>_k
  double momentum = 0.0; // sum_k N_k <m v_phi>_k
  double density = 0.0;  // sum_k rho_k (over all blocks used)
  double count = 0.0;    // sum_k N_k
  std::size_t occupied = 0;
};

} // namespace

AxisymmetricFields average_fields(const ChunkFile &file, const FieldOptions &o)
{
  if (!(o.rotation_rate_rad_per_s > 0.0) || !std::isfinite(o.rotation_rate_rad_per_s))
    throw std::invalid_argument("average_fields: the rotation rate must be > 0");
  if (!(o.timestep_s >= 0.0) || !std::isfinite(o.timestep_s))
    throw std::invalid_argument("average_fields: the time step must be >= 0 (0: unknown)");
  if (!(o.skip_time_s >= 0.0) || !std::isfinite(o.skip_time_s))
    throw std::invalid_argument("average_fields: the skip time must be >= 0");
  if (o.skip_time_s > 0.0 && o.timestep_s <= 0.0)
    throw std::invalid_argument("average_fields: skipping by time needs the time step");
  if (!(o.until_time_s >= 0.0) || !std::isfinite(o.until_time_s) ||
      (o.until_time_s > 0.0 && o.until_time_s <= o.skip_time_s))
    throw std::invalid_argument("average_fields: the end time must be 0 (none) or after the skip "
                                "time");
  if (o.until_time_s > 0.0 && o.timestep_s <= 0.0)
    throw std::invalid_argument("average_fields: a window end by time needs the time step");
  if (o.min_blocks < 2)
    throw std::invalid_argument("average_fields: min_blocks must be >= 2 for a standard error");

  const auto &src = file.source;
  if (file.blocks.empty())
    throw std::runtime_error(
        fmt::format("{}: no blocks (the run is shorter than one output interval?)", src));
  const std::size_t c_r = file.column(o.columns.r), c_z = file.column(o.columns.z),
                    c_n = file.column(o.columns.count), c_rho = file.column(o.columns.density),
                    c_m = file.column(o.columns.mass), c_mv = file.column(o.columns.momentum);

  const std::size_t first = std::max(o.skip_blocks, first_block_after(file.blocks, o));
  const std::size_t end = end_of_window(file.blocks, o);
  if (first >= file.blocks.size())
    throw std::runtime_error(fmt::format(
        "{}: all {} blocks skipped (last block at timestep {}); skip fewer blocks or less time",
        src, file.blocks.size(), file.blocks.back().timestep));

  if (end <= first)
    throw std::runtime_error(fmt::format("{}: no block ends between the skip time {} s and the "
                                         "window end {} s",
                                         src, o.skip_time_s, o.until_time_s));

  const auto &reference = file.blocks[first];
  const std::size_t n_bins = reference.n_chunks;
  if (n_bins == 0)
    throw std::runtime_error(fmt::format("{}:{}: the block has no chunks", src, reference.line));
  for (std::size_t k = first; k < end; ++k) {
    const auto &b = file.blocks[k];
    if (b.n_chunks != n_bins)
      throw std::runtime_error(fmt::format(
          "{}:{}: block has {} chunks, the first block used (line {}) has {}: the bins must not "
          "change during the run",
          src, b.line, b.n_chunks, reference.line, n_bins));
    for (std::size_t i = 0; i < n_bins; ++i) {
      const double r = b.value(i, c_r), z = b.value(i, c_z);
      const double r0 = reference.value(i, c_r), z0 = reference.value(i, c_z);
      // LAMMPS prints coordinates with %g: identical text, identical value.
      if (std::abs(r - r0) > 1e-9 * std::abs(r0) || std::abs(z - z0) > 1e-9 * std::abs(z0))
        throw std::runtime_error(fmt::format(
            "{}:{}: chunk {} is at (r, z) = ({}, {}), in the first block used at ({}, {})", src,
            b.line, i + 1, r, z, r0, z0));
      if (b.value(i, c_n) < 0.0 || b.value(i, c_m) < 0.0 || b.value(i, c_rho) < 0.0)
        throw std::runtime_error(fmt::format(
            "{}:{}: chunk {} has a negative count, mass or density", src, b.line, i + 1));
    }
  }
  for (std::size_t i = 0; i < n_bins; ++i)
    if (!(reference.value(i, c_r) > 0.0))
      throw std::runtime_error(
          fmt::format("{}: chunk {} is at r = {} m: omega = v_phi / r needs r > 0 (is '{}' the "
                      "radial column?)",
                      src, i + 1, reference.value(i, c_r), o.columns.r));

  // Pass 1: sums over the blocks, giving the weighted means.
  const std::size_t n_used = end - first;
  std::vector<BinSums> sums(n_bins);
  for (std::size_t k = first; k < end; ++k) {
    const auto &b = file.blocks[k];
    for (std::size_t i = 0; i < n_bins; ++i) {
      auto &s = sums[i];
      const double n = b.value(i, c_n), m = b.value(i, c_m);
      s.density += b.value(i, c_rho);
      s.count += n;
      if (n > 0.0 && m > 0.0) {
        s.mass += n * m;
        s.momentum += n * b.value(i, c_mv);
        ++s.occupied;
      }
    }
  }
  std::vector<double> omega(n_bins, 0.0);
  for (std::size_t i = 0; i < n_bins; ++i)
    if (sums[i].occupied > 0)
      omega[i] =
          sums[i].momentum / sums[i].mass / (reference.value(i, c_r) * o.rotation_rate_rad_per_s);

  // Pass 2: scatter of the block values about the means.
  std::vector<double> scatter(n_bins, 0.0);
  for (std::size_t k = first; k < end; ++k) {
    const auto &b = file.blocks[k];
    for (std::size_t i = 0; i < n_bins; ++i) {
      const double n = b.value(i, c_n), m = b.value(i, c_m);
      if (!(n > 0.0 && m > 0.0)) continue;
      const double omega_k =
          b.value(i, c_mv) / m / (reference.value(i, c_r) * o.rotation_rate_rad_per_s);
      const double w = n * m;
      scatter[i] += w * w * (omega_k - omega[i]) * (omega_k - omega[i]);
    }
  }

  AxisymmetricFields f;
  f.source = src;
  f.rotation_rate_rad_per_s = o.rotation_rate_rad_per_s;
  f.timestep_s = o.timestep_s;
  f.blocks_in_file = file.blocks.size();
  f.dropped_block = file.dropped_block;
  f.blocks_skipped = first;
  f.blocks_used = n_used;
  f.first_timestep = reference.timestep;
  f.last_timestep = file.blocks[end - 1].timestep;
  f.min_blocks = o.min_blocks;
  f.bins_total = n_bins;
  for (std::size_t i = 0; i < n_bins; ++i) {
    const auto &s = sums[i];
    if (s.occupied == 0) {
      ++f.bins_never_occupied;
      continue;
    }
    if (s.occupied < o.min_blocks) {
      ++f.bins_too_few_blocks;
      continue;
    }
    const double n = static_cast<double>(s.occupied);
    FieldBin bin;
    bin.r_m = reference.value(i, c_r);
    bin.z_m = reference.value(i, c_z);
    bin.v_phi_m_per_s = s.momentum / s.mass;
    bin.omega = omega[i];
    bin.omega_sigma = std::sqrt(n / (n - 1.0) * scatter[i]) / s.mass;
    bin.density_kg_per_m3 = o.sectors * s.density / static_cast<double>(n_used);
    bin.mean_count = s.count / static_cast<double>(n_used);
    bin.n_blocks = s.occupied;
    f.bins.push_back(bin);
  }
  std::sort(f.bins.begin(), f.bins.end(), [](const FieldBin &a, const FieldBin &b) {
    return a.z_m != b.z_m ? a.z_m < b.z_m : a.r_m < b.r_m;
  });

  // Density per layer over all bins, volume-weighted (weight r for equal radial widths).
  std::vector<std::size_t> order(n_bins);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return reference.value(a, c_z) < reference.value(b, c_z);
  });
  const double z_lo = reference.value(order.front(), c_z);
  const double z_hi = reference.value(order.back(), c_z);
  const double tol = std::max(1e-6 * (z_hi - z_lo), 1e-12);
  double layer_z = 0.0, layer_mass = 0.0, layer_volume = 0.0;
  auto close_layer = [&]() {
    if (layer_volume > 0.0) f.density_profile.push_back({layer_z, layer_mass / layer_volume});
  };
  for (std::size_t j = 0; j < order.size(); ++j) {
    const std::size_t i = order[j];
    const double z = reference.value(i, c_z);
    if (j == 0 || std::abs(z - layer_z) > tol) {
      close_layer();
      layer_z = z;
      layer_mass = layer_volume = 0.0;
    }
    const double r = reference.value(i, c_r);
    layer_mass += o.sectors * r * sums[i].density / static_cast<double>(n_used);
    layer_volume += r;
  }
  close_layer();
  f.filling_height = find_filling_height(f.density_profile, o.height);
  return f;
}

Profile to_profile(const AxisymmetricFields &fields, double min_sigma)
{
  if (!(min_sigma > 0.0) || !std::isfinite(min_sigma))
    throw std::invalid_argument("to_profile: min_sigma must be > 0");
  Profile p;
  p.reserve(fields.bins.size());
  for (const auto &b : fields.bins)
    p.push_back({b.r_m, b.z_m, b.omega, std::max(b.omega_sigma, min_sigma)});
  return p;
}

} // namespace splitbottom
