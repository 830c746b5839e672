#include "splitbottom/fields/axisymmetric_fields.hpp"
#include "splitbottom/io/profile_io.hpp"
#include "splitbottom/reports/fields_report.hpp"

#include "chunk_file_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace splitbottom {
namespace {

constexpr double kRot = 0.25;        // rad/s
constexpr double kMass = 3e-6;       // kg
constexpr double kRho = 1500.0;      // kg/m^3
constexpr double kDz = 1e-3;         // m
constexpr std::int64_t kStep = 1000; // timesteps per block

// 8 radial bins from 4 mm to 28 mm, 20 axial bins of 1 mm from the bottom.
test::ChunkGrid grid()
{
  return {test::bin_centres(0.004, 0.003, 8), test::bin_centres(0.0, kDz, 20)};
}

ChunkFile parse(const std::string &text)
{
  std::istringstream in(text);
  return parse_chunk_file(in, "omega_rz.txt");
}

// A bin with `count` grains moving at omega * kRot * r.
test::ChunkBinValues moving(double count, double r, double omega)
{
  return {count, count > 0.0 ? kRho : 0.0, kMass, kMass * omega * kRot * r};
}

FieldOptions options()
{
  FieldOptions o;
  o.rotation_rate_rad_per_s = kRot;
  return o;
}

const FieldBin *find_bin(const AxisymmetricFields &f, double r, double z)
{
  for (const auto &b : f.bins)
    if (std::abs(b.r_m - r) < 1e-12 && std::abs(b.z_m - z) < 1e-12) return &b;
  return nullptr;
}

TEST(AxisymmetricFields, RigidRotationGivesConstantOmega)
{
  const auto g = grid();
  // Counts differ between bins and blocks; the velocity is rigid rotation at 0.7 rot everywhere.
  const auto text = test::chunk_file_text(g, 6, kStep, kStep, [&](int k, std::size_t ir, auto) {
    return moving(1.0 + (k + ir) % 4, g.r_m[ir], 0.7);
  });
  const auto f = average_fields(parse(text), options());
  ASSERT_EQ(f.bins_kept(), 160u);
  EXPECT_EQ(f.bins_total, 160u);
  EXPECT_EQ(f.blocks_used, 6u);
  for (const auto &b : f.bins) {
    EXPECT_NEAR(b.omega, 0.7, 1e-13);
    EXPECT_NEAR(b.v_phi_m_per_s, 0.7 * kRot * b.r_m, 1e-15);
    EXPECT_LT(b.omega_sigma, 1e-13);
    EXPECT_GE(b.omega_sigma, 0.0);
    EXPECT_EQ(b.n_blocks, 6u);
    EXPECT_DOUBLE_EQ(b.density_kg_per_m3, kRho);
  }
  // Ascending in z, then r.
  EXPECT_TRUE(std::is_sorted(f.bins.begin(), f.bins.end(), [](const auto &a, const auto &b) {
    return a.z_m != b.z_m ? a.z_m < b.z_m : a.r_m < b.r_m;
  }));
  // The CSV profile stays readable: sigma is floored.
  for (const auto &s : to_profile(f, 1e-6)) EXPECT_EQ(s.sigma, 1e-6);
}

TEST(AxisymmetricFields, StepProfileIsRecoveredWithBlockScatter)
{
  const auto g = grid();
  const double Rs = 0.016, d = 0.02;
  auto truth = [&](std::size_t ir) { return g.r_m[ir] > Rs ? 1.0 : 0.0; };
  // Blocks alternate truth +- d at equal weights: mean exact, SE = d sqrt(1/(n-1)).
  const int n = 8;
  const auto text = test::chunk_file_text(g, n, kStep, kStep, [&](int k, std::size_t ir, auto) {
    return moving(2.0, g.r_m[ir], truth(ir) + (k % 2 ? d : -d));
  });
  const auto f = average_fields(parse(text), options());
  ASSERT_EQ(f.bins_kept(), 160u);
  for (std::size_t ir = 0; ir < g.r_m.size(); ++ir) {
    const auto *b = find_bin(f, g.r_m[ir], g.z_m[5]);
    ASSERT_NE(b, nullptr);
    EXPECT_NEAR(b->omega, truth(ir), 1e-13) << "r = " << b->r_m;
    EXPECT_NEAR(b->omega_sigma, d * std::sqrt(1.0 / (n - 1)), 1e-13);
  }
}

TEST(AxisymmetricFields, MassWeightingAndWeightedStandardError)
{
  // One bin, three blocks with different counts and grain masses.
  const test::ChunkGrid g{{0.01}, {0.0005}};
  const double N[] = {1.0, 2.0, 4.0}, m[] = {1e-6, 2e-6, 3e-6}, v[] = {0.001, 0.002, 0.004};
  const auto text = test::chunk_file_text(g, 3, kStep, kStep, [&](int k, auto, auto) {
    return test::ChunkBinValues{N[k], kRho, m[k], m[k] * v[k]};
  });
  const auto f = average_fields(parse(text), options());
  ASSERT_EQ(f.bins_kept(), 1u);
  const auto &b = f.bins[0];
  double sw = 0, swv = 0;
  for (int k = 0; k < 3; ++k) sw += N[k] * m[k], swv += N[k] * m[k] * v[k];
  const double vphi = swv / sw;
  EXPECT_NEAR(b.v_phi_m_per_s, vphi, 1e-15);
  EXPECT_NEAR(b.omega, vphi / (0.01 * kRot), 1e-12);
  double s2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double w = N[k] * m[k], dk = (v[k] - vphi) / (0.01 * kRot);
    s2 += w * w * dk * dk;
  }
  EXPECT_NEAR(b.omega_sigma, std::sqrt(1.5 * s2) / sw, 1e-12);
  EXPECT_NEAR(b.mean_count, 7.0 / 3.0, 1e-15);
}

