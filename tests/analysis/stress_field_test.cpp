// The coarse-grained stress field against closed forms: the kinetic stress of grains whose
// fluctuations are known, the contact stress integrated over the cell against contact_stress's
// sum f (x) l / V, and the projection on the cylindrical basis.

#include "splitbottom/contacts/contact_stress.hpp"
#include "splitbottom/fields/stress_field.hpp"

#include "contact_test_support.hpp"
#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace {

using namespace splitbottom;
constexpr double kPi = 3.14159265358979323846;
constexpr double Ri = 0.0147, Ro = 0.055, H = 0.018;

void push_grain(ParticleFrame &f, double x, double y, double z, double vx, double vy, double vz)
{
  f.id.push_back(static_cast<std::int64_t>(f.id.size() + 1));
  f.type.push_back(1);
  f.radius_m.push_back(1e-4);
  f.mass_kg.push_back(1e-6);
  f.x_m.push_back(x);
  f.y_m.push_back(y);
  f.z_m.push_back(z);
  f.vx_m_per_s.push_back(vx);
  f.vy_m_per_s.push_back(vy);
  f.vz_m_per_s.push_back(vz);
  f.omegax_rad_per_s.push_back(0.0);
  f.omegay_rad_per_s.push_back(0.0);
  f.omegaz_rad_per_s.push_back(0.0);
}

StressFieldOptions cells(std::size_t n_r, std::size_t n_z, double w, double fine = 0.0)
{
  StressFieldOptions o;
  o.grid.r_min_m = Ri;
  o.grid.r_max_m = Ro;
  o.grid.z_min_m = 0.0;
  o.grid.z_max_m = H;
  o.grid.n_r = n_r;
  o.grid.n_z = n_z;
  o.grid.width_m = w;
  o.grid.fine_cell_m = fine;
  o.grid.cutoff = 4.0;
  return o;
}

// Grains of a rigid rotation, each twice at the same place with v_z = +s and -s: the mean flow is
// the rotation, the fluctuation is +-s along z, so sigma^k_zz = rho s^2 and nothing else.
TEST(StressField, KineticStressOfKnownFluctuations)
{
  const double spin = 0.4, s = 0.01;
  ParticleFrame f;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double r = std::sqrt(Ri * Ri + u(rng) * (Ro * Ro - Ri * Ri)), phi = 2 * kPi * u(rng);
    const double x = r * std::cos(phi), y = r * std::sin(phi), z = H * u(rng);
    push_grain(f, x, y, z, -spin * y, spin * x, s);
    push_grain(f, x, y, z, -spin * y, spin * x, -s);
  }
  ContactSet none;
  none.frames = 1;
  for (const double fine : {0.0, 2.5e-4}) {
    const auto field = coarse_grain_stress({f}, {none}, cells(20, 8, 1e-3, fine));
    EXPECT_EQ(field.grain_samples, f.size());
    std::size_t checked = 0;
    for (std::size_t c = 0; c < 20 * 8; ++c) {
      const double rho = field.density_kg_per_m3[c];
      if (!(rho > 0.0)) continue;
      ++checked;
      EXPECT_NEAR(field.kinetic(StressComponent::zz, c) / (rho * s * s), 1.0, 1e-9);
      for (const auto k : {StressComponent::rr, StressComponent::phiphi, StressComponent::rphi,
                           StressComponent::rz, StressComponent::phiz})
        EXPECT_NEAR(field.kinetic(k, c) / (rho * s * s), 0.0, 1e-9) << to_string(k);
      EXPECT_NEAR(field.omega_rad_per_s[c], spin, 1e-12);
      EXPECT_NEAR(field.pressure_Pa[c], rho * s * s / 3.0, 1e-9 * rho * s * s);
    }
    EXPECT_EQ(checked, 160u);
  }
}

