// Force statistics: Shaebani's relation on a lattice with a known pressure, the PDF and its
// stretched-exponential tail, the strain-rate eigen-directions, and the failure statuses.

#include "contact_test_support.hpp"
#include "test_support.hpp"

#include "splitbottom/contacts/contact_region.hpp"
#include "splitbottom/contacts/contact_stress.hpp"
#include "splitbottom/contacts/force_pdf.hpp"
#include "splitbottom/contacts/force_statistics.hpp"
#include "splitbottom/contacts/strain_rate_directions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace splitbottom {
namespace {

using test::make_contact;
using test::make_grain;

const double kPi = std::acos(-1.0);

// A periodic simple cubic lattice of n^3 grains of radius a at spacing s = 2a - delta, every
// contact carrying f = k delta: sigma = f s / s^3 on the diagonal, so p = k delta / s^2.
ContactSet cubic_lattice(int n, double a, double delta, double k)
{
  const double s = 2.0 * a - delta;
  ContactSet set;
  set.frames = 1;
  auto id = [n](int i, int j, int l) { return 1 + i + n * (j + n * l); };
  for (int l = 0; l < n; ++l)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        set.grains.push_back(make_grain(id(i, j, l), {i * s, j * s, l * s}, a, 6));
        for (int axis = 0; axis < 3; ++axis) {
          std::array<double, 3> normal{0, 0, 0};
          normal[axis] = -1.0; // x(id1) - x(neighbour at +axis)
          auto c = make_contact({i * s, j * s, l * s}, normal, k * delta, a, delta);
          c.id1 = id(i, j, l);
          c.id2 = id((i + (axis == 0)) % n, (j + (axis == 1)) % n, (l + (axis == 2)) % n);
          set.contacts.push_back(c);
        }
      }
  return set;
}

TEST(ContactStress, ShaebaniOnACubicLattice)
{
  const double a = 1e-3, delta = 2e-5, k = 100.0, s = 2.0 * a - delta;
  const int n = 4;
  const auto set = cubic_lattice(n, a, delta, k);
  const auto st = contact_stress(set, n * n * n * s * s * s);
  ASSERT_TRUE(st.ok()) << st.reason;
  const double p = k * delta / (s * s); // analytic
  EXPECT_NEAR(st.pressure_Pa, p, 1e-12 * p);
  EXPECT_NEAR(st.stress_Pa[0], p, 1e-12 * p);
  EXPECT_NEAR(st.stress_Pa[1], 0.0, 1e-12 * p);
  EXPECT_NEAR(st.solid_fraction, 4.0 / 3.0 * kPi * a * a * a / (s * s * s), 1e-12);
  EXPECT_DOUBLE_EQ(st.coordination, 6.0);
  EXPECT_NEAR(st.g2, s / (2.0 * a), 1e-12);
  // 4 pi a^2 p / (phi C g2) = k delta
  EXPECT_NEAR(st.mean_force_N, k * delta, 1e-15);
  EXPECT_NEAR(st.shaebani_mean_force_N, k * delta, 1e-12 * k * delta);
}

TEST(ContactStress, FailuresCarryAReason)
{
  auto st = contact_stress(ContactSet{{}, 1, {}, {}}, 1e-6);
  EXPECT_EQ(st.status, MeasureStatus::no_contacts);
  EXPECT_FALSE(st.reason.empty());
  st = contact_stress(cubic_lattice(2, 1e-3, 1e-5, 100), 0.0);
  EXPECT_EQ(st.status, MeasureStatus::bad_input);
  EXPECT_FALSE(st.reason.empty());
}

TEST(ForcePdf, NormalisesToOneWithPoissonErrors)
{
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss(1.0, 0.7);
  std::vector<double> x(5000);
  for (auto &v : x) v = gauss(rng);
  const auto pdf = make_force_pdf(x, {0.1});
  EXPECT_NEAR(pdf.integral(), 1.0, 1e-12);
  std::size_t total = 0;
  for (const auto &b : pdf.bins) {
    total += b.count;
    EXPECT_NEAR(b.error, std::sqrt(static_cast<double>(b.count)) / (5000 * 0.1), 1e-15);
    EXPECT_NEAR(b.hi - b.lo, 0.1, 1e-12);
  }
  EXPECT_EQ(total, 5000u);
  EXPECT_TRUE(make_force_pdf({}, {}).bins.empty());
  EXPECT_THROW(make_force_pdf(x, {0.0}), std::invalid_argument);
}