TEST(AxisymmetricFields, RarelyOccupiedBinsAreLeftOut)
{
  const auto g = grid();
  // Bins with iz >= 12 are empty; iz = 10 is occupied in 2 of 6 blocks, iz = 11 in 3.
  const auto text =
      test::chunk_file_text(g, 6, kStep, kStep, [&](int k, std::size_t ir, std::size_t iz) {
        const bool occupied = iz < 10 || (iz == 10 && k < 2) || (iz == 11 && k >= 3);
        return moving(occupied ? 1.0 : 0.0, g.r_m[ir], 0.5);
      });
  const auto f = average_fields(parse(text), options());
  EXPECT_EQ(f.bins_total, 160u);
  EXPECT_EQ(f.bins_kept(), 8u * 11u);
  EXPECT_EQ(f.bins_too_few_blocks, 8u);
  EXPECT_EQ(f.bins_never_occupied, 8u * 8u);
  for (const auto &b : f.bins) {
    EXPECT_TRUE(std::isfinite(b.omega) && std::isfinite(b.omega_sigma));
    EXPECT_GE(b.n_blocks, 3u);
  }
  EXPECT_EQ(find_bin(f, g.r_m[0], g.z_m[10]), nullptr);
  const auto *top = find_bin(f, g.r_m[0], g.z_m[11]);
  ASSERT_NE(top, nullptr);
  EXPECT_EQ(top->n_blocks, 3u);
  EXPECT_DOUBLE_EQ(top->density_kg_per_m3, 0.5 * kRho); // empty blocks count as zero density
}

TEST(AxisymmetricFields, StartUpTransientIsSkipped)
{
  const auto g = grid();
  // Blocks 0 and 1 (steps 1000, 2000) spin at 5 rot; from block 2 on, 0.5.
  const auto text = test::chunk_file_text(g, 6, kStep, kStep, [&](int k, std::size_t ir, auto) {
    return moving(1.0, g.r_m[ir], k < 2 ? 5.0 : 0.5);
  });
  const auto file = parse(text);
  auto o = options();
  EXPECT_GT(average_fields(file, o).bins[0].omega, 1.0);

  o.skip_blocks = 2;
  auto f = average_fields(file, o);
  EXPECT_EQ(f.blocks_skipped, 2u);
  EXPECT_EQ(f.blocks_used, 4u);
  EXPECT_EQ(f.first_timestep, 3000);
  EXPECT_NEAR(f.bins[0].omega, 0.5, 1e-13);

  // By time, dt = 1e-4 s: block 2 averages steps 2000-3000, so it starts at 0.2 s.
  o.skip_blocks = 0;
  o.timestep_s = 1e-4;
  o.skip_time_s = 0.2;
  f = average_fields(file, o);
  EXPECT_EQ(f.blocks_skipped, 2u);
  EXPECT_NEAR(f.bins[0].omega, 0.5, 1e-13);
  o.skip_time_s = 0.15; // block 1 starts at 0.1 s: skipped; block 2 is the first to start later
  EXPECT_EQ(average_fields(file, o).blocks_skipped, 2u);
  o.skip_time_s = 0.2000001;
  EXPECT_EQ(average_fields(file, o).blocks_skipped, 3u);
  o.skip_time_s = 0.05;
  EXPECT_EQ(average_fields(file, o).blocks_skipped, 1u);

  o.skip_time_s = 10.0;
  EXPECT_THROW(average_fields(file, o), std::runtime_error); // nothing left
}