// Random contacts inside the cell: the plain-binned contact stress times the cell volumes sums to
// the virial sum f (x) l, which contact_stress divides by the region's volume.
TEST(StressField, ContactStressIntegratesToTheRegionStress)
{
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0), n(-1.0, 1.0);
  ContactSet set;
  set.frames = 1;
  const double a = 5e-4, margin = 2 * a;
  for (int i = 0; i < 3000; ++i) {
    const double r = Ri + margin + u(rng) * (Ro - Ri - 2 * margin), phi = 2 * kPi * u(rng);
    const double z = margin + u(rng) * (H - 2 * margin);
    auto c = test::make_contact({r * std::cos(phi), r * std::sin(phi), z}, {n(rng), n(rng), n(rng)},
                                1e-3 * (0.5 + u(rng)), a, 1e-5);
    c.force_N[0] += 2e-4 * n(rng); // a tangential part
    set.contacts.push_back(c);
    set.grains.push_back(test::make_grain(i + 1, c.point_m, a));
  }
  ParticleFrame f;
  push_grain(f, 0.03, 0.0, 0.01, 0.0, 0.0, 0.0);
  const double volume = kPi * (Ro * Ro - Ri * Ri) * H;
  const auto region = contact_stress(set, volume);
  ASSERT_TRUE(region.ok()) << region.reason;
  for (const std::size_t points : {1u, 4u}) {
    auto o = cells(12, 6, 0.0);
    o.branch_points = points;
    const auto field = coarse_grain_stress({f}, {set}, o);
    EXPECT_EQ(field.contact_samples, points * set.contacts.size());
    const double hr = (Ro - Ri) / 12, hz = H / 6;
    double trace_volume = 0.0;
    for (std::size_t iz = 0; iz < 6; ++iz)
      for (std::size_t ir = 0; ir < 12; ++ir) {
        const double r1 = Ri + static_cast<double>(ir) * hr, r2 = r1 + hr;
        const std::size_t c = field.index(ir, iz);
        trace_volume +=
            (field.contact(StressComponent::rr, c) + field.contact(StressComponent::phiphi, c) +
             field.contact(StressComponent::zz, c)) *
            kPi * (r2 * r2 - r1 * r1) * hz;
      }
    EXPECT_NEAR(trace_volume / 3.0 / volume, region.pressure_Pa, 1e-12 * region.pressure_Pa);
  }
  // with the kernel and its images the stress is kept to the curvature of the torus
  auto o = cells(36, 16, 1e-3, 2.5e-4);
  const auto field = coarse_grain_stress({f}, {set}, o);
  const double hr = (Ro - Ri) / 36, hz = H / 16;
  double trace_volume = 0.0;
  for (std::size_t iz = 0; iz < 16; ++iz)
    for (std::size_t ir = 0; ir < 36; ++ir) {
      const std::size_t c = field.index(ir, iz);
      trace_volume += 3.0 * (field.pressure_Pa[c]) * 2 * kPi * field.r_m(ir) * hr * hz;
    }
  // the top is open: contacts within the kernel's reach of z = H lose the part above
  EXPECT_NEAR(trace_volume / 3.0 / volume / region.pressure_Pa, 1.0, 0.03);
}

// A contact at azimuth 90 degrees: along y it is radial there, along x azimuthal.
TEST(StressField, ProjectsOnTheCylindricalBasis)
{
  const double a = 5e-4, r = 0.03, z = 0.009, f_N = 2e-3;
  ParticleFrame f;
  push_grain(f, 0.0, r, z, 0.0, 0.0, 0.0);
  auto o = cells(4, 3, 0.0);
  o.branch_points = 1; // at the branch's midpoint, i.e. the contact point of equal grains
  const double hr = (Ro - Ri) / 4, hz = H / 3;
  const std::size_t ir = static_cast<std::size_t>((r - Ri) / hr), iz = 1;
  const double r1 = Ri + static_cast<double>(ir) * hr, r2 = r1 + hr;
  const double cell_volume = kPi * (r2 * r2 - r1 * r1) * hz;
  const double fl = f_N * 2 * a; // repulsive: f . l > 0, compression positive
  struct Case {
    std::array<double, 3> normal;
    StressComponent component;
  };
  for (const Case &k :
       {Case{{0, 1, 0}, StressComponent::rr}, Case{{1, 0, 0}, StressComponent::phiphi},
        Case{{0, 0, 1}, StressComponent::zz}}) {
    ContactSet set;
    set.frames = 1;
    set.contacts.push_back(test::make_contact({0.0, r, z}, k.normal, f_N, a));
    const auto field = coarse_grain_stress({f}, {set}, o);
    const std::size_t c = field.index(ir, iz);
    for (std::size_t j = 0; j < kStressComponents; ++j) {
      const auto comp = static_cast<StressComponent>(j);
      EXPECT_NEAR(field.contact(comp, c) * cell_volume, comp == k.component ? fl : 0.0, 1e-12 * fl)
          << to_string(comp);
    }
  }
}

