// The paper's Table I read back, set next to a sweep, and its claims judged on made-up sweeps
// whose answers are known.

#include "splitbottom/study/paper_table.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace {

using namespace splitbottom;

// A row at Bo with beta, gamma, the top width and centre, W at z/H = 0.6 and Ries' Wtop.
SweepRow row(double kc, double bo, double beta, double gamma, double W_top, double Rc_top,
             double W_mid, double Wtop, double force_ratio = 0.97)
{
  SweepRow r;
  r.kc_N_per_m = kc;
  r.bond_number = Measured{bo, 0.01};
  r.A1 = Measured{0.5, 0.002};
  r.A2 = Measured{0.5, 0.002};
  r.beta = Measured{beta, 0.05};
  r.gamma = Measured{gamma, 0.02};
  r.W_top_m = Measured{W_top, 1e-4};
  r.Rc_top_m = Measured{Rc_top, 1e-4};
  r.W_mid_m = Measured{W_mid, 1e-4};
  r.Wtop_m = Measured{Wtop, 1e-4};
  r.force_layers = 4;
  r.force_ratio_to_shaebani = force_ratio;
  // the paper's tails below Bo = 1 (alpha 1.6, f0 1.4), both lower above it
  r.tail_alpha = Measured{bo < 1.0 ? 1.6 : 1.4, 0.02};
  r.tail_f0 = Measured{bo < 1.0 ? 1.4 : 1.2, 0.02};
  r.tail_f0_repulsive = Measured{bo < 1.0 ? 1.38 : 1.1, 0.02};
  return r;
}

ClaimVerdict::Verdict verdict(const std::vector<ClaimVerdict> &claims, const std::string &start)
{
  for (const auto &c : claims)
    if (c.claim.rfind(start, 0) == 0) return c.verdict;
  ADD_FAILURE() << "no claim '" << start << "'";
  return ClaimVerdict::Verdict::not_tested;
}

TEST(PaperTable, ReadsTheCommittedTable)
{
  const auto rows = read_paper_table_csv(SPLITBOTTOM_SOURCE_DIR "/studies/paper/table1.csv");
  ASSERT_EQ(rows.size(), 8u);
  EXPECT_EQ(rows.front().kc_N_per_m, 0.0);
  EXPECT_DOUBLE_EQ(rows.front().beta, 2.52);
  EXPECT_DOUBLE_EQ(rows.back().Bo, 2.85);
  EXPECT_DOUBLE_EQ(rows.back().Wtop_m, 0.0160);
  EXPECT_DOUBLE_EQ(rows.back().zmax_over_H, 0.6);
}

