#include "splitbottom/io/snapshot_h5.hpp"

#include "splitbottom/io/run_snapshots.hpp"

#include "dump_file_support.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

namespace splitbottom {
namespace {

namespace fs = std::filesystem;

class Snapshots : public splitbottom::test::TempFolderTest {
 protected:
  Snapshots() : TempFolderTest("splitbottom_h5_") {}
};

RunInfo example_run()
{
  RunInfo run;
  run.folder = "/runs/tiny/kc5";
  run.scene = "tiny";
  run.kc_N_per_m = 5.0;
  run.scale = 0.25;
  run.speedup = 4.0;
  run.rotation_rate_rad_per_s = 0.251327412287184;
  run.timestep_s = 1.54421678173572e-05;
  run.steps = 64416;
  run.angle_rad = 0.25;
  run.cell = scaled_cell(0.25);
  run.shear_line = "SHEAR: kc = 5 N/m, rot = 0.251327412287184 rad/s (x4), ...";
  run.scene_env = {{"scene", "tiny"}, {"kc", "5"}, {"scale", "0.25"}, {"empty", ""}};
  return run;
}

// Values that a lossy path would change: signed zeros, subnormals, extremes, many digits.
const double kAwkward[] = {-0.0,
                           std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::max() / 16,
                           std::numeric_limits<double>::min(),
                           0.1,
                           1.0 / 3.0,
                           -2.5e-300};

ParticleFrame example_particles(std::int64_t step, std::size_t n)
{
  ParticleFrame p;
  p.source = "/runs/tiny/kc5/particles." + std::to_string(step) + ".dump";
  p.timestep = step;
  p.box = {"ff ff fm", {-0.03, -0.03, 0.0}, {0.03, 0.03, 0.0444}};
  for (std::size_t k = 0; k < n; ++k) {
    p.id.push_back(static_cast<std::int64_t>(k == 0 ? (std::int64_t{1} << 53) : k + 1));
    p.type.push_back(static_cast<std::int64_t>(1 + k % 3));
    const double a = kAwkward[k % std::size(kAwkward)] + static_cast<double>(step) * 1e-9;
    double factor = 1.0;
    for (auto *v : {&p.radius_m, &p.mass_kg, &p.x_m, &p.y_m, &p.z_m, &p.vx_m_per_s, &p.vy_m_per_s,
                    &p.vz_m_per_s, &p.omegax_rad_per_s, &p.omegay_rad_per_s, &p.omegaz_rad_per_s})
      v->push_back(a * factor++);
  }
  p.extra.push_back({"c_ke", std::vector<double>(n, -0.0)});
  p.extra.push_back({"a_first_column_by_name", std::vector<double>(n, 7.0)}); // order is kept
  return p;
}

ContactFrame example_contacts(std::int64_t step, std::size_t n)
{
  ContactFrame c;
  c.source = "contacts." + std::to_string(step) + ".dump";
  c.timestep = step;
  c.box = {"pp pp ff", {-1, -2, -3}, {1, 2, 3}};
  for (std::size_t k = 0; k < n; ++k) {
    c.id1.push_back(static_cast<std::int64_t>(k + 1));
    c.id2.push_back(static_cast<std::int64_t>(100 - k));
    c.branch.push_back(static_cast<ContactBranch>(k % 5));
    const double a = kAwkward[(k + 3) % std::size(kAwkward)];
    for (auto *v : {&c.distance_m, &c.dx_m, &c.dy_m, &c.dz_m, &c.fnx_N, &c.fny_N, &c.fnz_N,
                    &c.ftx_N, &c.fty_N, &c.ftz_N, &c.max_overlap_m, &c.pulloff_force_N})
      v->push_back(a + static_cast<double>(k));
  }
  return c;
}

TEST_F(Snapshots, RoundTripIsExact)
{
  const auto out = dir_ / "run.h5";
  const auto run = example_run();
  const std::vector<ParticleFrame> particles = {example_particles(0, 9),
                                                example_particles(32208, 11)};
  const std::vector<ContactFrame> contacts = {example_contacts(32208, 13),
                                              example_contacts(0, 0)}; // any order, empty ok
  write_snapshot_file(out, run, particles, contacts);
  EXPECT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir_ / "run.h5.part"));

  const SnapshotFile file(out);
  EXPECT_EQ(file.format_version(), kSnapshotFormatVersion);
  EXPECT_EQ(file.run_info(), run);
  EXPECT_EQ(file.particle_steps(), (std::vector<std::int64_t>{0, 32208}));
  EXPECT_EQ(file.contact_steps(), (std::vector<std::int64_t>{0, 32208}));
  for (const auto &p : particles) {
    const auto back = file.particles(p.timestep);
    EXPECT_EQ(back, p) << "particles at " << p.timestep;
    EXPECT_TRUE(std::signbit(back.extra[0].values[0]));
    EXPECT_EQ(back.extra[1].name, "a_first_column_by_name");
  }
  for (const auto &c : contacts) EXPECT_EQ(file.contacts(c.timestep), c) << c.timestep;
  EXPECT_EQ(file.particles(0).id[0], std::int64_t{1} << 53);
}

TEST_F(Snapshots, RoundTripWithoutCompression)
{
  const auto out = dir_ / "plain.h5";
  SnapshotWriteOptions options;
  options.deflate_level = 0;
  const auto p = example_particles(5, 4);
  write_snapshot_file(out, example_run(), {p}, {}, options);
  EXPECT_EQ(SnapshotFile(out).particles(5), p);
  EXPECT_TRUE(SnapshotFile(out).contact_steps().empty());
}

