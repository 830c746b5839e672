// Table I over packings: the columns' scatter between packings, the effect of cohesion paired
// within each packing, and the claims judged on made-up packings whose answers are known.

#include "splitbottom/study/packing_table.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using namespace splitbottom;
using V = ClaimVerdict::Verdict;

// A row at Bo with beta, gamma, W and Rc at the top, W at z/H = 0.6 and Ries' Wtop [m].
SweepRow row(double kc, double bo, double beta, double gamma, double W_top, double Rc_top,
             double W_mid, double Wtop)
{
  SweepRow r;
  r.kc_N_per_m = kc;
  r.bond_number = Measured{bo, 0.01};
  r.A1 = Measured{0.5, 0.002};
  r.A2 = Measured{0.5, 0.002};
  r.H_m = 0.038;
  r.zmin_over_H = 0.1;
  r.zmax_over_H = 0.9;
  r.beta = Measured{beta, 0.01};
  r.gamma = Measured{gamma, 0.01};
  r.W_top_m = Measured{W_top, 1e-5};
  r.Rc_top_m = Measured{Rc_top, 1e-5};
  r.W_mid_m = Measured{W_mid, 1e-5};
  r.Wtop_m = Measured{Wtop, 1e-5};
  r.force_layers = 4;
  r.force_ratio_to_shaebani = 0.976;
  // the paper's tails below Bo = 1 (alpha 1.6, f0 1.4), both lower above it
  r.tail_alpha = Measured{bo < 1.0 ? 1.6 : 1.3, 0.01};
  r.tail_f0 = Measured{bo < 1.0 ? 1.4 : 1.2, 0.01};
  r.tail_f0_repulsive = Measured{bo < 1.0 ? 1.38 : 1.1, 0.01};
  return r;
}

// A packing of the paper's own behaviour, every width scaled by `size` (a packing's own band
// width) and the centre shifted by `dr` [m]: at Bo 0.33 as at Bo 0; at Bo 2.85 wider by `widen`
// (W at z/H = 0.6 over Wtop at Bo = 0), 5 mm further in, beta -0.26, gamma +0.2.
VariantMeasures packing(const std::string &name, double size, double dr, double widen = 1.368)
{
  VariantMeasures v;
  v.name = name;
  v.rows = {
      row(0, 0.0, 2.52, 0.507, size * 0.0117, 0.080 + dr, size * 0.0105, size * 0.0117),
      row(10, 0.33, 2.52, 0.507, size * 0.0117, 0.080 + dr, size * 0.0105, size * 0.0117),
      row(100, 2.85, 2.26, 0.707, size * 0.0160, 0.075 + dr, size * widen * 0.0117, size * 0.0165)};
  return v;
}

ClaimVerdict::Verdict verdict(const std::vector<ClaimVerdict> &claims, const std::string &start)
{
  for (const auto &c : claims)
    if (c.claim.rfind(start, 0) == 0) return c.verdict;
  ADD_FAILURE() << "no claim '" << start << "'";
  return V::not_tested;
}

std::vector<PaperRow> paper()
{
  return read_paper_table_csv(SPLITBOTTOM_SOURCE_DIR "/studies/paper/table1.csv");
}

TEST(PackingTable, ColumnsAreMeanAndSdOverThePackingsThatRanEachKc)
{
  auto b = packing("s2", 1.1, 0.002);
  b.rows[0].beta = Measured{2.62, 0.01}; // beta at kc = 0: 2.52 and 2.62, sd 0.0707
  auto c = packing("s3", 1.0, 0.0);
  c.rows.pop_back(); // s3 has no kc = 100
  const auto t = tabulate_packings({packing("s1", 1.0, 0.0), b, c});
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.kc_lo, 0.0);
  EXPECT_EQ(t.rows[0].beta.n, 3u);
  EXPECT_NEAR(t.rows[0].beta.mean, (2.52 + 2.62 + 2.52) / 3.0, 1e-12);
  EXPECT_EQ(t.rows[2].packings, (std::vector<std::string>{"s1", "s2"}));
  EXPECT_NEAR(t.rows[2].Rc_top_m.mean, 0.076, 1e-12);
  EXPECT_NEAR(t.rows[2].Rc_top_m.sd, 0.002 / std::sqrt(2.0), 1e-12);
  const auto md = packing_table_markdown(t, paper());
  EXPECT_CONTAINS(md, "Table I over 3 packings (s1, s2, s3)");
  EXPECT_CONTAINS(md, "| 0 | ours | 0.00 ± 0.00 (3) | 0.500 ± 0.000 (3) | 0.500 ± 0.000 (3) | "
                      "38.0 ± 0.0 (3) | 2.553 ± 0.058 (3) | 0.1-0.9 |");
  EXPECT_CONTAINS(md,
                  "| | paper | 2.85 | 0.49 | 0.502 | 36.9 | 2.259 | 0.1-0.6 | 16 | 0.713 | | | |");
  // the effect, mean ± se: beta changes by -0.26 on s1 and -0.36 on s2
  EXPECT_CONTAINS(md, "| 100 | ours | 2.85 ± 0.00 (2) | 1.368 ± 0.000 (2) | 1.368 ± 0.000 (2) | "
                      "-5.00 ± 0.00 (2) | -0.310 ± 0.050 (2) | +0.200 ± 0.000 (2) |");
  EXPECT_CONTAINS(md, "95 % confidence interval of the mean over packings (Student's t): 12.71 se "
                      "for 2 packings, 4.30 se for 3 packings.");
}