// Samples of P(x) ~ exp(-(x/f0)^alpha) on x > 0: (x/f0)^alpha is Gamma(1/alpha, 1) distributed.
std::vector<double> stretched_samples(double alpha, double f0, std::size_t n, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::gamma_distribution<double> gamma(1.0 / alpha, 1.0);
  std::vector<double> x(n);
  for (auto &v : x) v = f0 * std::pow(gamma(rng), 1.0 / alpha);
  return x;
}

TEST(StretchedExponentialTail, RecoversAlphaAndF0WithinErrors)
{
  const double alpha = 1.6, f0 = 1.4;
  const auto fit = fit_stretched_exponential_tail(
      make_force_pdf(stretched_samples(alpha, f0, 40000, 12345), {0.1}));
  ASSERT_TRUE(fit.ok()) << fit.reason;
  EXPECT_NEAR(fit.value("alpha"), alpha, 3.0 * fit.error("alpha"));
  EXPECT_NEAR(fit.value("f0"), f0, 3.0 * fit.error("f0"));
  EXPECT_LT(fit.error("alpha"), 0.1);
  // the prefactor of the normalised density: alpha / (f0 Gamma(1/alpha))
  EXPECT_NEAR(fit.value("log_A"), std::log(alpha / (f0 * std::tgamma(1.0 / alpha))),
              3.0 * fit.error("log_A"));
}

TEST(StretchedExponentialTail, ErrorsMatchTheScatter)
{
  const double alpha = 1.2, f0 = 0.9;
  std::vector<double> pulls_alpha, pulls_f0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const auto fit =
        fit_stretched_exponential_tail(make_force_pdf(stretched_samples(alpha, f0, 5000, seed)));
    ASSERT_TRUE(fit.ok()) << fit.reason;
    pulls_alpha.push_back((fit.value("alpha") - alpha) / fit.error("alpha"));
    pulls_f0.push_back((fit.value("f0") - f0) / fit.error("f0"));
  }
  for (const auto &pulls : {pulls_alpha, pulls_f0}) {
    const auto st = test::pull_stats(pulls);
    // the maximum-likelihood estimates carry a small finite-sample bias (about -0.4 sigma for
    // tails of ~1500 forces, falling with their size); the errors are right
    EXPECT_LT(std::abs(st.mean), 0.7);
    EXPECT_GT(st.sd, 0.7);
    EXPECT_LT(st.sd, 1.35);
  }
}

TEST(StretchedExponentialTail, TooFewInTheTail)
{
  const auto fit = fit_stretched_exponential_tail(make_force_pdf({0.2, 0.5, 0.9, 1.2, 1.5, 2.5}));
  test::expect_clean_failure(fit, FitStatus::too_few_points);
}

// v = omega(r) r e_phi with omega = r / (1 m): the rate of stretching d.D.d of a direction.
double stretching_rate(const std::array<double, 3> &p, const std::array<double, 3> &d)
{
  auto v = [](const std::array<double, 3> &x) {
    const double omega = std::hypot(x[0], x[1]);
    return std::array<double, 3>{-omega * x[1], omega * x[0], 0.0};
  };
  double rate = 0.0, h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    auto lo = p, hi = p;
    lo[j] -= h, hi[j] += h;
    const auto vl = v(lo), vh = v(hi);
    for (int i = 0; i < 3; ++i) rate += d[i] * (vh[i] - vl[i]) / (2 * h) * d[j];
  }
  return rate;
}

