// Bond numbers against values worked out by hand from the paper's definitions.

#include "contact_test_support.hpp"

#include "splitbottom/contacts/bond_number.hpp"
#include "splitbottom/core/contact_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace splitbottom {
namespace {

using test::make_contact;
using test::make_grain;

const double kPi = std::acos(-1.0);

TEST(ContactLaw, PulloffForceAtAndBelowThePlasticLimit)
{
  LudingParameters law{100.0, 110.0, 0.0, 0.05};
  law.kc_N_per_m = 50.0;
  const double a12 = reduced_radius_m(1e-3, 1e-3);
  EXPECT_DOUBLE_EQ(a12, 1e-3);
  // delta* = 110/10 * 0.05 * 1e-3 = 5.5e-4 m
  EXPECT_NEAR(plastic_limit_overlap_m(law, a12), 5.5e-4, 1e-18);
  // at dm = delta*: k2 = kp, f_m = -50 * 10 / 160 * 5.5e-4
  EXPECT_NEAR(pulloff_force_N(law, 5.5e-4, a12), -50.0 * 10.0 / 160.0 * 5.5e-4, 1e-15);
  // beyond it nothing changes
  EXPECT_NEAR(pulloff_force_N(law, 1e-3, a12), -50.0 * 10.0 / 160.0 * 5.5e-4, 1e-15);
  // dm = delta*/2: k2 = 105, f_m = -50 * 5 / 155 * 2.75e-4
  EXPECT_NEAR(pulloff_force_N(law, 2.75e-4, a12), -50.0 * 5.0 / 155.0 * 2.75e-4, 1e-15);
  law.kc_N_per_m = 0.0;
  EXPECT_EQ(pulloff_force_N(law, 5.5e-4, a12), 0.0);
  law.kp_N_per_m = 90.0;
  EXPECT_THROW(validate(law), std::invalid_argument);
}

ContactSet bottom_set()
{
  ContactSet set;
  set.frames = 1;
  // mean radius of the type-1 grains: (0.8 + 1.2 + 1.0) / 3 mm = 1 mm; the glued grain (type 2)
  // does not count
  set.grains = {make_grain(1, {0.05, 0, 0.001}, 0.8e-3), make_grain(2, {0.05, 0, 0.002}, 1.2e-3),
                make_grain(3, {0.05, 0, 0.003}, 1.0e-3), make_grain(4, {0.05, 0, 0.0}, 5e-3, 0, 2)};
  // the layer is z < 2 diameters = 4 mm
  for (const auto &[z, f] : {std::pair{0.001, 1e-3},
                             {0.002, 3e-3},
                             {0.003, -0.5e-3},
                             {0.0039, 2.5e-3},
                             {0.0041, 50e-3},
                             {0.01, 80e-3}})
    set.contacts.push_back(make_contact({0.05, 0.0, z}, {0, 0, 1}, f));
  return set;
}

TEST(GlobalBondNumber, HandComputedFromTheBottomLayer)
{
  GlobalBondOptions options;
  options.law = {100.0, 110.0, 50.0, 0.05};
  const auto bo = global_bond_number(bottom_set(), options);
  ASSERT_TRUE(bo.ok()) << bo.reason;
  EXPECT_NEAR(bo.mean_radius_m, 1e-3, 1e-15);
  EXPECT_EQ(bo.n_grains, 3u);
  EXPECT_NEAR(bo.layer_top_m, 4e-3, 1e-15);
  EXPECT_EQ(bo.n_contacts, 4u);
  // <f> = (1 + 3 - 0.5 + 2.5) / 4 mN = 1.5 mN
  EXPECT_NEAR(bo.mean_force_N, 1.5e-3, 1e-15);
  // f_m = -kc (kp - k1)/(kp + kc) delta*, delta* = 11 * 0.05 * 1 mm
  const double fm = -50.0 * 10.0 / 160.0 * (110.0 / 10.0 * 0.05 * 1e-3);
  EXPECT_NEAR(bo.pulloff_force_N, fm, 1e-15);
  EXPECT_NEAR(bo.bond_number, 1.71875e-3 / 1.5e-3, 1e-12);
  EXPECT_NEAR(-fm / 1.5e-3, 1.71875e-3 / 1.5e-3, 1e-12);
}

TEST(GlobalBondNumber, ZeroWithoutCohesion)
{
  GlobalBondOptions options;
  options.law = {100.0, 110.0, 0.0, 0.05};
  const auto bo = global_bond_number(bottom_set(), options);
  ASSERT_TRUE(bo.ok()) << bo.reason;
  EXPECT_EQ(bo.bond_number, 0.0);
}

TEST(GlobalBondNumber, FailuresCarryAReason)
{
  auto set = bottom_set();
  set.contacts.erase(set.contacts.begin(), set.contacts.begin() + 4); // only high contacts left
  GlobalBondOptions options;
  options.law = {100.0, 110.0, 50.0, 0.05};
  auto bo = global_bond_number(set, options);
  EXPECT_EQ(bo.status, MeasureStatus::no_contacts);
  EXPECT_NE(bo.reason.find("no contact within 2 diameters"), std::string::npos) << bo.reason;
  EXPECT_EQ(bo.bond_number, 0.0);

  bo = global_bond_number(ContactSet{}, options);
  EXPECT_EQ(bo.status, MeasureStatus::no_contacts);
  EXPECT_FALSE(bo.reason.empty());

  set = bottom_set();
  for (auto &c : set.contacts) c.normal_force_N = -c.normal_force_N;
  bo = global_bond_number(set, options);
  EXPECT_EQ(bo.status, MeasureStatus::non_positive_mean_force);
  EXPECT_FALSE(bo.reason.empty());
}

TEST(GlobalBondNumber, SnapshotsPooledWithTheirSpread)
{
  GlobalBondOptions options;
  options.law = {100.0, 110.0, 50.0, 0.05};
  // the second snapshot's forces are twice the first's: <f> 1.5 and 3 mN
  auto twice = bottom_set();
  for (auto &c : twice.contacts) c.normal_force_N *= 2.0;
  const auto one = global_bond_number(bottom_set(), options);
  const auto bo = global_bond_number(std::vector<ContactSet>{bottom_set(), twice}, options);
  ASSERT_TRUE(bo.ok()) << bo.reason;
  EXPECT_EQ(bo.frames, 2u);
  EXPECT_EQ(bo.n_contacts, 8u);
  EXPECT_NEAR(bo.mean_force_N, 2.25e-3, 1e-15);
  EXPECT_NEAR(bo.bond_number, one.bond_number / 1.5, 1e-12);
  // per snapshot Bo and Bo/2: s / sqrt(2) = |Bo - Bo/2| / 2
  EXPECT_NEAR(bo.bond_number_error, one.bond_number / 4.0, 1e-12);
  EXPECT_EQ(one.bond_number_error, 0.0);

  // a snapshot without a bottom layer fails the whole, naming it
  auto high = bottom_set();
  high.contacts.erase(high.contacts.begin(), high.contacts.begin() + 4);
  const auto bad = global_bond_number(std::vector<ContactSet>{bottom_set(), high}, options);
  EXPECT_EQ(bad.status, MeasureStatus::no_contacts);
  EXPECT_NE(bad.reason.find("snapshot 1"), std::string::npos) << bad.reason;
}

// A region of the annulus 0.01 <= r <= 0.02 m, 0 <= z < 0.01 m, with two contacts of known
// force, branch length and pull-off force.
struct LocalCase {
  ContactSet set;
  ContactRegion region;
};

LocalCase local_case()
{
  LocalCase c;
  c.region.z_min_m = 0.0;
  c.region.z_max_m = 0.01;
  c.region.r_min_m = 0.01;
  c.region.r_max_m = 0.02;
  c.set.frames = 1;
  c.set.grains = {make_grain(1, {0.015, 0, 0.005}, 1e-3, 2),
                  make_grain(2, {0.016, 0, 0.005}, 1e-3, 2)};
  // branch length 2 mm (touching, no overlap), forces 2 mN and 1 mN, pull-off forces
  c.set.contacts = {make_contact({0.015, 0, 0.004}, {1, 0, 0}, 2e-3, 1e-3, 0.0, -4e-4),
                    make_contact({0.016, 0, 0.006}, {0, 0, 1}, 1e-3, 1e-3, 0.0, -2e-4),
                    make_contact({0.03, 0, 0.006}, {0, 0, 1}, 9e-3, 1e-3, 0.0, -9e-4)}; // outside
  return c;
}

TEST(LocalBondNumber, SimulationBasedAndAnalyticalByHand)
{
  const auto c = local_case();
  LocalBondOptions options;
  options.law = {100.0, 110.0, 50.0, 0.05};
  options.p_max_Pa = 0.5;
  const auto bo = local_bond_number(c.set, c.region, options);
  ASSERT_TRUE(bo.ok()) << bo.reason;
  EXPECT_EQ(bo.stress.n_contacts, 2u);
  // <f> = 1.5 mN; mean pull-off (-0.4 - 0.2)/2 mN = -0.3 mN
  EXPECT_NEAR(bo.stress.mean_force_N, 1.5e-3, 1e-15);
  EXPECT_NEAR(bo.mean_pulloff_force_N, -3e-4, 1e-15);
  EXPECT_NEAR(bo.strongest_pulloff_force_N, -4e-4, 1e-15);
  EXPECT_NEAR(bo.simulation_bond_number, 0.2, 1e-12);
  // p = sum f l / (3 V) = (2e-3 + 1e-3) * 2e-3 / (3 pi (0.02^2 - 0.01^2) 0.01) Pa
  const double V = kPi * (0.02 * 0.02 - 0.01 * 0.01) * 0.01;
  const double p = 6e-6 / (3.0 * V);
  EXPECT_NEAR(bo.stress.pressure_Pa, p, 1e-12 * p);
  // Appendix A with delta* = 11 * 0.05 * 1 mm in place of p_max / k1, x = p / 0.5 Pa
  const double x = p / 0.5, delta_star = 5.5e-4;
  const double fm = -50.0 * (110.0 - 100.0) * delta_star * x * x / (50.0 + 100.0 + 10.0 * x);
  EXPECT_NEAR(bo.p_over_p_max, x, 1e-12);
  EXPECT_NEAR(bo.analytical_pulloff_force_N, fm, 1e-12 * std::abs(fm));
  EXPECT_NEAR(bo.analytical_bond_number, -fm / 1.5e-3, 1e-12);
}

TEST(LocalBondNumber, DefaultMaximumPressureFromShaebaniArea)
{
  const auto c = local_case();
  LocalBondOptions options;
  options.law = {100.0, 110.0, 50.0, 0.05};
  const auto bo = local_bond_number(c.set, c.region, options);
  ASSERT_TRUE(bo.ok()) << bo.reason;
  // A = 4 pi <a^2> / (phi C g2): phi = 2 * 4/3 pi (1 mm)^3 / V, C = 2, g2 = (2 mm / 2) / 1 mm = 1
  const double V = kPi * (0.02 * 0.02 - 0.01 * 0.01) * 0.01;
  const double phi = 2.0 * 4.0 / 3.0 * kPi * 1e-9 / V;
  const double A = 4.0 * kPi * 1e-6 / (phi * 2.0 * 1.0);
  EXPECT_NEAR(bo.representative_area_m2, A, 1e-12 * A);
  EXPECT_NEAR(bo.p_max_Pa, 100.0 * 5.5e-4 / A, 1e-9 * bo.p_max_Pa);
  // x = p A / (k1 delta*) = Shaebani's <f> / (k1 delta*)
  EXPECT_NEAR(bo.p_over_p_max, bo.stress.shaebani_mean_force_N / (100.0 * 5.5e-4), 1e-12);
}

TEST(LocalBondNumber, EmptyRegionIsNoContacts)
{
  auto c = local_case();
  c.region.z_min_m = 0.5;
  c.region.z_max_m = 0.6;
  LocalBondOptions options;
  options.law = {100.0, 110.0, 50.0, 0.05};
  const auto bo = local_bond_number(c.set, c.region, options);
  EXPECT_EQ(bo.status, MeasureStatus::no_contacts);
  EXPECT_FALSE(bo.reason.empty());
  EXPECT_EQ(bo.simulation_bond_number, 0.0);
}

} // namespace
} // namespace splitbottom