TEST(PackingTable, TheEffectIsPairedWithinEachPacking)
{
  // packings whose bands differ by 30 % in width and 3 mm in place: between packings W and Rc
  // scatter far more than cohesion moves them, within each the change is the same
  const auto t = tabulate_packings(
      {packing("a", 0.85, -0.0015), packing("b", 1.0, 0.0), packing("c", 1.15, 0.0015)});
  ASSERT_EQ(t.effects.size(), 2u);
  const auto &e = t.effects.back();
  EXPECT_EQ(e.kc_N_per_m, 100.0);
  EXPECT_EQ(e.width_ratio.n, 3u);
  EXPECT_NEAR(e.width_ratio.mean, 0.0160 / 0.0117, 1e-12);
  EXPECT_NEAR(e.width_ratio.sd, 0.0, 1e-12);
  EXPECT_NEAR(e.paper_width_ratio.mean, 1.368, 1e-12);
  EXPECT_NEAR(e.centre_shift_m.mean, -0.005, 1e-12);
  EXPECT_NEAR(e.centre_shift_m.sd, 0.0, 1e-12);
  EXPECT_GT(t.rows[2].W_top_m.sd, 1e-3); // W at the top itself scatters by mm
  // below Bo = 1 the paper's convention is Ries' Wtop on both sides: unchanged here
  EXPECT_NEAR(t.effects.front().paper_width_ratio.mean, 1.0, 1e-12);
}

TEST(PackingTable, ThePapersBehaviourPassesItsClaims)
{
  // three packings with a little scatter in the effect
  const auto claims = judge_claims_over_packings(
      tabulate_packings({packing("a", 0.99, 0.0, 1.36), packing("b", 1.0, 0.0, 1.37),
                         packing("c", 1.01, 0.0, 1.38)}),
      paper());
  for (const auto &c : claims) EXPECT_EQ(c.verdict, V::holds) << c.claim << ": " << c.evidence;
  const auto md = claims_markdown(claims);
  EXPECT_CONTAINS(md, "| above Bo = 1 the band is wider (kc = 100, Bo 2.85) | holds | Wtop (W at "
                      "z/H = 0.6) over Wtop at Bo = 0: 1.370 ± 0.006 (95 % ± 0.025) (se, 3 "
                      "packings) (paper "
                      "1.368 at Bo = 2.85) |");
  EXPECT_CONTAINS(md, "the paper's own change below Bo = 1 at most 1.7 % in Wtop and 0.026 in "
                      "beta");
}

TEST(PackingTable, ANarrowerBandFailsAndAScatteredOneIsUnresolved)
{
  // cohesion narrows the band of both packings by 9 % below Bo = 1 and 7 % above, within 0.1 %
  // of each other (two packings need that to tell at 95 %): fails
  auto narrow = [](const std::string &name, double w) {
    auto v = packing(name, 1.0, 0.0, 0.93 * w);
    v.rows[1].W_top_m->value *= 0.91 * w;
    return v;
  };
  const auto fails = judge_claims_over_packings(
      tabulate_packings({narrow("a", 0.999), narrow("b", 1.001)}), paper());
  EXPECT_EQ(verdict(fails, "below Bo = 1"), V::fails);
  EXPECT_EQ(verdict(fails, "above Bo = 1 the band is wider"), V::fails);
  EXPECT_EQ(verdict(fails, "above Bo = 2 the band at least 20 %"), V::fails);
  EXPECT_EQ(verdict(fails, "above Bo = 1 the band lies"), V::holds); // still 5 mm inward
  // the same mean effect as the paper's but scattered from 0.9 to 1.8: cannot tell
  const auto scattered = judge_claims_over_packings(
      tabulate_packings({packing("a", 1.0, 0.0, 0.9), packing("b", 1.0, 0.0, 1.8)}), paper());
  EXPECT_EQ(verdict(scattered, "above Bo = 1 the band is wider"), V::unresolved);
  EXPECT_EQ(to_string(V::unresolved), std::string("unresolved"));
  // one packing: no scatter, not tested
  const auto one = judge_claims_over_packings(tabulate_packings({packing("a", 1.0, 0.0)}), paper());
  EXPECT_EQ(verdict(one, "above Bo = 1 the band is wider"), V::not_tested);
  EXPECT_CONTAINS(claims_markdown(one), "one packing only");
}