TEST(PaperTable, BadTablesAreNamed)
{
  auto message = [](const std::string &text) {
    std::istringstream in(text);
    try {
      parse_paper_table_csv(in, "t.csv");
    } catch (const std::runtime_error &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_CONTAINS(message("kc_N_per_m,Bo\n0,0\n"), "t.csv: no column 'A1'");
  EXPECT_CONTAINS(message("# only a comment\n"), "t.csv: no header");
  EXPECT_CONTAINS(message("kc_N_per_m,Bo,A1,A1_err,A2,A2_err,H_m,beta,zmin_over_H,zmax_over_H,"
                          "Wtop_m,gamma\n0,0,0.5,0,0.5,0,0.0365,2.5x,0.1,1,0.0117,0.5\n"),
                  "t.csv:2: beta = '2.5x' is not a number");
}

TEST(PaperTable, ThePapersSweepPassesItsOwnClaims)
{
  // Bo 0 and 0.3 alike; Bo 2.85 wider (16.0 over 11.7 mm), further in, lower beta, higher gamma
  const std::vector<SweepRow> sweep = {row(0, 0.0, 2.52, 0.507, 0.0117, 0.0800, 0.0100, 0.0117),
                                       row(10, 0.33, 2.51, 0.51, 0.0118, 0.0801, 0.0101, 0.0118),
                                       row(100, 2.85, 2.26, 0.713, 0.0170, 0.0750, 0.0160, 0.0165)};
  const auto paper = read_paper_table_csv(SPLITBOTTOM_SOURCE_DIR "/studies/paper/table1.csv");
  const auto claims = judge_claims(sweep, paper);
  for (const auto &c : claims)
    EXPECT_EQ(c.verdict, ClaimVerdict::Verdict::holds) << c.claim << ": " << c.evidence;
  const auto md = claims_markdown(claims);
  EXPECT_CONTAINS(md, "| above Bo = 1 the band is wider | holds | W at z/H = 0.6 at Bo = 2.85 "
                      "over Wtop at Bo = 0: 1.368 ± ");
  EXPECT_CONTAINS(md, "(paper 1.368 at Bo = 2.85)");
  EXPECT_CONTAINS(md, "(paper -0.261, +0.206 at Bo = 2.85)");
  const auto side = side_by_side_markdown(sweep, paper);
  // above Bo = 1 ours is W at z/H = 0.6 (16.0 mm), not Ries' Wtop (16.5 mm)
  EXPECT_CONTAINS(side, "| 100 | ours | 2.85 ± 0.01 |");
  EXPECT_CONTAINS(side, "| 16 ± 0.1 | 0.713 ± 0.02 |");
  EXPECT_CONTAINS(side, "| | paper | 2.85 | 0.49 ± 0.005 | 0.502 ± 0.005 | 2.259 | 0.1-0.6 | 16 | "
                        "0.713 |");
}

TEST(PaperTable, ANarrowerOutwardBandFailsThem)
{
  // our half-scale reference set, roughly: cohesion narrows the band and moves it outward
  std::vector<SweepRow> sweep = {row(0, 0.0, 2.58, 0.57, 0.00745, 0.03877, 0.00674, 0.00749),
                                 row(10, 0.5, 2.9, 0.57, 0.0080, 0.03877, 0.00674, 0.0083),
                                 row(50, 2.9, 2.71, 0.52, 0.00707, 0.03922, 0.00648, 0.00717, 1.2)};
  const auto claims = judge_claims(sweep);
  using V = ClaimVerdict::Verdict;
  EXPECT_EQ(verdict(claims, "A1 = A2"), V::holds);
  EXPECT_EQ(verdict(claims, "below Bo = 1"), V::fails); // beta 2.9 against 2.58 at Bo = 0.5
  EXPECT_EQ(verdict(claims, "above Bo = 1 the band is wider"), V::fails);
  EXPECT_EQ(verdict(claims, "above Bo = 1 the band lies"), V::fails);
  EXPECT_EQ(verdict(claims, "above Bo = 1 beta"), V::fails);
  EXPECT_EQ(verdict(claims, "<f>"), V::fails); // 0.97 against 1.2
  EXPECT_EQ(verdict(claims, "below Bo = 1 the force tail"), V::holds);
  EXPECT_EQ(verdict(claims, "above Bo = 1 the force tail's alpha and f0 fall, f* = f/<f>"),
            V::holds);
  // ours: alpha 1.36 throughout, f0 over <f> rising with cohesion, over <f+> falling a little
  for (auto &r : sweep) {
    const bool weak_row = r.bond_number->value < 1.0;
    r.tail_alpha = Measured{1.36, 0.02};
    r.tail_f0 = Measured{weak_row ? 1.33 : 2.0, 0.02};
    r.tail_f0_repulsive = Measured{weak_row ? 1.31 : 1.25, 0.02};
  }
  const auto tails = judge_claims(sweep);
  EXPECT_EQ(verdict(tails, "below Bo = 1 the force tail"), V::fails); // alpha 1.36 < 1.5
  EXPECT_EQ(verdict(tails, "above Bo = 1 the force tail's alpha and f0 fall, f* = f/<f>"),
            V::fails);
  EXPECT_EQ(verdict(tails, "above Bo = 1 the force tail's alpha and f0 fall, f* = f/<f+>"),
            V::fails); // f0 falls by 0.06, but alpha does not
  EXPECT_CONTAINS(claims_markdown(tails),
                  "| Bo 0.00: alpha 1.360 ± 0.020, f0 1.330 ± 0.020; Bo 0.50: alpha 1.360");
  EXPECT_CONTAINS(claims_markdown(tails), "alpha +0.000 ± 0.028, f0 -0.060 ± 0.028");
  // within two fit errors of the paper's band is no failure
  sweep[1].tail_alpha = Measured{1.6 + 0.1 + 0.03, 0.02};
  sweep[1].tail_f0 = Measured{1.4, 0.02};
  sweep[0].tail_alpha = sweep[1].tail_alpha;
  sweep[0].tail_f0 = sweep[1].tail_f0;
  EXPECT_EQ(verdict(judge_claims(sweep), "below Bo = 1 the force tail"), V::holds);
  sweep[0].tail_alpha = Measured{1.6 + 0.1 + 0.05, 0.02};
  EXPECT_EQ(verdict(judge_claims(sweep), "below Bo = 1 the force tail"), V::fails);
  // without a row above Bo = 1 the cohesion claims are not tested, and say why
  sweep.pop_back();
  const auto weak = judge_claims(sweep);
  EXPECT_EQ(verdict(weak, "above Bo = 1 the band is wider"), V::not_tested);
  EXPECT_CONTAINS(claims_markdown(weak), "needs the Bo = 0 row and one above Bo = 1");
  EXPECT_EQ(verdict(weak, "above Bo = 1 the force tail's alpha and f0 fall, f* = f/<f+>"),
            V::not_tested);
  for (auto &r : sweep) r.tail_alpha.reset();
  EXPECT_CONTAINS(claims_markdown(judge_claims(sweep)), "no row below Bo = 1 with a tail fit");
}

} // namespace

TEST(PaperTable, SetsTheResponsePerHeightNextToThePapers)
{
  const auto paper = read_paper_table_csv(SPLITBOTTOM_SOURCE_DIR "/studies/paper/table1.csv");
  // the paper's curves: at Bo = 0 its Ries law, at Bo = 2.85 the one through 16.0 mm at z/H 0.6
  const PaperRow &p0 = *paper_row_of(paper, 0.0), &p100 = *paper_row_of(paper, 100.0);
  EXPECT_NEAR(paper_width(p0, 1.0), 0.0117, 1e-15);
  EXPECT_NEAR(paper_width(p100, 0.6), 0.0160, 1e-15);
  EXPECT_NEAR(paper_width(p0, 0.2), 0.0117 * std::pow(0.36, 0.507), 1e-15);
  // ours: W 1.25 times and Rc 2 mm less at every height (linear rows, exact interpolation)
  std::vector<SweepRow> ours;
  for (const double kc : {0.0, 100.0}) {
    SweepRow r = row(kc, kc > 0 ? 2.7 : 0.0, 2.5, 0.5, 0.013, 0.076, 0.012, 0.013);
    for (double z = 0.05; z < 1.0; z += 0.1)
      r.rows.push_back({z,
                        {0.083 - 6e-3 * z - (kc > 0 ? 2e-3 : 0.0), 1e-4},
                        {(5e-3 + 1e-2 * z) * (kc > 0 ? 1.25 : 1.0), 1e-4}});
    ours.push_back(r);
  }
  const auto md = height_response_side_by_side(ours, paper);
  EXPECT_CONTAINS(md, "| z/H | W(kc 100) / W(kc 0) |\n|---|---|\n");
  // 16.0 / (11.7 x 0.84^0.507) at 0.6, 16.0 (0.36/0.84)^0.713 / (11.7 x 0.36^0.507) at 0.2
  EXPECT_CONTAINS(md, "| 0.2 | 1.250 (paper 1.255) |");
  EXPECT_CONTAINS(md, "| 0.6 | 1.250 (paper 1.494) |");
  EXPECT_CONTAINS(md, "| 0.7 | 1.250 |"); // above the paper's range at Bo 2.85
  EXPECT_CONTAINS(md, "| z/H | Rc(kc 100) - Rc(kc 0) (mm) |\n|---|---|\n| 0.1 | -2.00 |");
  // every kc against the lowest, in the order of kc whatever the order given; a kc the paper
  // has no row of (200) is ours alone
  SweepRow k50 = ours.back(), k200 = ours.back();
  k50.kc_N_per_m = 50.0;
  for (auto &z : k50.rows) z.W_m.value *= 0.9 / 1.25;
  k200.kc_N_per_m = 200.0;
  for (auto &z : k200.rows) z.W_m.value *= 1.5 / 1.25;
  const auto all = height_response_side_by_side({k200, ours.back(), ours.front(), k50}, paper);
  EXPECT_CONTAINS(all, "| z/H | W(kc 50) / W(kc 0) | W(kc 100) / W(kc 0) | W(kc 200) / W(kc 0) |");
  // the paper's Bo = 1.5 row (kc = 50) is fitted over 0.1-0.8
  EXPECT_CONTAINS(all, "| 0.8 | 0.900 (paper ");
  EXPECT_NE(all.find("| 0.6 | 0.900 (paper "), std::string::npos) << all;
  EXPECT_NE(all.find(" | 1.250 (paper 1.494) | 1.500 |\n"), std::string::npos) << all;
  EXPECT_CONTAINS(all, "| 0.4 | -2.00 | -2.00 | -2.00 |");
  // a single kc: no table
  EXPECT_EQ(height_response_side_by_side({ours.front()}, paper), "");
}
