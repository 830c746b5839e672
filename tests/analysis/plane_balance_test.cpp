#include "splitbottom/contacts/plane_balance.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace {

using splitbottom::ContactSample;
using splitbottom::ContactSet;
using splitbottom::ParticleFrame;

void add_grain(ParticleFrame &f, std::int64_t id, std::int64_t type, double z_m, double mass_kg)
{
  f.id.push_back(id);
  f.type.push_back(type);
  f.radius_m.push_back(5e-4);
  f.mass_kg.push_back(mass_kg);
  f.x_m.push_back(0.05);
  f.y_m.push_back(0.0);
  f.z_m.push_back(z_m);
}

ContactSample contact(std::int64_t id1, std::int64_t id2, double fz_on_id1)
{
  ContactSample c;
  c.id1 = id1;
  c.id2 = id2;
  c.force_N = {0.3 * fz_on_id1, -0.1, fz_on_id1}; // sideways parts do not enter
  return c;
}

constexpr double g = 9.81;
constexpr double plane = 2.2e-3;

// Grain 3 (mobile, above the plane) rests on grain 2 (mobile, below) and on wall grain 4; grain 2
// also pushes the wall grain 5 above the plane upwards, which holds nothing of grain 3's weight.
struct Column {
  ParticleFrame f;
  ContactSet set;
  double m3 = 2e-6, f23 = 0.7 * 2e-6 * g, fw = 0.3 * 2e-6 * g, fx = 5e-6;

  Column()
  {
    f.source = "column";
    add_grain(f, 1, 2, 0.5e-3, 1e-6); // glued bottom grain
    add_grain(f, 2, 1, 1.5e-3, 1e-6);
    add_grain(f, 3, 1, 2.5e-3, m3);
    add_grain(f, 4, 3, 2.0e-3, 1e-6); // glued wall grains
    add_grain(f, 5, 3, 2.8e-3, 1e-6);
    set.contacts = {contact(3, 2, f23),  // id1 > id2: the force still acts on id1
                    contact(4, 3, -fw),  // on the wall grain: grain 3 feels +fw
                    contact(2, 5, -fx),  // wall grain 5 is pushed up by fx
                    contact(1, 4, 1.0)}; // two glued grains: left out
  }
};

TEST(PlaneBalance, SplitsTheWeightBetweenContactsAndWalls)
{
  const Column c;
  const auto b = splitbottom::plane_balance(c.f, c.set, plane, g);
  EXPECT_EQ(b.grains_above, 1u);
  EXPECT_DOUBLE_EQ(b.weight_N, c.m3 * g);
  EXPECT_DOUBLE_EQ(b.across_N, c.f23);
  EXPECT_DOUBLE_EQ(b.walls_N, c.fw);
  // both wall contacts cross the plane: 4 (below) holds grain 3 up, 5 (above) is pushed up
  EXPECT_DOUBLE_EQ(b.walls_across_N, c.fw + c.fx);
  EXPECT_NEAR(b.residual_N(), 0.0, 1e-18);
  EXPECT_NEAR(b.ratio(), 1.0, 1e-12);
}

TEST(PlaneBalance, ResidualIsTheNetForceOfTheGrainsAbove)
{
  Column c;
  c.set.contacts[0].force_N[2] = 2.0 * c.f23; // grain 3 pushed up harder: it accelerates
  const auto b = splitbottom::plane_balance(c.f, c.set, plane, g);
  EXPECT_DOUBLE_EQ(b.residual_N(), c.f23);
  // a plane below grain 2 counts both mobile grains and the bottom's contact, not the walls'
  const auto low = splitbottom::plane_balance(c.f, c.set, 1.0e-3, g);
  EXPECT_EQ(low.grains_above, 2u);
  EXPECT_DOUBLE_EQ(low.across_N, 0.0);
  EXPECT_DOUBLE_EQ(low.walls_across_N, 0.0); // 1-4 is a glued pair
  EXPECT_DOUBLE_EQ(low.walls_N, c.fw - c.fx);
}

TEST(PlaneBalance, MeanOfSnapshots)
{
  const Column c;
  auto a = splitbottom::plane_balance(c.f, c.set, plane, g), b = a;
  b.across_N *= 3.0;
  const auto m = splitbottom::mean_balance({a, b});
  EXPECT_DOUBLE_EQ(m.across_N, 2.0 * a.across_N);
  EXPECT_DOUBLE_EQ(m.weight_N, a.weight_N);
  b.z_m += 1e-3;
  EXPECT_THROW(splitbottom::mean_balance({a, b}), std::invalid_argument);
  EXPECT_THROW(splitbottom::mean_balance({}), std::invalid_argument);
}

TEST(PlaneBalance, OverSnapshotsIsTheMeanOfEach)
{
  Column c, d;
  d.set.contacts[0].force_N[2] *= 2.0; // more force across the plane in the second snapshot
  const auto a = splitbottom::plane_balance(c.f, c.set, plane, g);
  const auto b = splitbottom::plane_balance(d.f, d.set, plane, g);
  const std::vector<ParticleFrame> frames{c.f, d.f};
  const auto m =
      splitbottom::plane_balance(frames, std::vector<ContactSet>{c.set, d.set}, plane, g);
  EXPECT_DOUBLE_EQ(m.across_N, 0.5 * (a.across_N + b.across_N));
  EXPECT_DOUBLE_EQ(m.walls_N, a.walls_N);
  EXPECT_THROW(splitbottom::plane_balance(frames, std::vector<ContactSet>{c.set}, plane, g),
               std::invalid_argument);
  EXPECT_THROW(
      splitbottom::plane_balance(std::vector<ParticleFrame>{}, std::vector<ContactSet>{}, plane, g),
      std::invalid_argument);
}

TEST(PlaneBalance, BadInputNamesTheValue)
{
  Column c;
  try {
    splitbottom::plane_balance(c.f, c.set, plane, 0.0);
    FAIL() << "g = 0 accepted";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("g = 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(splitbottom::plane_balance(c.f, c.set, 1.0, g), std::invalid_argument);
  c.set.contacts.push_back(contact(3, 99, 1.0));
  try {
    splitbottom::plane_balance(c.f, c.set, plane, g);
    FAIL() << "unknown grain accepted";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("grain 99"), std::string::npos) << e.what();
  }
}

} // namespace
