// Runs the built sbtool binary (path from the build system) the way a user or script would.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

struct RunResult {
  int exit_code = -1;
  std::string output; // stdout and stderr together
};

RunResult run(const std::string &args)
{
  const std::string command = std::string("'") + SBTOOL_PATH + "' " + args + " 2>&1";
  RunResult r;
  FILE *pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class SbtoolCli : public ::testing::Test {
 protected:
  void SetUp() override
  {
    // One directory per test, so ctest can run the tests in parallel.
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(SBTOOL_TEST_WORKDIR) / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string path(const std::string &name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

constexpr const char *kGeometry = "--H 0.0365 --Rs 0.085";

TEST_F(SbtoolCli, HelpExitsZero)
{
  const auto r = run("--help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fit"), std::string::npos);
  EXPECT_NE(r.output.find("synth"), std::string::npos);
  EXPECT_NE(r.output.find("plot"), std::string::npos);
  EXPECT_EQ(run("fit --help").exit_code, 0);
}

TEST_F(SbtoolCli, SynthThenFitRecoversBeta)
{
  const auto profile = path("synth.csv"), json = path("fit.json"), csv = path("rows.csv");
  auto r = run("synth --beta 2.3 --seed 5 --out '" + profile + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(profile));

  r = run("fit --profile '" + profile + "' " + kGeometry + " --json '" + json + "' --csv '" + csv +
          "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Unger: beta = "), std::string::npos) << r.output;

  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("unger").at("status"), "ok") << j.dump(2);
  const double beta = j["unger"]["parameters"]["beta"]["value"].get<double>();
  const double err = j["unger"]["parameters"]["beta"]["error"].get<double>();
  EXPECT_NEAR(beta, 2.3, 0.05);
  EXPECT_LT(std::abs(beta - 2.3), 3.0 * err);
  EXPECT_EQ(j.at("ries").at("status"), "ok");
  EXPECT_TRUE(fs::exists(csv));
}

TEST_F(SbtoolCli, MissingProfileIsBadInput)
{
  const auto r = run("fit --profile '" + path("does-not-exist.csv") + "' " + kGeometry);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("does-not-exist.csv"), std::string::npos) << r.output;
}

TEST_F(SbtoolCli, MalformedProfileIsBadInput)
{
  const auto profile = path("broken.csv");
  std::ofstream(profile) << "r,z,omega,sigma\n0.05,0.01,0.5,0.01\n0.06,0.01\n";
  const auto r = run("fit --profile '" + profile + "' " + kGeometry);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("broken.csv:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
}

TEST_F(SbtoolCli, BadUsageExitsTwo)
{
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("frobnicate").exit_code, 2);
  EXPECT_EQ(run("fit --H 0.0365").exit_code, 2);                                // no --profile
  EXPECT_EQ(run("fit --profile x.csv --H -1 --Rs 0.085").exit_code, 2);         // negative H
  EXPECT_EQ(run("synth --out '" + path("x.csv") + "' --noise 0").exit_code, 2); // invalid model
}

TEST_F(SbtoolCli, ProfileWithoutBandFailsWithExitOne)
{
  const auto profile = path("flat.csv"), json = path("flat.json");
  ASSERT_EQ(run("synth --A2 0 --out '" + profile + "'").exit_code, 0);
  const auto r = run("fit --profile '" + profile + "' " + kGeometry + " --json '" + json + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("no_band"), std::string::npos) << r.output;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("unger").at("status"), "too_few_points");
}

TEST_F(SbtoolCli, PlotReportsMissingGnuplot)
{
  const auto profile = path("synth.csv");
  ASSERT_EQ(run("synth --out '" + profile + "'").exit_code, 0);
  const auto r = run("plot --profile '" + profile + "' " + kGeometry + " --out '" +
                     path("bands.png") + "' --gnuplot /nonexistent/gnuplot");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("gnuplot not found"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("bands.png")));
}

TEST_F(SbtoolCli, PlotWritesPng)
{
  if (run("plot --profile /dev/null --out x.png --what omega").output.find("gnuplot not found") !=
      std::string::npos)
    GTEST_SKIP() << "gnuplot is not installed";
  const auto profile = path("synth.csv");
  ASSERT_EQ(run("synth --out '" + profile + "'").exit_code, 0);
  for (const std::string what : {"bands", "omega"}) {
    const auto png = path(what + ".png");
    const auto r = run("plot --profile '" + profile + "' " + kGeometry + " --what " + what +
                       " --out '" + png + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(png, std::ios::binary);
    std::array<char, 8> magic{};
    in.read(magic.data(), magic.size());
    EXPECT_EQ(std::string(magic.data() + 1, 3), "PNG") << what;
  }
}

} // namespace