TEST(AxisymmetricFields, AWindowEndsWhereAsked)
{
  const auto g = grid();
  // Blocks 0-2 (steps 1000-3000) spin at 0.5 rot, blocks 3-5 at 2: a window sees only its own.
  const auto text = test::chunk_file_text(g, 6, kStep, kStep, [&](int k, std::size_t ir, auto) {
    return moving(1.0, g.r_m[ir], k < 3 ? 0.5 : 2.0);
  });
  const auto file = parse(text);
  auto o = options();
  o.timestep_s = 1e-4;
  o.until_time_s = 0.3; // block 2 ends at step 3000 = 0.3 s
  auto f = average_fields(file, o);
  EXPECT_EQ(f.blocks_used, 3u);
  EXPECT_EQ(f.last_timestep, 3000);
  EXPECT_NEAR(f.bins[0].omega, 0.5, 1e-13);
  o.skip_time_s = 0.3; // the second window: blocks 3-5
  o.until_time_s = 0.6;
  f = average_fields(file, o);
  EXPECT_EQ(f.blocks_used, 3u);
  EXPECT_EQ(f.first_timestep, 4000);
  EXPECT_NEAR(f.bins[0].omega, 2.0, 1e-13);
  o.until_time_s = 0.3; // ends where it starts
  EXPECT_THROW(average_fields(file, o), std::invalid_argument);
  o.skip_time_s = 0.0;
  o.timestep_s = 0.0; // an end by time needs the time step
  EXPECT_THROW(average_fields(file, o), std::invalid_argument);
}

TEST(AxisymmetricFields, FillingHeightFromTheDensityProfile)
{
  const auto g = grid();
  const double H = 0.0123; // inside row 12 (12-13 mm)
  const auto text =
      test::chunk_file_text(g, 4, kStep, kStep, [&](int k, std::size_t ir, std::size_t iz) {
        const double lo = iz * kDz;
        const double filled = std::clamp((H - lo) / kDz, 0.0, 1.0);
        test::ChunkBinValues v = moving(filled > 0 ? 2.0 : 0.0, g.r_m[ir], 0.3);
        v.density = kRho * filled * (1.0 + 0.01 * (static_cast<int>((k + ir) % 3) - 1)); // noise
        if (iz == 0) v.density = 0.2 * kRho; // glued bottom layer
        return v;
      });
  const auto f = average_fields(parse(text), options());
  ASSERT_EQ(f.density_profile.size(), 20u);
  EXPECT_NEAR(f.density_profile[5].z_m, 0.0055, 1e-15);
  ASSERT_TRUE(f.filling_height.ok()) << f.filling_height.reason;
  EXPECT_NEAR(f.filling_height.H_m, H, kDz);
  EXPECT_NEAR(f.filling_height.H_m, H, 0.1 * kDz);
  EXPECT_NEAR(f.filling_height.bulk_density_kg_per_m3, kRho, 0.01 * kRho);
}

TEST(AxisymmetricFields, LayerDensityIsVolumeWeighted)
{
  // Two radial bins; the outer (r = 3) one holds three times the volume of the inner (r = 1).
  const test::ChunkGrid g{{1.0, 3.0}, test::bin_centres(0.0, 1.0, 6)};
  const auto text =
      test::chunk_file_text(g, 3, kStep, kStep, [&](int, std::size_t ir, std::size_t iz) {
        test::ChunkBinValues v{iz < 3 ? 1.0 : 0.0, 0.0, kMass, 0.0};
        if (iz < 3) v.density = ir == 0 ? 400.0 : 800.0;
        return v;
      });
  const auto f = average_fields(parse(text), options());
  EXPECT_DOUBLE_EQ(f.density_profile[1].density_kg_per_m3, (400.0 + 3 * 800.0) / 4.0);
  EXPECT_EQ(f.density_profile[4].density_kg_per_m3, 0.0);
}