TEST(StrainRateDirections, RadialStepInOmega)
{
  // point with e_r = (0.6, 0.8, 0), e_phi = (-0.8, 0.6, 0); grad omega along e_r
  const std::array<double, 3> p{0.03, 0.04, 0.01};
  const auto d = strain_rate_directions(p, 5.0, 0.0);
  ASSERT_TRUE(d);
  const double s = 1.0 / std::sqrt(2.0);
  const std::array<double, 3> compressive{-1.4 * s, -0.2 * s, 0.0}, tensile{-0.2 * s, 1.4 * s, 0.0},
      neutral{0.0, 0.0, -1.0};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(d->compressive[i], compressive[i], 1e-12);
    EXPECT_NEAR(d->tensile[i], tensile[i], 1e-12);
    EXPECT_NEAR(d->neutral[i], neutral[i], 1e-12);
  }
  // and they are what the names say for omega increasing with r
  EXPECT_LT(stretching_rate(p, compressive), -1e-4);
  EXPECT_GT(stretching_rate(p, tensile), 1e-4);
  EXPECT_NEAR(stretching_rate(p, neutral), 0.0, 1e-9);
  EXPECT_FALSE(strain_rate_directions({0, 0, 0.01}, 1.0, 0.0));
  EXPECT_FALSE(strain_rate_directions(p, 0.0, 0.0));
}

// A unit vector at angle theta from d, turned towards e (orthogonal to d).
std::array<double, 3> tilt(const std::array<double, 3> &d, const std::array<double, 3> &e,
                           double cos_theta)
{
  const double sn = std::sqrt(1.0 - cos_theta * cos_theta);
  return {cos_theta * d[0] + sn * e[0], cos_theta * d[1] + sn * e[1], cos_theta * d[2] + sn * e[2]};
}

TEST(StrainRateDirections, SplitPutsEachContactWhereItBelongs)
{
  // omega a step in r, with a tilted gradient (d omega/dr, d omega/dz) = (1, 1) at some points
  for (const double dz : {0.0, 1.0}) {
    const OmegaGradient gradient = [dz](double, double) {
      return std::optional<std::array<double, 2>>({1.0, dz});
    };
    std::vector<ContactSample> contacts;
    std::vector<std::optional<EigenDirection>> expected;
    const double forces[3] = {3e-3, -1e-3, 1e-3};
    for (const auto &p :
         {std::array<double, 3>{0.05, 0.0, 0.01}, {0.03, 0.04, 0.02}, {-0.02, 0.07, 0.005}}) {
      const auto d = *strain_rate_directions(p, 1.0, dz);
      for (int k = 0; k < 3; ++k) {
        const auto dir = static_cast<EigenDirection>(k);
        const auto &other = d[static_cast<EigenDirection>((k + 1) % 3)];
        // along the direction, either way round, and tilted to |cos| = 0.95: belongs
        for (const double sign : {1.0, -1.0}) {
          auto v = tilt(d[dir], other, 0.95);
          contacts.push_back(make_contact(p, {sign * v[0], sign * v[1], sign * v[2]}, forces[k]));
          expected.push_back(dir);
        }
        // tilted to |cos| = 0.85, halfway to nothing: belongs nowhere
        contacts.push_back(make_contact(p, tilt(d[dir], other, 0.85), 7.0));
        expected.push_back(std::nullopt);
      }
      // along n = grad omega: in the shear plane at 45 degrees to both, not neutral
      const double g = std::hypot(1.0, dz), r = std::hypot(p[0], p[1]);
      contacts.push_back(make_contact(p, {p[0] / r / g, p[1] / r / g, dz / g}, 7.0));
      expected.push_back(std::nullopt);
      for (std::size_t i = 0; i < contacts.size(); ++i) {
        const auto got = classify_contact(contacts[i].unit_normal(),
                                          *strain_rate_directions(contacts[i].point_m, 1.0, dz));
        if (expected[i].has_value()) {
          ASSERT_TRUE(got.has_value()) << "contact " << i;
          EXPECT_EQ(*got, *expected[i]) << "contact " << i;
        } else {
          EXPECT_FALSE(got.has_value()) << "contact " << i << " in " << to_string(*got);
        }
      }
    }
    const auto split = split_by_direction(contacts, gradient, 2e-3);
    EXPECT_EQ(split.n_contacts, contacts.size());
    EXPECT_EQ(split.n_without_gradient, 0u);
    for (int k = 0; k < 3; ++k) {
      const auto &dir = split.directions[k];
      EXPECT_EQ(dir.contacts.size(), 6u);
      for (const auto i : dir.contacts) EXPECT_EQ(expected[i], dir.direction);
      EXPECT_NEAR(dir.mean_force_N, forces[k], 1e-15);
      EXPECT_NEAR(dir.relative_mean_force_N, forces[k] - 2e-3, 1e-15);
      EXPECT_NEAR(dir.pdf.integral(), 1.0, 1e-12);
    }
  }
}

