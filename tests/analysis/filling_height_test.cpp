#include "splitbottom/fields/filling_height.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace splitbottom {
namespace {

// Rows of width dz from z = 0; each bin's density is rho0 times the fraction of it below H.
std::vector<DensityRow> layer(double H, double dz, int n_rows, double rho0)
{
  std::vector<DensityRow> rows;
  for (int j = 0; j < n_rows; ++j) {
    const double lo = j * dz;
    const double filled = std::clamp((H - lo) / dz, 0.0, 1.0);
    rows.push_back({lo + 0.5 * dz, rho0 * filled});
  }
  return rows;
}

TEST(FillingHeight, KnownTopIsFoundWithinABin)
{
  const double dz = 1e-3;
  for (double H : {10.0e-3, 10.25e-3, 10.5e-3, 10.75e-3, 10.9e-3, 17.3e-3}) {
    const auto h = find_filling_height(layer(H, dz, 30, 1500.0));
    ASSERT_TRUE(h.ok()) << h.reason;
    EXPECT_NEAR(h.H_m, H, 0.1 * dz) << "H = " << H; // linear interpolation: within dz/12
    EXPECT_DOUBLE_EQ(h.bulk_density_kg_per_m3, 1500.0);
    EXPECT_GE(h.bulk_rows, 4u);
    EXPECT_TRUE(h.reason.empty());
  }
}

TEST(FillingHeight, SurfaceAtABinEdgeIsExact)
{
  const auto h = find_filling_height(layer(12e-3, 1e-3, 20, 1000.0));
  ASSERT_TRUE(h.ok());
  EXPECT_NEAR(h.H_m, 12e-3, 1e-15);
}

TEST(FillingHeight, BottomLayerAndStrayGrainsDoNotMatter)
{
  auto rows = layer(15.5e-3, 1e-3, 40, 1200.0);
  rows[0].density_kg_per_m3 = 50.0;   // glued grains take the bottom row
  rows[1].density_kg_per_m3 = 500.0;  // and part of the next
  rows[3].density_kg_per_m3 = 1350.0; // layering
  rows[30].density_kg_per_m3 = 30.0;  // a grain bouncing far above the surface
  rows[36].density_kg_per_m3 = 20.0;
  const auto h = find_filling_height(rows);
  ASSERT_TRUE(h.ok()) << h.reason;
  EXPECT_NEAR(h.H_m, 15.5e-3, 1e-4);
  EXPECT_DOUBLE_EQ(h.bulk_density_kg_per_m3, 1200.0);
}

TEST(FillingHeight, FailuresCarryAStatusAndAReason)
{
  auto expect_failure = [](const FillingHeight &h, HeightStatus status) {
    EXPECT_EQ(h.status, status) << h.reason;
    EXPECT_FALSE(h.ok());
    EXPECT_FALSE(h.reason.empty());
    EXPECT_EQ(h.H_m, 0.0);
  };
  expect_failure(find_filling_height({}), HeightStatus::no_material);
  expect_failure(find_filling_height(layer(0.0, 1e-3, 10, 1000.0)), HeightStatus::no_material);
  expect_failure(find_filling_height(layer(2e-3, 1e-3, 10, 1000.0)), HeightStatus::too_few_rows);
  // Full to the top of the binned region: no surface to find.
  expect_failure(find_filling_height(layer(20e-3, 1e-3, 10, 1000.0)), HeightStatus::no_surface);
  EXPECT_EQ(to_string(HeightStatus::no_surface), "no_surface");
}

TEST(FillingHeight, MalformedInputThrows)
{
  std::vector<DensityRow> unsorted = {{2e-3, 1.0}, {1e-3, 1.0}};
  EXPECT_THROW(find_filling_height(unsorted), std::invalid_argument);
  EXPECT_THROW(find_filling_height({{1e-3, -1.0}}), std::invalid_argument);
  FillingHeightOptions bad;
  bad.occupied_fraction = 0.7;
  EXPECT_THROW(find_filling_height(layer(5e-3, 1e-3, 10, 1.0), bad), std::invalid_argument);
}

} // namespace
} // namespace splitbottom
