// Coarse-graining against closed forms: a uniform packing has its density everywhere (near the
// axis and the walls too), a rigid rotation its angular velocity exactly, the mass is kept.

#include "splitbottom/fields/coarse_graining.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace {

using namespace splitbottom;
constexpr double kPi = 3.14159265358979323846;

// Equal-mass rings at the mass quantiles of a uniform density between r0 and r1 (pdf ~ r), in
// layers dz apart from z = dz/2 to below h; grains of 1 mg at azimuths spread by the golden angle.
ParticleFrame uniform_rings(double r0, double r1, std::size_t rings, double h, std::size_t layers,
                            double spin_rad_per_s = 0.0)
{
  ParticleFrame f;
  std::size_t id = 0;
  for (std::size_t l = 0; l < layers; ++l)
    for (std::size_t k = 0; k < rings; ++k) {
      const double u = (static_cast<double>(k) + 0.5) / static_cast<double>(rings);
      const double r = std::sqrt(r0 * r0 + u * (r1 * r1 - r0 * r0));
      const double phi = 2.39996322972865332 * static_cast<double>(id);
      const double x = r * std::cos(phi), y = r * std::sin(phi);
      f.id.push_back(static_cast<std::int64_t>(++id));
      f.type.push_back(1);
      f.radius_m.push_back(1e-4);
      f.mass_kg.push_back(1e-6);
      f.x_m.push_back(x);
      f.y_m.push_back(y);
      f.z_m.push_back((static_cast<double>(l) + 0.5) * h / static_cast<double>(layers));
      f.vx_m_per_s.push_back(-spin_rad_per_s * y);
      f.vy_m_per_s.push_back(spin_rad_per_s * x);
      f.vz_m_per_s.push_back(0.0);
      f.omegax_rad_per_s.push_back(0.0);
      f.omegay_rad_per_s.push_back(0.0);
      f.omegaz_rad_per_s.push_back(0.0);
    }
  return f;
}

double uniform_density(double r0, double r1, double h, std::size_t n)
{
  return static_cast<double>(n) * 1e-6 / (kPi * (r1 * r1 - r0 * r0) * h);
}

CoarseGrainOptions grid(double r0, double r1, double h, std::size_t n_r, std::size_t n_z, double w)
{
  CoarseGrainOptions o;
  o.r_min_m = r0;
  o.r_max_m = r1;
  o.z_min_m = 0.0;
  o.z_max_m = h;
  o.n_r = n_r;
  o.n_z = n_z;
  o.width_m = w;
  o.cutoff = 5.0;
  return o;
}

TEST(CoarseGraining, UniformDensityDownToTheAxis)
{
  const double R = 0.02, H = 0.01, w = 1e-3;
  const auto f = uniform_rings(0.0, R, 2000, H, 100);
  const double rho0 = uniform_density(0.0, R, H, f.size());
  const auto field = coarse_grain({f}, grid(0.0, R, H, 40, 20, w));
  double worst = 0.0;
  for (std::size_t iz = 0; iz < 20; ++iz) {
    if (field.z_m(iz) > H - 5 * w) continue; // the top is open: no image there
    for (std::size_t ir = 0; ir < 40; ++ir)
      worst = std::max(worst, std::abs(field.density_kg_per_m3[field.index(ir, iz)] / rho0 - 1));
  }
  EXPECT_LT(worst, 0.01); // including the cells at r = w/4 and at the outer wall and the bottom

  // without images the walls lose half the kernel: the check above can fail
  auto no_images = grid(0.0, R, H, 40, 20, w);
  no_images.images = false;
  const auto bare = coarse_grain({f}, no_images);
  EXPECT_LT(bare.density_kg_per_m3[bare.index(39, 10)] / rho0, 0.7);
  EXPECT_LT(bare.density_kg_per_m3[bare.index(10, 0)] / rho0, 0.7);
}