TEST_F(Snapshots, FailingWriteLeavesNoOutput)
{
  const auto out = dir_ / "run.h5";
  {
    SnapshotWriter writer(out, example_run());
    EXPECT_TRUE(fs::exists(dir_ / "run.h5.part"));
    writer.write(example_particles(0, 3));
    auto broken = example_contacts(0, 4);
    broken.fnz_N.pop_back();
    try {
      writer.write(broken);
      FAIL() << "no exception";
    } catch (const std::invalid_argument &e) {
      EXPECT_CONTAINS(e.what(), "/contacts/0 (from contacts.0.dump): 'fnz' has 3 values, the "
                                "frame has 4 rows");
    }
    EXPECT_THROW(writer.write(example_particles(0, 3)), std::invalid_argument); // twice
    // an exception unwinds past the writer: nothing is committed
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir_ / "run.h5.part"));

  // an existing file stays as it was when a new conversion fails
  write_snapshot_file(out, example_run(), {example_particles(0, 2)}, {});
  const auto before = fs::file_size(out);
  try {
    SnapshotWriter writer(out, example_run());
    writer.write(example_particles(7, 5));
    throw std::runtime_error("the conversion failed");
  } catch (const std::runtime_error &) {
  }
  EXPECT_EQ(fs::file_size(out), before);
  EXPECT_EQ(SnapshotFile(out).particle_steps(), (std::vector<std::int64_t>{0}));
  EXPECT_FALSE(fs::exists(dir_ / "run.h5.part"));
}

TEST_F(Snapshots, WriterErrorsNameTheFile)
{
  try {
    SnapshotWriter writer(dir_ / "no-such-folder" / "run.h5", example_run());
    FAIL() << "no exception";
  } catch (const std::runtime_error &e) {
    EXPECT_CONTAINS(e.what(), "no-such-folder/run.h5.part: cannot create the HDF5 file (HDF5: ");
  }
  SnapshotWriter writer(dir_ / "x.h5", example_run());
  auto p = example_particles(1, 2);
  p.extra.push_back({"v_a/b", {1.0, 2.0}});
  EXPECT_THROW(writer.write(p), std::invalid_argument);
  SnapshotWriteOptions bad;
  bad.deflate_level = 12;
  EXPECT_THROW(SnapshotWriter(dir_ / "y.h5", example_run(), bad), std::invalid_argument);
}

TEST_F(Snapshots, ReaderErrorsNameTheFileAndObject)
{
  auto error = [](const fs::path &path, auto &&read) -> std::string {
    try {
      read(SnapshotFile(path));
    } catch (const std::runtime_error &e) {
      return e.what();
    }
    return "";
  };
  auto nothing = [](const SnapshotFile &) {};
  EXPECT_CONTAINS(error(dir_ / "missing.h5", nothing), "missing.h5: cannot open");
  test::write_text(dir_ / "text.h5", test::particle_dump_text(0, 2));
  EXPECT_CONTAINS(error(dir_ / "text.h5", nothing), "text.h5: not an HDF5 file");

  const auto out = dir_ / "run.h5";
  write_snapshot_file(out, example_run(), {example_particles(0, 2), example_particles(10, 2)},
                      {example_contacts(10, 2)});
  auto e = error(out, [](const SnapshotFile &f) { f.particles(5); });
  EXPECT_CONTAINS(e, "run.h5: no particles at timestep 5 (the file has: 0 10)");
  e = error(out, [](const SnapshotFile &f) { f.contacts(0); });
  EXPECT_CONTAINS(e, "run.h5: no contacts at timestep 0 (the file has: 10)");
}

TEST_F(Snapshots, FolderAndFileReadAlike)
{
  const auto run_dir = dir_ / "kc5";
  test::write_run_folder(run_dir, {0, 32208, 64416}, 6, 5);
  test::write_text(run_dir / "particles.dump", "not a per-step dump"); // ignored by the listing
  const auto dumps = find_snapshot_dumps(run_dir);
  ASSERT_EQ(dumps.particles.size(), 3u);
  EXPECT_EQ(dumps.particles[2].step, 64416);
  EXPECT_EQ(dumps.contacts[1].path, run_dir / "contacts.32208.dump");

  const RunSnapshots folder(run_dir);
  EXPECT_FALSE(folder.is_hdf5());
  {
    SnapshotWriter writer(dir_ / "run.h5", read_run_info(run_dir));
    for (auto step : folder.particle_steps()) writer.write(folder.particles(step));
    for (auto step : folder.contact_steps()) writer.write(folder.contacts(step));
    writer.commit();
  }
  const RunSnapshots file(dir_ / "run.h5");
  EXPECT_TRUE(file.is_hdf5());
  EXPECT_EQ(file.particle_steps(), folder.particle_steps());
  EXPECT_EQ(file.contact_steps(), folder.contact_steps());
  for (auto step : folder.particle_steps()) {
    EXPECT_EQ(file.particles(step), folder.particles(step));
    EXPECT_EQ(file.contacts(step), folder.contacts(step));
  }
  EXPECT_THROW(folder.particles(5), std::runtime_error);
  EXPECT_THROW(RunSnapshots(dir_ / "nothing-here"), std::runtime_error);
}

} // namespace
} // namespace splitbottom
