// `sbtool convert` end to end on synthetic run folders: the binary as a user runs it, the file it
// writes read back with the library.

#include "dump_file_support.hpp"
#include "sbtool_cli_support.hpp"

#include "splitbottom/io/dump_io.hpp"
#include "splitbottom/io/run_info.hpp"
#include "splitbottom/io/snapshot_h5.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using sbtool_test::run;
using sbtool_test::SbtoolCli;

TEST_F(SbtoolCli, ConvertWritesEveryDumpInStepOrder)
{
  const auto folder = dir_ / "kc5", out = dir_ / "run.h5";
  // written out of order: 100000 sorts before 20000 by name
  splitbottom::test::write_run_folder(folder, {100000, 0, 20000}, 8, 6);
  auto r = run("convert --run '" + folder.string() + "' --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "3 particle frames (up to 8 atoms), 3 contact frames (6-6 pairs)");
  EXPECT_CONTAINS(r.output, "steps 0-100000 (t = 0-10 s), kc = 5 N/m, rot = 0.5 rad/s");
  ASSERT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".part"));

  const splitbottom::SnapshotFile file(out);
  EXPECT_EQ(file.run_info(), splitbottom::read_run_info(folder));
  EXPECT_EQ(file.particle_steps(), (std::vector<std::int64_t>{0, 20000, 100000}));
  EXPECT_EQ(file.contact_steps(), (std::vector<std::int64_t>{0, 20000, 100000}));
  for (const std::int64_t step : {0, 20000, 100000}) {
    const auto name = std::to_string(step) + ".dump";
    EXPECT_EQ(file.particles(step),
              splitbottom::read_particle_dump(folder / ("particles." + name))[0]);
    EXPECT_EQ(file.contacts(step),
              splitbottom::read_contact_dump(folder / ("contacts." + name))[0]);
  }

  // converting again replaces the file
  r = run("convert --run '" + folder.string() + "' --out '" + out.string() + "' --deflate 0");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(SbtoolCli, ConvertWarnsAboutUnpairedSteps)
{
  const auto folder = dir_ / "kc0", out = dir_ / "run.h5";
  splitbottom::test::write_run_folder(folder, {0, 500}, 3, 2);
  fs::remove(folder / "contacts.500.dump");
  const auto r = run("convert --run '" + folder.string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "warning: no contacts dump at step 500");
  EXPECT_EQ(splitbottom::SnapshotFile(out).contact_steps(), (std::vector<std::int64_t>{0}));
}

TEST_F(SbtoolCli, ConvertBadInputExitsTwoAndWritesNothing)
{
  const auto folder = dir_ / "kc0", out = dir_ / "run.h5";
  const std::string args = "convert --run '" + folder.string() + "' --out '" + out.string() + "'";
  auto nothing_written = [&] {
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out.string() + ".part"));
  };
  splitbottom::test::write_run_folder(folder, {0, 500, 1000}, 4, 3);

  // a contact dump cut off while it was being written
  auto text = splitbottom::test::contact_dump_text(1000, 3);
  splitbottom::test::write_text(folder / "contacts.1000.dump", text.substr(0, text.size() - 40));
  auto r = run(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "contacts.1000.dump:12: line cut off");
  EXPECT_CONTAINS(r.output, "truncated");
  nothing_written();

  // a file that is not a dump
  splitbottom::test::write_text(folder / "contacts.1000.dump", "# Chunk-averaged data\n");
  r = run(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "contacts.1000.dump:1: not a LAMMPS text dump");
  nothing_written();

  // a dump whose name and timestep disagree
  splitbottom::test::write_text(folder / "contacts.1000.dump",
                                splitbottom::test::contact_dump_text(900, 3));
  r = run(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "the file name says step 1000, its first frame is of timestep 900");
  nothing_written();

  // particles and contacts swapped
  splitbottom::test::write_text(folder / "contacts.1000.dump",
                                splitbottom::test::particle_dump_text(1000, 3));
  r = run(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "contacts.1000.dump:1: a dump of atoms");
  nothing_written();

  // no run information
  splitbottom::test::write_text(folder / "contacts.1000.dump",
                                splitbottom::test::contact_dump_text(1000, 3));
  fs::remove(folder / "scene.env");
  r = run(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "scene.env: cannot open");
  nothing_written();

  // no dumps
  const auto empty = dir_ / "empty";
  splitbottom::test::write_run_folder(empty, {}, 0, 0);
  r = run("convert --run '" + empty.string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "no particles.<step>.dump or contacts.<step>.dump files");
  nothing_written();

  // usage
  EXPECT_EQ(run("convert --out '" + out.string() + "'").exit_code, 2);
  EXPECT_EQ(run("convert --run '" + (dir_ / "nowhere").string() + "' --out x.h5").exit_code, 2);
  EXPECT_EQ(run("convert --run '" + empty.string() + "'").exit_code, 2);
  EXPECT_EQ(run(args + " --deflate 10").exit_code, 2);
  nothing_written();
}

} // namespace
