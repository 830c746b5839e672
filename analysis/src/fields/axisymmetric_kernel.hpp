#pragma once

// Internal to the library: the axisymmetric kernel that coarse_graining.cpp and stress_field.cpp
// share. Samples (a grain, a point on a contact's branch) carry F values q_f; the kernel turns
// them into F fields on the (r, z) cells,
//   Q_f(r_k, z_l) = sum_s q_f,s g(r_k - r_s) g(z_l - z_s) / (2 pi r_k)       [q / m^3]
// with the images of coarse_graining.hpp, or the plain-bin limit (q / bin volume). Three ways:
//   - plain bins (width 0);
//   - direct: the Gaussian evaluated for each sample on the cells within `cutoff` widths;
//   - grid (fine_cell_m > 0): samples go to a fine grid by linear (cloud-in-cell) weights, which
//     keeps each sample's mass and centre, and the fine grid is convolved with the Gaussian onto
//     the cells, one axis after the other. Linear weights widen the kernel by the variance
//     t (1 - t) h^2 per axis, h^2/6 on average, so the convolution uses sqrt(w^2 - h^2/6). The cost
//     per sample is 4 F additions, whatever the width; the convolution costs about (fine cells) x
//     (taps) per field and snapshot. An FFT would not pay here: the output cells are several fine
//     cells wide, and a banded matrix product onto them needs fewer operations than a transform of
//     the fine grid (paper scene, w = a, h = w/4: 376 x 176 fine cells onto 87 x 37 cells, about
//     0.5 M multiply-adds per field against about 5 M flops for a 2D transform there and back).

#include "splitbottom/fields/coarse_graining.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace splitbottom::detail {

class AxisymmetricKernel {
 public:
  // Validates nothing: coarse_grain and the stress field check their options first.
  AxisymmetricKernel(const CoarseGrainOptions &options, std::size_t n_fields);
  AxisymmetricKernel(AxisymmetricKernel &&) noexcept;
  AxisymmetricKernel &operator=(AxisymmetricKernel &&) noexcept;
  ~AxisymmetricKernel();

  // Adds one sample at (r, z) with values q[0..F). Returns false (and adds nothing) when the
  // sample reaches no cell.
  bool add(double r_m, double z_m, const double *q);

  // The F fields, field-major: fields[f][ir + n_r * iz]; resets the accumulator.
  std::vector<std::vector<double>> take();

  std::size_t n_fields() const { return n_fields_; }

 private:
  bool add_binned(double r, double z, const double *q);
  bool add_direct(double r, double z, const double *q);
  bool add_fine(double r, double z, const double *q);

  CoarseGrainOptions o_;
  std::size_t n_fields_;
  enum class Mode { binned, direct, grid } mode_;
  std::vector<double> out_;  // cells x F, interleaved (cell * F + f) while accumulating
  std::vector<double> fine_; // fine cells x F (grid mode)
  std::vector<double> rows_; // fine rows x cells x F: the fine grid convolved along r
  // direct mode: both axes' kernels, and their values on the cells a sample reaches
  struct DirectAxes;
  std::unique_ptr<DirectAxes> direct_;
  std::vector<double> wr_, wz_;
  // grid mode: fine grids with one ghost cell on each side, and the banded weights from fine
  // cells to output cells: weight(k, j) for j in [first[k], first[k] + taps[k]).
  std::size_t nfr_ = 0, nfz_ = 0;
  double fr0_ = 0, fhr_ = 0, fz0_ = 0, fhz_ = 0; // centre of ghost cell 0, fine cell size
  std::vector<std::size_t> r_first_, r_taps_, z_first_, z_taps_;
  std::vector<double> r_weights_, z_weights_; // row k at k * stride
  std::size_t r_stride_ = 0, z_stride_ = 0;
};

} // namespace splitbottom::detail