TEST(CoarseGraining, UniformDensityInTheRing)
{
  const double Ri = 0.0147, Ro = 0.055, H = 0.018, w = 1.1e-3;
  const auto f = uniform_rings(Ri, Ro, 3000, H, 80);
  const double rho0 = uniform_density(Ri, Ro, H, f.size());
  const auto field = coarse_grain({f}, grid(Ri, Ro, H, 36, 16, w));
  for (std::size_t iz = 0; iz < 16; ++iz) {
    if (field.z_m(iz) > H - 5 * w) continue;
    for (std::size_t ir = 0; ir < 36; ++ir)
      EXPECT_NEAR(field.density_kg_per_m3[field.index(ir, iz)] / rho0, 1.0, 0.01)
          << "r = " << field.r_m(ir) << " m, z = " << field.z_m(iz) << " m";
  }
}

// A quarter of the ring (the grains at 0 <= phi < pi/2) in a cell of sectors = 4 has the ring's
// density; taken for the whole ring, a quarter of it.
TEST(CoarseGraining, ASectorHasTheDensityOfTheRing)
{
  const double Ri = 0.0147, Ro = 0.055, H = 0.018, w = 1.1e-3;
  const auto ring = uniform_rings(Ri, Ro, 3000, H, 80);
  const double rho0 = uniform_density(Ri, Ro, H, ring.size());
  ParticleFrame quarter;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (!(ring.x_m[i] > 0.0 && ring.y_m[i] >= 0.0)) continue;
    quarter.id.push_back(ring.id[i]);
    quarter.type.push_back(ring.type[i]);
    quarter.radius_m.push_back(ring.radius_m[i]);
    quarter.mass_kg.push_back(ring.mass_kg[i]);
    quarter.x_m.push_back(ring.x_m[i]);
    quarter.y_m.push_back(ring.y_m[i]);
    quarter.z_m.push_back(ring.z_m[i]);
    quarter.vx_m_per_s.push_back(0.0);
    quarter.vy_m_per_s.push_back(0.0);
    quarter.vz_m_per_s.push_back(0.0);
    quarter.omegax_rad_per_s.push_back(0.0);
    quarter.omegay_rad_per_s.push_back(0.0);
    quarter.omegaz_rad_per_s.push_back(0.0);
  }
  for (double w_m : {w, 0.0}) { // the kernel and plain bins
    auto o = grid(Ri, Ro, H, 18, 8, w_m);
    o.sectors = 4;
    const auto field = coarse_grain({quarter}, o);
    o.sectors = 1;
    const auto as_ring = coarse_grain({quarter}, o);
    for (std::size_t iz = 1; iz + 1 < 8; ++iz)
      for (std::size_t ir = 0; ir < 18; ++ir) {
        const auto c = field.index(ir, iz);
        // a quarter of the golden-angle azimuths: the share of each cell to a few per cent
        EXPECT_NEAR(field.density_kg_per_m3[c] / rho0, 1.0, 0.06)
            << "w = " << w_m << ", cell " << c;
        EXPECT_NEAR(as_ring.density_kg_per_m3[c] / field.density_kg_per_m3[c], 0.25, 1e-12);
      }
  }
  auto bad = grid(Ri, Ro, H, 18, 8, w);
  bad.sectors = 0;
  EXPECT_THROW(coarse_grain({quarter}, bad), std::invalid_argument);
}

TEST(CoarseGraining, PlainBinningIsMassOverVolume)
{
  const double Ri = 0.0147, Ro = 0.055, H = 0.018;
  const auto f = uniform_rings(Ri, Ro, 40000, H, 9);
  const double rho0 = uniform_density(Ri, Ro, H, f.size());
  const auto field = coarse_grain({f}, grid(Ri, Ro, H, 20, 9, 0.0));
  EXPECT_EQ(field.grain_samples, f.size());
  for (std::size_t c = 0; c < 20 * 9; ++c)
    EXPECT_NEAR(field.density_kg_per_m3[c] / rho0, 1.0, 0.02);
}

TEST(CoarseGraining, MassIsKept)
{
  const double Ri = 0.0147, Ro = 0.055, H = 0.018, w = 1.1e-3;
  const auto f = uniform_rings(Ri, Ro, 500, H, 40);
  auto o = grid(Ri, Ro, H + 6 * w, 80, 60, w); // room above the open top
  const auto field = coarse_grain({f}, o);
  double mass = 0.0;
  const double hr = (Ro - Ri) / 80, hz = o.z_max_m / 60;
  for (std::size_t iz = 0; iz < 60; ++iz)
    for (std::size_t ir = 0; ir < 80; ++ir)
      mass += field.density_kg_per_m3[field.index(ir, iz)] * 2 * kPi * field.r_m(ir) * hr * hz;
  EXPECT_NEAR(mass / (static_cast<double>(f.size()) * 1e-6), 1.0, 0.005);
}

