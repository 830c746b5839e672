#include "splitbottom/io/run_info.hpp"

#include "dump_file_support.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

namespace splitbottom {
namespace {

namespace fs = std::filesystem;

// The line the tiny scene printed.
const char *kRealShearLine =
    "SHEAR: kc = 0 N/m, rot = 0.251327412287184 rad/s (x4), dt = 1.54421678173572e-05 s "
    "(t_c/24.999999999999996447), 64416 steps for 0.25 rad, I ~ 0.024554271626889400543";

// A fresh folder per test under the build tree's temporary directory.
class RunFolder : public splitbottom::test::TempFolderTest {
 protected:
  RunFolder() : TempFolderTest("splitbottom_run_info_") {}
  void write(const std::string &name, const std::string &text) const
  {
    test::write_text(dir_ / name, text);
  }
};

template <class F> std::string error_of(F f)
{
  try {
    f();
  } catch (const std::runtime_error &e) {
    return e.what();
  }
  return "";
}

TEST(ShearLine, ParsesTheDecksLine)
{
  const auto s = parse_shear_line(kRealShearLine, "screen.txt:29");
  EXPECT_EQ(s.source, "screen.txt:29");
  EXPECT_EQ(s.text, kRealShearLine);
  EXPECT_EQ(s.kc_N_per_m, 0.0);
  EXPECT_EQ(s.rotation_rate_rad_per_s, 0.251327412287184);
  EXPECT_EQ(s.speedup, std::optional<double>(4.0));
  EXPECT_EQ(s.timestep_s, 1.54421678173572e-05);
  ASSERT_TRUE(s.tc_over_dt);
  EXPECT_DOUBLE_EQ(*s.tc_over_dt, 25.0);
  EXPECT_EQ(s.steps, 64416);
  EXPECT_EQ(s.angle_rad, 0.25);
}

TEST(ShearLine, NamesWhatIsMissingOrWrong)
{
  auto parse = [](const std::string &line) {
    return error_of([&] { parse_shear_line(line, "log.lammps:268"); });
  };
  EXPECT_CONTAINS(parse("GRAINS: mobile 1439"), "log.lammps:268: SHEAR line");
  EXPECT_CONTAINS(parse("GRAINS: mobile 1439"), "does not start with 'SHEAR:'");
  std::string line = kRealShearLine;
  EXPECT_CONTAINS(parse(std::regex_replace(line, std::regex("dt = [^ ]+ s"), "dt = ? s")),
                  "no 'dt = <s> s'");
  EXPECT_CONTAINS(parse(std::regex_replace(line, std::regex("rot = [^ ]+"), "rot =")),
                  "no 'rot = <rad/s> rad/s'");
  EXPECT_CONTAINS(parse(std::regex_replace(line, std::regex("kc = 0"), "kc = -5")),
                  "kc = -5 N/m is negative");
  EXPECT_CONTAINS(parse(std::regex_replace(line, std::regex("64416 steps"), "6441 steps")),
                  "6441 steps of");
  // no speed-up printed: fine
  const auto s =
      parse_shear_line(std::regex_replace(line, std::regex(" \\(x4\\)"), ""), "screen.txt:1");
  EXPECT_FALSE(s.speedup);
  EXPECT_CONTAINS(parse(std::regex_replace(line, std::regex("t_c/[0-9.]+"), "t_c/-2")),
                  "malformed '(t_c/-2)'");
}

TEST(SceneEnv, ParsesAndRejects)
{
  std::istringstream in("# made by run-scene\nscene=tiny\n\nkc=0\nvar=a=b\n");
  const auto env = parse_scene_env(in, "scene.env");
  ASSERT_EQ(env.entries.size(), 3u);
  EXPECT_EQ(env.find("scene"), std::optional<std::string>("tiny"));
  EXPECT_EQ(env.find("var"), std::optional<std::string>("a=b"));
  EXPECT_FALSE(env.find("scale"));

  auto parse = [](const std::string &text) {
    return error_of([&] {
      std::istringstream s(text);
      parse_scene_env(s, "scene.env");
    });
  };
  EXPECT_CONTAINS(parse("scene=tiny\nscale 0.25\n"), "scene.env:2: expected key=value");
  EXPECT_CONTAINS(parse("kc=0\nkc=5\n"), "scene.env:2: 'kc' is given twice");
  EXPECT_CONTAINS(parse("=5\n"), "scene.env:1: malformed key");
}

TEST_F(RunFolder, ReadsASyntheticRunFolder)
{
  test::write_run_folder(dir_, {}, 0, 0);
  const auto run = read_run_info(dir_);
  EXPECT_EQ(run.folder, dir_.string());
  EXPECT_EQ(run.scene, "tiny");
  EXPECT_EQ(run.kc_N_per_m, 5.0);
  EXPECT_EQ(run.scale, 0.25);
  EXPECT_EQ(run.speedup, 4.0);
  EXPECT_EQ(run.rotation_rate_rad_per_s, 0.5);
  EXPECT_EQ(run.timestep_s, 1e-4);
  EXPECT_EQ(run.steps, 6000);
  EXPECT_EQ(run.angle_rad, 0.3);
  EXPECT_DOUBLE_EQ(run.cell.inner_radius_m, 0.25 * 0.0147);
  EXPECT_DOUBLE_EQ(run.cell.split_radius_m, 0.25 * 0.085);
  EXPECT_DOUBLE_EQ(run.cell.outer_radius_m, 0.25 * 0.11);
  EXPECT_DOUBLE_EQ(run.cell.nominal_filling_height_m, 0.25 * 0.0365);
  EXPECT_EQ(run.scene_env.size(), 11u);
  EXPECT_EQ(run.scene_env.front(), (std::pair<std::string, std::string>("scene", "tiny")));
  EXPECT_EQ(run.shear_line.rfind("SHEAR: kc = 5 N/m", 0), 0u);
}

TEST_F(RunFolder, FallsBackToLogLammpsAndHonoursH0)
{
  write("scene.env", "scene=small\nkc=0\nscale=0.5\nH0=0.04\n");
  // log.lammps echoes the print command before its output
  write("log.lammps", std::string("print \"SHEAR: kc = ${kc} N/m, rot = ${rot} rad/s\"\n") +
                          kRealShearLine + "\n");
  const auto run = read_run_info(dir_);
  EXPECT_EQ(run.rotation_rate_rad_per_s, 0.251327412287184);
  EXPECT_DOUBLE_EQ(run.cell.nominal_filling_height_m, 0.02);
  EXPECT_DOUBLE_EQ(run.cell.split_radius_m, 0.0425);
  EXPECT_EQ(read_shear_line(dir_).source, (dir_ / "log.lammps").string() + ":2");
}

TEST_F(RunFolder, NamesWhatIsMissing)
{
  auto e = error_of([&] { read_run_info(dir_); });
  EXPECT_CONTAINS(e, "no SHEAR line");
  EXPECT_CONTAINS(e, "screen.txt (missing)");
  EXPECT_CONTAINS(e, "log.lammps (missing)");
  write("screen.txt", "LAMMPS (4 Feb 2025)\nERROR: Lost atoms\n");
  e = error_of([&] { read_run_info(dir_); });
  EXPECT_CONTAINS(e, "screen.txt (no line starting with 'SHEAR:')");

  write("screen.txt", std::string(kRealShearLine) + "\n");
  e = error_of([&] { read_run_info(dir_); });
  EXPECT_CONTAINS(e, (dir_ / "scene.env").string() + ": cannot open");
  write("scene.env", "scene=tiny\nkc=0\n");
  EXPECT_CONTAINS(error_of([&] { read_run_info(dir_); }), "scene.env: no 'scale' entry");
  write("scene.env", "scene=tiny\nkc=0\nscale=big\n");
  EXPECT_CONTAINS(error_of([&] { read_run_info(dir_); }),
                  "scene.env: scale = 'big' is not a number");
  EXPECT_CONTAINS(error_of([&] { read_run_info(dir_ / "nowhere"); }),
                  "nowhere: neither a run folder nor a snapshot file");
}

TEST_F(RunFolder, RejectsFilesOfDifferentRuns)
{
  write("scene.env", "kc=50\nscale=0.25\n");
  write("screen.txt", std::string(kRealShearLine) + "\n");
  auto e = error_of([&] { read_run_info(dir_); });
  EXPECT_CONTAINS(e, "scene.env: kc = 50 contradicts");
  EXPECT_CONTAINS(e, "screen.txt:1 (0)");
  write("scene.env", "kc=0\nscale=0.25\nangle=0.5\n");
  EXPECT_CONTAINS(error_of([&] { read_run_info(dir_); }), "angle = 0.5 contradicts");
  write("scene.env", "kc=0\nscale=0.25\n");
  write("screen.txt", std::string(kRealShearLine) + "\n" +
                          std::regex_replace(kRealShearLine, std::regex("kc = 0"), "kc = 5") +
                          "\n");
  e = error_of([&] { read_run_info(dir_); });
  EXPECT_CONTAINS(e, "screen.txt:2: a second SHEAR line differs from the one on line 1");
}

// The cell constants must be the deck's: parameters.lmp defines Ri, Rs, Ro as scale times them and
// H0 as an index variable.
TEST(CellGeometry, MatchesTheDecksParameters)
{
  std::ifstream in(SPLITBOTTOM_SOURCE_DIR "/inputs/split-bottom/parameters.lmp");
  ASSERT_TRUE(in) << "cannot read parameters.lmp";
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  auto value = [&](const std::string &pattern) {
    std::smatch m;
    if (!std::regex_search(text, m, std::regex(pattern))) return -1.0;
    return std::stod(m[1]);
  };
  EXPECT_EQ(value(R"(variable\s+Ri\s+equal\s+\$\{scale\}\*([0-9.]+))"), kPaperInnerRadius_m);
  EXPECT_EQ(value(R"(variable\s+Rs\s+equal\s+\$\{scale\}\*([0-9.]+))"), kPaperSplitRadius_m);
  EXPECT_EQ(value(R"(variable\s+Ro\s+equal\s+\$\{scale\}\*([0-9.]+))"), kPaperOuterRadius_m);
  EXPECT_EQ(value(R"(variable\s+H0\s+index\s+([0-9.]+))"), kPaperFillingHeight_m);

  const auto cell = scaled_cell(2.0);
  EXPECT_EQ(cell.split_radius_m, 0.17);
  EXPECT_THROW(scaled_cell(0.0), std::invalid_argument);
  EXPECT_THROW(scaled_cell(1.0, -1.0), std::invalid_argument);
}

} // namespace
} // namespace splitbottom
