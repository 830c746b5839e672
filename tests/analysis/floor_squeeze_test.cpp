// Grains pressed into the floor: counted by depth against the threshold, mobile grains only.

#include "splitbottom/floor_squeeze.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using namespace splitbottom;

void add(ParticleFrame &f, std::int64_t type, double r_m, double radius_m, double z_m)
{
  f.id.push_back(static_cast<std::int64_t>(f.id.size()) + 1);
  f.type.push_back(type);
  f.radius_m.push_back(radius_m);
  f.x_m.push_back(r_m * std::cos(0.3));
  f.y_m.push_back(r_m * std::sin(0.3));
  f.z_m.push_back(z_m);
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

} // namespace