BandGeometry paper_band()
{
  BandGeometry b;
  b.H_m = 0.0365;
  b.Rs_m = 0.085;
  b.beta = 2.52;
  b.Wtop_m = 0.0117;
  b.gamma = 0.507;
  return b;
}

// The paper's band sampled on 1 mm cells: the measured gradient points where the fitted laws'
// does, a linear field's gradient is exact, and contacts land in the same eigen-directions.
TEST(MeasuredOmegaGradient, FollowsTheBandAndSplitsContactsAlike)
{
  const auto band = paper_band();
  Profile linear, banded;
  for (double z = 0.0005; z < band.H_m; z += 1e-3)
    for (double r = 0.0155; r < 0.11; r += 1e-3) {
      linear.push_back({r, z, 3.0 * r - 2.0 * z, 0.01});
      const auto Rc = band.centre_m(z);
      const auto W = band.width_m(z);
      if (Rc && W) banded.push_back({r, z, 0.5 + 0.5 * std::erf((r - *Rc) / *W), 0.01});
    }
  const auto exact = measured_omega_gradient(linear);
  const auto g = exact(0.05, 0.01);
  ASSERT_TRUE(g);
  EXPECT_NEAR((*g)[0], 3.0, 1e-9);
  EXPECT_NEAR((*g)[1], -2.0, 1e-9);
  EXPECT_FALSE(exact(0.2, 0.01)); // outside the grid
  EXPECT_FALSE(exact(0.05, -0.01));

  const auto measured = measured_omega_gradient(banded);
  const auto fitted = band_omega_gradient(band);
  std::vector<ContactSample> contacts;
  std::vector<EigenDirection> expected;
  std::size_t points = 0;
  for (double z = 0.1 * band.H_m; z < 0.9 * band.H_m; z += 0.004) {
    const double Rc = *band.centre_m(z), W = *band.width_m(z);
    for (const double u : {-0.7, 0.0, 0.7}) {
      const double r = Rc + u * W;
      const auto a = fitted(r, z), b = measured(r, z);
      ASSERT_TRUE(a && b);
      const double cosine = ((*a)[0] * (*b)[0] + (*a)[1] * (*b)[1]) /
                            (std::hypot((*a)[0], (*a)[1]) * std::hypot((*b)[0], (*b)[1]));
      EXPECT_GT(cosine, std::cos(0.03)) << "r = " << r << " m, z = " << z << " m";
      ++points;
      const std::array<double, 3> p{r * 0.6, r * 0.8, z};
      const auto d = *strain_rate_directions(p, (*a)[0], (*a)[1]);
      for (int k = 0; k < 3; ++k) {
        const auto dir = static_cast<EigenDirection>(k);
        contacts.push_back(
            make_contact(p, tilt(d[dir], d[static_cast<EigenDirection>((k + 1) % 3)], 0.95), 1e-3));
        expected.push_back(dir);
      }
    }
  }
  EXPECT_GT(points, 20u);
  const auto split = split_by_direction(contacts, measured, 1e-3);
  EXPECT_EQ(split.n_without_gradient, 0u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(split.directions[k].contacts.size(), points);
    for (const auto i : split.directions[k].contacts)
      EXPECT_EQ(expected[i], split.directions[k].direction);
  }
  EXPECT_THROW(measured_omega_gradient(Profile{{0.02, 0.01, 0.1, 0.01}, {0.03, 0.01, 0.2, 0.01}}),
               std::invalid_argument);
}