TEST(PackingTable, TheIntervalIsStudentsT)
{
  // t_{0.975, n-1}: 12.706 for two, 4.303 for three, 3.182 for four; approaches 1.96
  auto half = [](std::size_t n) {
    return confidence_half_width(Scatter{n, 0.0, std::sqrt(static_cast<double>(n))});
  };
  EXPECT_NEAR(half(2), 12.706, 1e-3);
  EXPECT_NEAR(half(3), 4.303, 1e-3);
  EXPECT_NEAR(half(4), 3.182, 1e-3);
  EXPECT_NEAR(half(1000), 1.962, 1e-3);
  EXPECT_EQ(half(1), 0.0);
  EXPECT_NEAR(confidence_half_width(Scatter{3, 0.0, std::sqrt(3.0)}, 0.68), 1.312, 1e-3);
  EXPECT_THROW(confidence_half_width(Scatter{3, 0.0, 1.0}, 1.0), std::invalid_argument);
}

TEST(PackingTable, TwoPackingsFiveSeApartCannotTell)
{
  // the paper's ratio 1.30 and 1.40 on two packings: mean 1.35, se 0.05, 7 se above 1. Two se
  // would call it wider; the 95 % interval of two packings (± 0.64) holds 1 and cannot tell. A
  // third and fourth packing alike (1.35, 1.35) narrow it to ± 0.065: then it holds.
  const auto two = judge_claims_over_packings(
      tabulate_packings({packing("a", 1.0, 0.0, 1.30), packing("b", 1.0, 0.0, 1.40)}), paper());
  EXPECT_EQ(verdict(two, "above Bo = 1 the band is wider"), V::unresolved);
  const auto four = judge_claims_over_packings(
      tabulate_packings({packing("a", 1.0, 0.0, 1.30), packing("b", 1.0, 0.0, 1.40),
                         packing("c", 1.0, 0.0, 1.35), packing("d", 1.0, 0.0, 1.35)}),
      paper());
  EXPECT_EQ(verdict(four, "above Bo = 1 the band is wider"), V::holds);
}

TEST(PackingTable, TailsOfOursFailThePapers)
{
  // as the full-size runs: alpha 1.37 below Bo = 1, f0 rising with cohesion (1.34 -> 2.0)
  auto ours = [](const std::string &name, double scatter) {
    auto v = packing(name, 1.0, 0.0);
    for (auto &r : v.rows) {
      r.tail_alpha = Measured{1.37 + scatter, 0.01};
      r.tail_f0 = Measured{(r.kc_N_per_m < 50 ? 1.34 : 2.0) + scatter, 0.01};
      // over the mean repulsive force f0 falls a little instead
      r.tail_f0_repulsive = Measured{(r.kc_N_per_m < 50 ? 1.32 : 1.2) + scatter, 0.01};
    }
    return v;
  };
  const auto t = tabulate_packings({ours("a", -0.01), ours("b", 0.0), ours("c", 0.01)});
  EXPECT_NEAR(t.rows[0].tail_alpha.mean, 1.37, 1e-12);
  EXPECT_NEAR(t.effects.back().tail_f0_change.mean, 0.66, 1e-12);
  const auto claims = judge_claims_over_packings(t, paper());
  EXPECT_EQ(verdict(claims, "below Bo = 1 the force tail"), V::fails); // alpha 0.23 below 1.6
  EXPECT_EQ(verdict(claims, "above Bo = 1 the force tail's alpha and f0 fall, f* = f/<f>"),
            V::fails);
  // alpha does not fall here (1.37 throughout): unresolved, not holding, over <f+>
  EXPECT_EQ(verdict(claims, "above Bo = 1 the force tail's alpha and f0 fall, f* = f/<f+>"),
            V::unresolved);
  const auto md = packing_table_markdown(t, paper());
  EXPECT_CONTAINS(md, "| 1.37 ± 0.01 (3) | 1.34 ± 0.01 (3) | 1.32 ± 0.01 (3) |\n| | paper | 0 |");
  EXPECT_CONTAINS(md, "| 1.6 ± 0.1 | 1.4 ± 0.1 |");
  EXPECT_CONTAINS(md, "| +0.000 ± 0.000 (3) | +0.660 ± 0.000 (3) | -0.120 ± 0.000 (3) |\n| | "
                      "paper | 2.85 |");
  EXPECT_CONTAINS(md, "| falls | falls | falls |");
}

TEST(PackingTable, BadInputIsNamed)
{
  EXPECT_THROW(tabulate_packings({}), std::invalid_argument);
  try {
    tabulate_packings({packing("a", 1.0, 0.0), packing("a", 1.0, 0.0)});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument &e) {
    EXPECT_CONTAINS(e.what(), "'a' given twice");
  }
  try {
    tabulate_packings({packing("a", 1.0, 0.0)}, {0.0, 50.0});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument &e) {
    EXPECT_CONTAINS(e.what(), "no packing ran kc = 50 N/m");
  }
  // chosen kc: the effect only at those
  const auto t = tabulate_packings({packing("a", 1.0, 0.0), packing("b", 1.0, 0.0)}, {0.0, 100.0});
  ASSERT_EQ(t.effects.size(), 1u);
  EXPECT_EQ(t.effects[0].kc_N_per_m, 100.0);
}

} // namespace
