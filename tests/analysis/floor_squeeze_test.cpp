// Grains pressed into the floor: counted by depth against the threshold, mobile grains only.

#include "splitbottom/contacts/floor_squeeze.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using namespace splitbottom;

void add(ParticleFrame &f, std::int64_t type, double r_m, double radius_m, double z_m,
         double vz_m_per_s = 0.0, double phi = 0.3)
{
  f.id.push_back(static_cast<std::int64_t>(f.id.size()) + 1);
  f.type.push_back(type);
  f.radius_m.push_back(radius_m);
  f.x_m.push_back(r_m * std::cos(phi));
  f.y_m.push_back(r_m * std::sin(phi));
  f.z_m.push_back(z_m);
  f.vx_m_per_s.push_back(0.01);
  f.vy_m_per_s.push_back(0.0);
  f.vz_m_per_s.push_back(vz_m_per_s);
}

TEST(FloorSqueeze, CountsMobileGrainsPastTheThreshold)
{
  const double Rs = 0.0425, a = 1e-3;
  ParticleFrame f;
  f.timestep = 500;
  add(f, 1, Rs + 2e-3, a, 0.5 * a);  // half its radius in the floor: sunk
  add(f, 1, Rs - 1e-3, a, 0.2 * a);  // deeper, inside the split: sunk, the deepest
  add(f, 1, Rs + 5e-3, a, 0.95 * a); // touching, not past a tenth
  add(f, 1, Rs, a, 3 * a);           // in the bulk
  add(f, 2, Rs, a, 0.0);             // glued: not counted, however deep
  const auto s = floor_squeeze(f, Rs);
  EXPECT_EQ(s.timestep, 500);
  EXPECT_EQ(s.mobile, 4u);
  EXPECT_EQ(s.sunk, 2u);
  EXPECT_NEAR(s.deepest_overlap_over_radius, 0.8, 1e-12);
  ASSERT_TRUE(s.r_min_minus_split_m && s.r_max_minus_split_m);
  EXPECT_NEAR(*s.r_min_minus_split_m, -1e-3, 1e-12);
  EXPECT_NEAR(*s.r_max_minus_split_m, 2e-3, 1e-12);
  // a looser threshold counts the touching grain too; none sink past 0.9
  EXPECT_EQ(floor_squeeze(f, Rs, 0.01).sunk, 3u);
  const auto none = floor_squeeze(f, Rs, 0.9);
  EXPECT_EQ(none.sunk, 0u);
  EXPECT_FALSE(none.r_min_minus_split_m);
  EXPECT_THROW(floor_squeeze(f, Rs, 1.0), std::invalid_argument);
  EXPECT_THROW(floor_squeeze(f, 0.0), std::invalid_argument);
}

// The fastest mobile grain and where it is; the free floor at the split from the glued grains of
// the bottom layer, whichever side of the ring they lie on, the cylinders' glued grains ignored.
TEST(FloorSqueeze, FindsTheFastestGrainAndTheFreeFloorAtTheSplit)
{
  const double Rs = 0.085, a = 1e-3;
  ParticleFrame f;
  add(f, 1, Rs + 0.4e-3, a, 1.9e-3, 4.2); // squeezed out at the split
  add(f, 1, Rs - 5e-3, a, 5e-3, -0.5);
  add(f, 2, Rs - 3e-3, a, a, 0.0, 2.0);          // resting, outer edge at Rs - 2 mm
  add(f, 2, Rs - 2.5e-3, 0.8 * a, a);            // outer edge at Rs - 1.7 mm: the outermost
  add(f, 2, Rs - 1e-3, a, 5 * a);                // above the bottom layer: not counted
  add(f, 3, Rs + 2.2e-3, 1.2 * a, a, 0.0, -1.0); // inner edge at Rs + 1.0 mm
  add(f, 3, Rs + 4e-3, a, a);
  add(f, 3, 0.11 - a, a, 0.02); // at the outer cylinder
  const auto s = floor_squeeze(f, Rs);
  EXPECT_EQ(s.mobile, 2u);
  EXPECT_NEAR(s.fastest_m_per_s, std::hypot(0.01, 4.2), 1e-12);
  ASSERT_TRUE(s.fastest_r_minus_split_m && s.fastest_z_m);
  EXPECT_NEAR(*s.fastest_r_minus_split_m, 0.4e-3, 1e-12);
  EXPECT_NEAR(*s.fastest_z_m, 1.9e-3, 1e-15);
  ASSERT_TRUE(s.split_gap_m);
  EXPECT_NEAR(*s.split_gap_m, 2.7e-3, 1e-12);
  // where the two parts overlap, the gap is negative
  add(f, 3, Rs - 1e-3, a, a); // inner edge at Rs - 2.0 mm, 0.3 mm inside the resting part's
  EXPECT_NEAR(*floor_squeeze(f, Rs).split_gap_m, -0.3e-3, 1e-12);
  // no rotating glued grain on the bottom: no gap
  ParticleFrame g;
  add(g, 2, Rs - 3e-3, a, a);
  add(g, 3, 0.11 - a, a, 0.02);
  EXPECT_FALSE(floor_squeeze(g, Rs).split_gap_m);
  EXPECT_EQ(floor_squeeze(g, Rs).fastest_m_per_s, 0.0);
}

} // namespace