// Layer means by hand: two radial cells weighted by their radius (the ring's volume), the weight
// above from the rows above plus half the row's own.
TEST(StressField, LayerMeansAndTheWeightAbove)
{
  StressField f;
  f.options = cells(2, 3, 0.0);
  f.options.grid.r_min_m = 0.01;
  f.options.grid.r_max_m = 0.03;  // cell centres 0.015 and 0.025 m
  f.options.grid.z_max_m = 0.003; // rows 1 mm high
  const std::size_t n = 6;
  f.density_kg_per_m3 = {1000, 2000, 1000, 2000, 500, 500};
  f.pressure_Pa = {3, 5, 2, 2, 1, 1};
  f.pressure_error_Pa.assign(n, 0.0);
  for (std::size_t a = 0; a < kStressComponents; ++a) {
    f.contact_Pa[a].assign(n, 0.0);
    f.kinetic_Pa[a].assign(n, 0.0);
  }
  f.contact_Pa[2] = {6, 9, 0, 0, 0, 0};
  f.kinetic_Pa[2] = {0, 3, 0, 0, 0, 0};
  const double g = 10.0;
  const auto rows = layer_means(f, g);
  ASSERT_EQ(rows.size(), 3u);
  const double w1 = 0.015 / 0.04, w2 = 0.025 / 0.04;
  EXPECT_NEAR(rows[0].density_kg_per_m3, 1000 * w1 + 2000 * w2, 1e-9);
  EXPECT_NEAR(rows[0].pressure_Pa, 3 * w1 + 5 * w2, 1e-12);
  EXPECT_NEAR(rows[0].sigma_zz_Pa, 6 * w1 + 12 * w2, 1e-12);
  EXPECT_NEAR(rows[0].contact_pressure_Pa, (6 * w1 + 9 * w2) / 3, 1e-12);
  EXPECT_NEAR(rows[0].kinetic_pressure_Pa, 3 * w2 / 3, 1e-12);
  const double rho0 = 1000 * w1 + 2000 * w2;
  EXPECT_NEAR(rows[2].weight_above_Pa, 0.5 * g * 500 * 1e-3, 1e-9);
  EXPECT_NEAR(rows[0].weight_above_Pa, g * 1e-3 * (500 + rho0 + 0.5 * rho0), 1e-9);
  EXPECT_THROW(layer_means(f, 0.0), std::invalid_argument);
}

// Two glued grains touching are a wall against a wall: make_contact_set leaves the pair out
// (and counts it), so the stress has no share of it; a mobile grain against a wall counts.
TEST(StressField, LeavesOutContactsBetweenWallGrains)
{
  const double a = 5e-4, z = 0.009;
  ParticleFrame f;
  push_grain(f, 0.03, 0.0, z + a, 0.0, 0.0, 0.0);
  push_grain(f, 0.03, 0.0, z - a, 0.0, 0.0, 0.0);
  push_grain(f, 0.03 + 2 * a, 0.0, z - a, 0.0, 0.0, 0.0);
  for (auto &r : f.radius_m) r = a;
  f.type = {2, 3, 1};
  ContactFrame c;
  c.timestep = f.timestep;
  auto pair = [&](std::int64_t i, std::int64_t j, double dx, double dz) {
    c.id1.push_back(i);
    c.id2.push_back(j);
    c.distance_m.push_back(std::hypot(dx, dz));
    c.dx_m.push_back(dx);
    c.dy_m.push_back(0.0);
    c.dz_m.push_back(dz);
    c.fnx_N.push_back(1e-3 * dx / std::hypot(dx, dz));
    c.fny_N.push_back(0.0);
    c.fnz_N.push_back(1e-3 * dz / std::hypot(dx, dz));
    c.ftx_N.push_back(0.0);
    c.fty_N.push_back(0.0);
    c.ftz_N.push_back(0.0);
    c.branch.push_back(ContactBranch::loading);
    c.max_overlap_m.push_back(0.0);
    c.pulloff_force_N.push_back(0.0);
  };
  pair(1, 2, 0.0, 2 * a); // glued on glued
  pair(3, 2, 2 * a, 0.0); // mobile on glued
  const auto set = make_contact_set(c, f);
  EXPECT_EQ(set.wall_pairs_left_out, 1u);
  ASSERT_EQ(set.contacts.size(), 1u);
  EXPECT_EQ(set.contacts[0].id1, 3);
  EXPECT_EQ(make_contact_set(c, f, 0).contacts.size(), 2u); // every pair kept

  auto o = cells(4, 3, 0.0);
  f.type = {1, 1, 1}; // the kinetic part needs grains of the type
  const auto field = coarse_grain_stress({f}, {set}, o);
  EXPECT_EQ(field.wall_pairs_left_out, 1u);
  EXPECT_EQ(field.contact_samples, o.branch_points);
}

TEST(StressField, BadInputIsNamed)
{
  ParticleFrame f;
  push_grain(f, 0.03, 0.0, 0.01, 0.0, 0.0, 0.0);
  ContactSet set;
  set.frames = 1;
  try {
    coarse_grain_stress({f, f}, {set}, cells(4, 4, 0.0));
    FAIL();
  } catch (const std::invalid_argument &e) {
    EXPECT_CONTAINS(e.what(), "1 contact sets for 2 particle snapshots");
  }
  auto o = cells(4, 4, 0.0);
  o.branch_points = 0;
  EXPECT_THROW(coarse_grain_stress({f}, {set}, o), std::invalid_argument);
  o = cells(4, 4, 1e-3, 8e-4);
  try {
    coarse_grain_stress({f}, {set}, o);
    FAIL();
  } catch (const std::invalid_argument &e) {
    EXPECT_CONTAINS(e.what(), "fine cell");
  }
}

} // namespace