TEST(ContactRegion, InsideAndOutsideTheBand)
{
  const auto band = paper_band();
  ContactRegion region{0.01, 0.02, 0.0147, 0.11, BandSide::inside, band};
  const double z = 0.015, Rc = *band.centre_m(z), W = *band.width_m(z);
  EXPECT_TRUE(region.contains(Rc + 0.9 * W, z));
  EXPECT_FALSE(region.contains(Rc + 1.1 * W, z));
  EXPECT_FALSE(region.contains(Rc, 0.025)); // another layer
  region.side = BandSide::outside;
  EXPECT_FALSE(region.contains(Rc + 0.9 * W, z));
  EXPECT_TRUE(region.contains(Rc - 1.1 * W, z));
  // inside + outside = the whole layer
  ContactRegion all{0.01, 0.02, 0.0147, 0.11};
  region.side = BandSide::inside;
  const double in = region.volume_m3();
  region.side = BandSide::outside;
  EXPECT_NEAR(in + region.volume_m3(), all.volume_m3(), 1e-12);
  EXPECT_NEAR(all.volume_m3(), kPi * (0.11 * 0.11 - 0.0147 * 0.0147) * 0.01, 1e-15);
  // a quarter cell holds a quarter of each layer, in the band and outside it
  ContactRegion quarter = all;
  quarter.sectors = 4;
  EXPECT_NEAR(quarter.volume_m3(), 0.25 * all.volume_m3(), 1e-16);
  region.sectors = 4;
  EXPECT_NEAR(region.volume_m3(), 0.25 * (all.volume_m3() - in), 1e-16);
  quarter.sectors = 0;
  EXPECT_THROW(quarter.validate(), std::invalid_argument);
  EXPECT_THROW((ContactRegion{0.01, 0.02, 0.0147, 0.11, BandSide::inside, {}}.validate()),
               std::invalid_argument);
}

TEST(ForceStatistics, MeansFractionsAndOverlapByHand)
{
  ContactSet set;
  set.frames = 1;
  set.grains = {make_grain(1, {0.05, 0, 0.01}, 1e-3, 4)};
  // delta* = 5.5e-4 m for a = 1 mm: overlaps 1.1e-4 and 2.2e-4 m are 0.2 and 0.4 of it
  set.contacts = {make_contact({0.05, 0, 0.01}, {1, 0, 0}, 4e-3, 1e-3, 1.1e-4),
                  make_contact({0.05, 0, 0.01}, {0, 1, 0}, 2e-3, 1e-3, 2.2e-4),
                  make_contact({0.05, 0, 0.01}, {0, 0, 1}, -1e-3, 1e-3, 1.1e-4),
                  make_contact({0.05, 0, 0.01}, {0, 0, 1}, 0.0, 1e-3, 2.2e-4)};
  const ContactRegion region{0.0, 0.02, 0.0147, 0.11};
  ForceStatisticsOptions options;
  options.law = {100.0, 110.0, 0.0, 0.05};
  const auto st = force_statistics(set, region, options);
  ASSERT_TRUE(st.ok()) << st.reason;
  EXPECT_EQ(st.n_contacts, 4u);
  EXPECT_NEAR(st.mean_force_N, 5e-3 / 4, 1e-15);
  EXPECT_NEAR(st.mean_positive_force_N, 3e-3, 1e-15);
  EXPECT_NEAR(st.mean_negative_force_N, -1e-3, 1e-15);
  EXPECT_DOUBLE_EQ(st.fraction_repulsive, 0.5);
  EXPECT_DOUBLE_EQ(st.fraction_attractive, 0.25);
  EXPECT_NEAR(st.mean_overlap_over_plastic_limit, 0.3, 1e-12);
  EXPECT_NEAR(st.pdf.integral(), 1.0, 1e-12);
  EXPECT_EQ(st.tail.status, FitStatus::too_few_points);
  EXPECT_FALSE(st.tail.reason.empty());
  EXPECT_FALSE(st.directions);
}

TEST(ForceStatistics, NoContactsInTheRegion)
{
  const ContactRegion region{0.0, 0.02, 0.0147, 0.11};
  ForceStatisticsOptions options;
  options.law = {100.0, 110.0, 0.0, 0.05};
  const auto st = force_statistics(ContactSet{{}, 1, {}, {}}, region, options);
  EXPECT_EQ(st.status, MeasureStatus::no_contacts);
  EXPECT_FALSE(st.reason.empty());
  EXPECT_FALSE(st.tail.ok());
  EXPECT_TRUE(st.pdf.bins.empty());
}

} // namespace
} // namespace splitbottom