TEST(CoarseGraining, RigidRotationGivesItsRateExactly)
{
  const double Ri = 0.0147, Ro = 0.055, H = 0.018, w = 1.1e-3, spin = 0.25;
  // random positions, so that nothing but the rotation is regular
  auto f = uniform_rings(Ri, Ro, 200, H, 20, spin);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-5e-4, 5e-4);
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.x_m[i] += jitter(rng);
    f.y_m[i] += jitter(rng);
    f.vx_m_per_s[i] = -spin * f.y_m[i];
    f.vy_m_per_s[i] = spin * f.x_m[i];
  }
  auto g = f;
  for (auto &v : g.vx_m_per_s) v *= 1.0; // a second, identical snapshot
  for (const double width : {w, 0.0}) {
    const auto field = coarse_grain({f, g}, grid(Ri, Ro, H, 30, 12, width));
    std::size_t occupied = 0;
    for (std::size_t c = 0; c < 30 * 12; ++c) {
      if (!(field.density_kg_per_m3[c] > 0.0)) continue;
      ++occupied;
      EXPECT_NEAR(field.omega_rad_per_s[c], spin, 1e-12 * spin);
      EXPECT_NEAR(field.omega_error_rad_per_s[c], 0.0, 1e-12 * spin);
      EXPECT_NEAR(field.density_error_kg_per_m3[c], 0.0, 1e-12 * field.density_kg_per_m3[c]);
    }
    EXPECT_GT(occupied, 300u);
  }
}

TEST(CoarseGraining, ErrorsFromTheScatterBetweenSnapshots)
{
  const double Ri = 0.0147, Ro = 0.055, H = 0.018, w = 1.1e-3;
  const auto one = uniform_rings(Ri, Ro, 300, H, 30, 0.1);
  auto two = one;
  for (auto &m : two.mass_kg) m *= 2.0; // twice the density, same rotation
  for (std::size_t i = 0; i < two.size(); ++i) {
    two.vx_m_per_s[i] *= 3.0; // three times the rate
    two.vy_m_per_s[i] *= 3.0;
  }
  const auto a = coarse_grain({one}, grid(Ri, Ro, H, 20, 8, w));
  const auto b = coarse_grain({one, two}, grid(Ri, Ro, H, 20, 8, w));
  EXPECT_EQ(b.snapshots, 2u);
  const std::size_t c = b.index(10, 3);
  const double rho = a.density_kg_per_m3[c];
  EXPECT_NEAR(b.density_kg_per_m3[c], 1.5 * rho, 1e-9 * rho);
  EXPECT_NEAR(b.density_error_kg_per_m3[c], 0.5 * rho, 1e-9 * rho); // s / sqrt(2) of rho, 2 rho
  // mass-weighted: (1 * 0.1 + 2 * 0.3) / 3, error from the weighted scatter
  EXPECT_NEAR(b.omega_rad_per_s[c], 0.7 / 3.0, 1e-12);
  const double om = 0.7 / 3.0;
  const double expected =
      std::sqrt(2.0 * (1.0 * (0.1 - om) * (0.1 - om) + 4.0 * (0.3 - om) * (0.3 - om))) / 3.0;
  EXPECT_NEAR(b.omega_error_rad_per_s[c], expected, 1e-12);
}

