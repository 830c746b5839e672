#include "splitbottom/io/profile_io.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

namespace splitbottom {
namespace {

Profile parse(const std::string &text)
{
  std::istringstream in(text);
  return parse_profile_csv(in, "test.csv");
}

// The message of the runtime_error parsing `text` throws, or "" if it does not throw.
std::string parse_error(const std::string &text)
{
  try {
    parse(text);
  } catch (const std::runtime_error &e) {
    return e.what();
  }
  return "";
}

TEST(ProfileCsv, ReadsColumnsInAnyOrderWithComments)
{
  const auto p = parse("# written by a test\n"
                       "\n"
                       "sigma, omega , z,r,extra\r\n"
                       "0.01,0.25,0.002,0.05,7   # trailing comment\n"
                       "  # indented comment\n"
                       "0.02,1e-1,0.004,6.5e-2,8\n");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[0].r_m, 0.05);
  EXPECT_DOUBLE_EQ(p[0].z_m, 0.002);
  EXPECT_DOUBLE_EQ(p[0].omega, 0.25);
  EXPECT_DOUBLE_EQ(p[0].sigma, 0.01);
  EXPECT_DOUBLE_EQ(p[1].r_m, 0.065);
  EXPECT_DOUBLE_EQ(p[1].omega, 0.1);
}

TEST(ProfileCsv, HeaderIsCaseInsensitive)
{
  EXPECT_EQ(parse("R,Z,Omega,Sigma\n1,2,3,4\n").size(), 1u);
}

TEST(ProfileCsv, RoundTripIsExact)
{
  const Profile original = {{0.1, 0.2, 0.30000000000000004, 1e-3}, {1.0 / 3.0, 2e-7, -0.5, 0.25}};
  std::stringstream buf;
  write_profile_csv(buf, original, "two lines\nof comment");
  EXPECT_EQ(buf.str().rfind("# two lines\n# of comment\nr,z,omega,sigma\n", 0), 0u);
  const auto back = parse_profile_csv(buf, "buffer");
  ASSERT_EQ(back.size(), original.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].r_m, original[i].r_m);
    EXPECT_EQ(back[i].z_m, original[i].z_m);
    EXPECT_EQ(back[i].omega, original[i].omega);
    EXPECT_EQ(back[i].sigma, original[i].sigma);
  }
}

TEST(ProfileCsv, MissingColumnIsNamed)
{
  const auto msg = parse_error("r,z,omega\n1,2,3\n");
  EXPECT_CONTAINS(msg, "test.csv:1");
  EXPECT_CONTAINS(msg, "missing column");
  EXPECT_CONTAINS(msg, "sigma");
}

TEST(ProfileCsv, DuplicateColumnIsRejected)
{
  const auto msg = parse_error("r,z,omega,sigma,z\n1,2,3,4,5\n");
  EXPECT_CONTAINS(msg, "duplicate column 'z'");
}

TEST(ProfileCsv, NonNumericFieldNamesLineColumnAndValue)
{
  const auto msg = parse_error("r,z,omega,sigma\n1,2,3,4\n1,2,abc,4\n");
  EXPECT_CONTAINS(msg, "test.csv:3");
  EXPECT_CONTAINS(msg, "non-numeric");
  EXPECT_CONTAINS(msg, "'abc'");
  EXPECT_CONTAINS(msg, "omega");
}

TEST(ProfileCsv, TrailingGarbageInANumberIsNonNumeric)
{
  EXPECT_CONTAINS(parse_error("r,z,omega,sigma\n1,2x,3,4\n"), "'2x'");
}

TEST(ProfileCsv, TruncatedLineIsReported)
{
  const auto msg = parse_error("r,z,omega,sigma\n1,2,3,4\n1,2,3\n");
  EXPECT_CONTAINS(msg, "test.csv:3");
  EXPECT_CONTAINS(msg, "truncated");
  EXPECT_CONTAINS(msg, "expected 4 fields, found 3");
}

TEST(ProfileCsv, EmptyFieldIsReported)
{
  EXPECT_CONTAINS(parse_error("r,z,omega,sigma\n1,,3,4\n"), "empty field for column 'z'");
}

TEST(ProfileCsv, TooManyFieldsIsReported)
{
  EXPECT_CONTAINS(parse_error("r,z,omega,sigma\n1,2,3,4,5\n"), "too many fields");
}

TEST(ProfileCsv, NonFiniteAndNonPositiveSigmaAreRejected)
{
  EXPECT_CONTAINS(parse_error("r,z,omega,sigma\n1,2,nan,4\n"), "non-finite");
  EXPECT_CONTAINS(parse_error("r,z,omega,sigma\n1,2,3,0\n"), "sigma must be > 0");
  EXPECT_CONTAINS(parse_error("r,z,omega,sigma\n1,2,3,-1\n"), "sigma must be > 0");
}

TEST(ProfileCsv, EmptyInputIsReported)
{
  EXPECT_CONTAINS(parse_error(""), "empty file");
  EXPECT_CONTAINS(parse_error("# only a comment\n\n"), "empty file");
  EXPECT_CONTAINS(parse_error("r,z,omega,sigma\n"), "no data rows");
}

TEST(ProfileCsv, MissingFileIsNamed)
{
  const std::filesystem::path missing = "/nonexistent/dir/profile.csv";
  try {
    read_profile_csv(missing);
    FAIL() << "no exception";
  } catch (const std::runtime_error &e) {
    EXPECT_CONTAINS(e.what(), missing.string());
    EXPECT_CONTAINS(e.what(), "cannot open");
  }
}

TEST(ProfileRows, GroupsByHeightAndSortsByRadius)
{
  const Profile p = {{0.03, 0.002, 1, 1},
                     {0.01, 0.001, 2, 1},
                     {0.02, 0.002, 3, 1},
                     {0.02, 0.001, 4, 1},
                     {0.01, 0.002 + 1e-13, 5, 1}};
  const auto rows = rows_by_height(p);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0].z_m, 0.001);
  ASSERT_EQ(rows[0].samples.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0].samples[0].omega, 2);
  EXPECT_DOUBLE_EQ(rows[0].samples[1].omega, 4);
  ASSERT_EQ(rows[1].samples.size(), 3u); // round-off in z does not split the row
  EXPECT_DOUBLE_EQ(rows[1].samples[0].r_m, 0.01);
  EXPECT_DOUBLE_EQ(rows[1].samples[2].r_m, 0.03);
  EXPECT_TRUE(rows_by_height({}).empty());
}

} // namespace
} // namespace splitbottom