TEST(AxisymmetricFields, BadOptionsAndDataThrow)
{
  const auto g = grid();
  const auto good = test::chunk_file_text(
      g, 3, kStep, kStep, [&](int, std::size_t ir, auto) { return moving(1.0, g.r_m[ir], 0.5); });
  const auto file = parse(good);
  auto o = options();
  o.rotation_rate_rad_per_s = 0.0;
  EXPECT_THROW(average_fields(file, o), std::invalid_argument);
  o = options();
  o.skip_time_s = 1.0; // no time step
  EXPECT_THROW(average_fields(file, o), std::invalid_argument);

  auto message = [&](const ChunkFile &cf, const FieldOptions &opts) -> std::string {
    try {
      average_fields(cf, opts);
    } catch (const std::runtime_error &e) {
      return e.what();
    }
    return "";
  };
  o = options();
  o.columns.momentum = "v_mv";
  EXPECT_NE(message(file, o).find("no column 'v_mv'"), std::string::npos);
  EXPECT_NE(message(parse(test::chunk_header()), options()).find("no blocks"), std::string::npos);

  // The grid changes between blocks.
  auto moved = file;
  moved.blocks[2].values[1] += 1e-3; // chunk 1's r
  const auto msg = message(moved, options());
  EXPECT_NE(msg.find("omega_rz.txt:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("chunk 1 is at"), std::string::npos) << msg;

  // A radius of zero: probably the columns are swapped.
  const test::ChunkGrid axis{{0.0, 0.01}, {0.0005}};
  const auto on_axis = test::chunk_file_text(axis, 3, kStep, kStep, [](int, auto, auto) {
    return test::ChunkBinValues{1.0, kRho, kMass, 0.0};
  });
  EXPECT_NE(message(parse(on_axis), options()).find("needs r > 0"), std::string::npos);
}

TEST(FieldsReport, CsvIsAProfileAndJsonCarriesH)
{
  const auto g = grid();
  const auto text =
      test::chunk_file_text(g, 4, kStep, kStep, [&](int k, std::size_t ir, std::size_t iz) {
        return moving(iz < 12 ? 2.0 : 0.0, g.r_m[ir], 0.5 + 0.01 * (k % 2));
      });
  auto o = options();
  o.timestep_s = 1e-5;
  const auto f = average_fields(parse(text), o);

  std::stringstream csv;
  write_fields_csv(csv, f);
  const auto profile = parse_profile_csv(csv, "fields.csv");
  ASSERT_EQ(profile.size(), f.bins_kept());
  EXPECT_EQ(profile[0].omega, f.bins[0].omega);
  EXPECT_EQ(profile[0].sigma, f.bins[0].omega_sigma);

  const auto json = axisymmetric_fields_json(f);
  const auto j = nlohmann::json::parse(json);
  EXPECT_EQ(j["blocks"]["used"], 4);
  EXPECT_DOUBLE_EQ(j["blocks"]["last_time_s"].get<double>(), 4000 * 1e-5);
  EXPECT_EQ(j["bins"]["kept"], 96);
  EXPECT_EQ(j["density_profile"].size(), 20u);
  std::istringstream in(json);
  const auto h = parse_filling_height_json(in, "fields.json");
  ASSERT_TRUE(h.ok());
  EXPECT_DOUBLE_EQ(h.H_m, f.filling_height.H_m);
  EXPECT_NEAR(h.H_m, 0.012, 1e-12);
  EXPECT_NE(axisymmetric_fields_summary(f).find("H = 0.012 m"), std::string::npos)
      << axisymmetric_fields_summary(f);

  std::istringstream failed(R"({"filling_height": {"status": "no_surface", "reason": "full"}})");
  const auto hf = parse_filling_height_json(failed, "x.json");
  EXPECT_EQ(hf.status, HeightStatus::no_surface);
  EXPECT_EQ(hf.reason, "full");
  std::istringstream junk("{\"bins\": 3}");
  EXPECT_THROW(parse_filling_height_json(junk, "x.json"), std::runtime_error);
  std::istringstream not_json("H = 3");
  EXPECT_THROW(parse_filling_height_json(not_json, "x.json"), std::runtime_error);
}

} // namespace
} // namespace splitbottom