// The fine-grid convolution against the direct kernel: a random packing, every cell.
TEST(CoarseGraining, FineGridAgreesWithTheDirectKernel)
{
  const double Ri = 0.0147, Ro = 0.055, H = 0.018, w = 1.1e-3, spin = 0.3;
  auto f = uniform_rings(Ri, Ro, 150, H, 20, spin);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> jitter(-1e-3, 1e-3), noise(-0.05, 0.05);
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.x_m[i] += jitter(rng);
    f.y_m[i] += jitter(rng);
    f.z_m[i] = std::clamp(f.z_m[i] + jitter(rng), 1e-5, H);
    f.vx_m_per_s[i] = -(spin + noise(rng)) * f.y_m[i];
    f.vy_m_per_s[i] = (spin + noise(rng)) * f.x_m[i];
  }
  const auto direct_options = grid(Ri, Ro, H, 34, 14, w);
  const auto direct = coarse_grain({f}, direct_options);
  double rho_max = 0.0;
  for (const double rho : direct.density_kg_per_m3) rho_max = std::max(rho_max, rho);
  for (const double fine : {w / 4, w / 8}) {
    auto o = direct_options;
    o.fine_cell_m = fine;
    const auto field = coarse_grain({f}, o);
    EXPECT_EQ(field.grain_samples, direct.grain_samples);
    double worst_rho = 0.0, worst_omega = 0.0;
    for (std::size_t c = 0; c < 34 * 14; ++c) {
      worst_rho =
          std::max(worst_rho, std::abs(field.density_kg_per_m3[c] - direct.density_kg_per_m3[c]));
      if (direct.density_kg_per_m3[c] > 0.2 * rho_max)
        worst_omega =
            std::max(worst_omega, std::abs(field.omega_rad_per_s[c] - direct.omega_rad_per_s[c]));
    }
    // a grain's widening by the linear weights is t (1 - t) h^2, h^2/6 on average: the
    // differences are of order h^2/w^2 per grain and average out over grains (measured 1.8e-3
    // and 3.6e-4 of the density at w/4 and w/8)
    const double tolerance = fine < w / 5 ? 6e-4 : 3e-3;
    EXPECT_LT(worst_rho / rho_max, tolerance) << "fine cell " << fine;
    EXPECT_LT(worst_omega / spin, tolerance) << "fine cell " << fine;
  }
}

TEST(CoarseGraining, FineGridKeepsUniformDensityAndRigidRotation)
{
  const double R = 0.02, H = 0.01, w = 1e-3, spin = 0.5;
  const auto f = uniform_rings(0.0, R, 2000, H, 100, spin);
  const double rho0 = uniform_density(0.0, R, H, f.size());
  auto o = grid(0.0, R, H, 40, 20, w);
  o.fine_cell_m = w / 4;
  const auto field = coarse_grain({f, f}, o);
  double worst = 0.0;
  for (std::size_t iz = 0; iz < 20; ++iz) {
    if (field.z_m(iz) > H - 5 * w) continue;
    for (std::size_t ir = 0; ir < 40; ++ir) {
      const std::size_t c = field.index(ir, iz);
      worst = std::max(worst, std::abs(field.density_kg_per_m3[c] / rho0 - 1));
      EXPECT_NEAR(field.omega_rad_per_s[c], spin, 1e-12 * spin);
    }
  }
  EXPECT_LT(worst, 0.01); // down to the axis, at the outer wall and at the bottom
}

TEST(CoarseGraining, BadOptionsAreNamed)
{
  const auto f = uniform_rings(0.01, 0.02, 10, 0.01, 2);
  auto o = grid(0.01, 0.02, 0.01, 4, 4, 1e-3);
  o.r_max_m = 0.005;
  try {
    coarse_grain({f}, o);
    FAIL();
  } catch (const std::invalid_argument &e) {
    EXPECT_CONTAINS(e.what(), "r range [0.01, 0.005]");
  }
  o = grid(0.01, 0.02, 0.01, 4, 4, -1.0);
  EXPECT_THROW(coarse_grain({f}, o), std::invalid_argument);
  o = grid(0.01, 0.02, 0.01, 0, 4, 1e-3);
  EXPECT_THROW(coarse_grain({f}, o), std::invalid_argument);
  o = grid(0.01, 0.02, 0.01, 4, 4, 1e-3);
  o.type = 7;
  try {
    coarse_grain({f}, o);
    FAIL();
  } catch (const std::invalid_argument &e) {
    EXPECT_CONTAINS(e.what(), "no grain of type 7");
  }
  EXPECT_THROW(coarse_grain({}, grid(0.01, 0.02, 0.01, 4, 4, 1e-3)), std::invalid_argument);
  o = grid(0.01, 0.02, 0.01, 4, 4, 1e-3);
  o.fine_cell_m = 0.6e-3;
  try {
    coarse_grain({f}, o);
    FAIL();
  } catch (const std::invalid_argument &e) {
    EXPECT_CONTAINS(e.what(), "fine cell = 0.0006 m must be at most half the width 0.001 m");
  }
}

} // namespace
