// The sweep table reads back what `sbtool fit`, `bond` and `forces` and inputs/run-scene wrote.

#include "splitbottom/study/sweep_table.hpp"
#include "splitbottom/study/variant_comparison.hpp"

#include "dump_file_support.hpp"
#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace {

using namespace splitbottom;
namespace fs = std::filesystem;

class SweepFolder : public test::TempFolderTest {
 protected:
  SweepFolder() : TempFolderTest("splitbottom_sweep_") {}

  void write(const std::string &name, const std::string &text) const
  {
    std::ofstream(dir_ / name) << text;
  }

  // Two ok rows (z/H 0.5 and 0.8), a failed one above; Unger and Ries ok; Bo ok.
  void write_ok_run() const
  {
    write("scene.env", "scene=half\nkc=50\nnp=2\nscale=0.5\nshear_wall_seconds=100\n");
    write("fit.json", R"({"H_m": 0.0185, "Rs_m": 0.0425, "z_over_H_range": [0.1, 0.9],
      "rows": [
        {"status": "ok", "z_over_H": 0.8, "parameters": {"A1": {"value": 0.51, "error": 0.002},
          "A2": {"value": 0.49, "error": 0.003}, "Rc": {"value": 0.0395, "error": 1e-4},
          "W": {"value": 0.0077, "error": 2e-4}}},
        {"status": "ok", "z_over_H": 0.5, "parameters": {"A1": {"value": 0.6, "error": 0.01},
          "A2": {"value": 0.4, "error": 0.01}, "Rc": {"value": 0.041, "error": 1e-4},
          "W": {"value": 0.006, "error": 2e-4}}},
        {"status": "band_at_wall", "reason": "too close", "z_over_H": 0.9}],
      "unger": {"status": "ok", "parameters": {"beta": {"value": 2.5, "error": 0.1}}},
      "ries": {"status": "ok", "parameters": {"Wtop": {"value": 0.0078, "error": 1e-4},
                                              "gamma": {"value": 0.6, "error": 0.05}}}})");
    write("bond.json", R"({"global": {"status": "ok", "bond_number": 1.2,
      "bond_number_error": 0.05, "mean_radius_m": 0.00125}, "local": []})");
  }
};

TEST_F(SweepFolder, ReadsTheTableIRow)
{
  write_ok_run();
  const auto row = read_sweep_row(dir_);
  EXPECT_EQ(row.kc_N_per_m, 50.0);
  EXPECT_EQ(row.scene, "half");
  EXPECT_DOUBLE_EQ(row.shear_core_seconds, 200.0);
  EXPECT_DOUBLE_EQ(row.mean_diameter_m, 0.0025);
  ASSERT_TRUE(row.bond_number && row.beta && row.Wtop_m && row.gamma && row.A1 && row.A2);
  EXPECT_DOUBLE_EQ(row.bond_number->error, 0.05);
  EXPECT_DOUBLE_EQ(row.beta->value, 2.5);
  // the top is the highest row that fitted, wherever it sits in the file
  EXPECT_DOUBLE_EQ(row.top_z_over_H, 0.8);
  EXPECT_DOUBLE_EQ(row.A1->value, 0.51);
  EXPECT_DOUBLE_EQ(row.A2->error, 0.003);
  ASSERT_EQ(row.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(row.rows.front().z_over_H, 0.5); // sorted bottom to top
  // W at z/H = 0.6, a third of the way from the row at 0.5 (6.0 mm) to the one at 0.8 (7.7 mm)
  ASSERT_TRUE(row.W_mid_m);
  EXPECT_NEAR(row.W_mid_m->value, 0.006 + (0.0077 - 0.006) / 3.0, 1e-15);
  EXPECT_NEAR(row.W_mid_m->error, 2e-4 * std::sqrt(5.0) / 3.0, 1e-15);
  EXPECT_FALSE(width_at(row.rows, 0.9));
  EXPECT_FALSE(width_at(row.rows, 0.4));
  EXPECT_DOUBLE_EQ(width_at(row.rows, 0.8)->value, 0.0077);

  const auto md = sweep_table_markdown({row});
  EXPECT_CONTAINS(md, "| 50 | - | 1.2 ± 0.05 | 0.51 ± 0.002 | 0.49 ± 0.003 | 0.0185 | 0.00000 | "
                      "2.5 ± 0.1 | 0.1-0.9 | 0.0078 ± 0.0001 | 0.6 ± 0.05 |");
  // (Rs - Rc)/d = (0.0425 - 0.0395)/0.0025 = 1.2, W/d = 0.0077/0.0025 = 3.08
  EXPECT_CONTAINS(md, "| 0.6 ± 0.05 | 0.006567 ± 0.00015 | 1.2 ± 0.04 | 3.08 ± 0.08 | 200 |");
  const auto csv = sweep_table_csv({row});
  EXPECT_CONTAINS(csv, "\n50,1.2,0.05,0.51,0.002,0.49,0.003,0.0185,0.0425,0.0025,0.1,0.9,2.5,0.1,");
}

TEST_F(SweepFolder, RowsNameTheirParameterSetAndBase)
{
  write_ok_run();
  std::ifstream in(dir_ / "fit.json");
  std::string fit((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fit.insert(1, R"("base_height_m": 0.0022, )");
  write("fit.json", fit);
  write("parameters.txt", test::run_parameters_text(50, 0.5, 1e-4, 6000, 500, 0.5));
  const auto row = read_sweep_row(dir_);
  EXPECT_EQ(row.parameters, "kp500 viscous luding/fn");
  EXPECT_DOUBLE_EQ(row.base_height_m, 0.0022);
  EXPECT_CONTAINS(sweep_table_markdown({row}), "| 50 | kp500 viscous luding/fn | 1.2 ± 0.05 |");
  EXPECT_CONTAINS(sweep_table_markdown({row}), "| 0.0185 | 0.00220 | 2.5 ± 0.1 |");
  EXPECT_CONTAINS(sweep_table_csv({row}), ",0.0022,kp500 viscous luding/fn,0.006566666667,");
}

TEST_F(SweepFolder, AVariantIsItsKcFoldersWithTheirBase)
{
  // kc0 and kc50 of one variant: W_top 7.7 mm at both (the rows' top), base 2.2 mm
  write_ok_run();
  std::ifstream in(dir_ / "fit.json");
  std::string fit((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fit.insert(1, R"("base_height_m": 0.0022, )");
  const auto variant = dir_ / "floor-test";
  for (const char *kc : {"0", "50"}) {
    fs::create_directories(variant / (std::string("kc") + kc));
    std::ofstream(variant / (std::string("kc") + kc) / "fit.json") << fit;
    fs::copy_file(dir_ / "bond.json", variant / (std::string("kc") + kc) / "bond.json");
    std::ofstream(variant / (std::string("kc") + kc) / "scene.env")
        << "scene=half\nkc=" << kc << "\nnp=2\n";
  }
  const auto v = read_variant(variant);
  EXPECT_EQ(v.name, "floor-test");
  ASSERT_EQ(v.rows.size(), 2u);
  EXPECT_EQ(v.rows.front().kc_N_per_m, 0.0);
  EXPECT_DOUBLE_EQ(v.base_height_m, 0.0022);
  const auto response = cohesion_response(v.rows.front(), v.rows.back());
  ASSERT_TRUE(response.width_ratio && response.centre_shift_m);
  EXPECT_DOUBLE_EQ(*response.width_ratio, 1.0);
  EXPECT_DOUBLE_EQ(*response.centre_shift_m, 0.0);
  ASSERT_TRUE(response.mid_width_ratio && response.paper_width_ratio);
  EXPECT_DOUBLE_EQ(*response.mid_width_ratio, 1.0);
  // the paper's ratio: W at z/H = 0.6 at the highest kc over Ries' Wtop at the lowest
  EXPECT_NEAR(*response.paper_width_ratio, (0.006 + 0.0017 / 3.0) / 0.0078, 1e-12);
  auto other = v;
  other.name = "other";
  const auto c = compare_variants({v, other}, {});
  EXPECT_CONTAINS(comparison_markdown(c), "| floor-test | z0 2.20 mm |");
  EXPECT_CONTAINS(comparison_csv(c), "\nfloor-test,,0.0022,yes,");
  EXPECT_THROW(read_variant(dir_ / "none"), std::runtime_error);
}

TEST_F(SweepFolder, FailedFitsGiveTheirStatusNotNumbers)
{
  write_ok_run();
  write("fit.json", R"({"H_m": 0.0185, "Rs_m": 0.0425, "z_over_H_range": [0.1, 0.6],
    "rows": [], "unger": {"status": "too_few_points", "reason": "no rows"},
    "ries": {"status": "too_few_points", "reason": "no rows"}})");
  write("bond.json", R"({"global": {"status": "no_contacts", "reason": "empty"}})");
  const auto row = read_sweep_row(dir_);
  EXPECT_FALSE(row.beta || row.gamma || row.A1 || row.bond_number);
  EXPECT_EQ(row.unger_status, "too_few_points");
  const auto md = sweep_table_markdown({row});
  EXPECT_CONTAINS(md,
                  "| 50 | - | no_contacts | — | — | 0.0185 | 0.00000 | too_few_points | 0.1-0.6 |");
  EXPECT_EQ(md.find("nan"), std::string::npos) << md;
  EXPECT_CONTAINS(sweep_table_csv({row}), "\n50,,,,,,,0.0185,");
}

TEST_F(SweepFolder, ForceSummarySkipsTheLowestLayer)
{
  write_ok_run();
  auto layer = [](int n, double f, double shaebani, double attractive, double alpha,
                  double alpha_err) {
    return "{\"status\": \"ok\", \"n_contacts\": " + std::to_string(n) +
           ", \"mean_force_N\": " + std::to_string(f) +
           ", \"shaebani_mean_force_N\": " + std::to_string(shaebani) +
           ", \"fraction_attractive\": " + std::to_string(attractive) +
           ", \"tail\": {\"status\": \"ok\", \"parameters\": {\"alpha\": {\"value\": " +
           std::to_string(alpha) + ", \"error\": " + std::to_string(alpha_err) +
           "}, \"f0\": {\"value\": 1.2, \"error\": 0.1}}}}";
  };
  // the bottom layer (ratio 2) is left out; then ratios 1 (100 contacts) and 0.5 (300)
  write("forces.json", "[" + layer(50, 2.0, 1.0, 0.5, 9.0, 0.1) + "," +
                           layer(100, 1.0, 1.0, 0.1, 1.0, 0.1) + "," +
                           layer(300, 0.5, 1.0, 0.0, 2.0, 0.2) + "]");
  const auto row = read_sweep_row(dir_);
  EXPECT_EQ(row.force_layers, 2u);
  EXPECT_DOUBLE_EQ(row.force_ratio_to_shaebani, (100 * 1.0 + 300 * 0.5) / 400.0);
  EXPECT_DOUBLE_EQ(row.attractive_fraction, 10.0 / 400.0);
  ASSERT_TRUE(row.tail_alpha);
  // inverse-variance weights 100 and 25
  EXPECT_NEAR(row.tail_alpha->value, (100 * 1.0 + 25 * 2.0) / 125.0, 1e-12);
  EXPECT_NEAR(row.tail_alpha->error, 1.0 / std::sqrt(125.0), 1e-12);
  EXPECT_CONTAINS(force_table_markdown({row}), "| 50 | 1.2 ± 0.05 | 2 | 0.625 | 2.50 % |");
  // every layer is kept for the plots, the lowest too
  ASSERT_EQ(row.layers.size(), 3u);
  EXPECT_DOUBLE_EQ(row.layers[0].mean_force_N, 2.0);
  ASSERT_TRUE(row.layers[2].tail_alpha);
  EXPECT_DOUBLE_EQ(row.layers[2].tail_alpha->value, 2.0);
  EXPECT_EQ(row.layers[2].directions[0].n_contacts, 0u); // no directions in these layers
}

TEST_F(SweepFolder, TailF0InUnitsOfTheMeanRepulsiveForce)
{
  write_ok_run();
  auto layer = [](double f, const std::string &positive, double f0, double f0_err) {
    return "{\"status\": \"ok\", \"n_contacts\": 100, \"mean_force_N\": " + std::to_string(f) +
           ", \"shaebani_mean_force_N\": 1.0, \"fraction_attractive\": 0.2" + positive +
           ", \"tail\": {\"status\": \"ok\", \"parameters\": {\"alpha\": {\"value\": 1.5, "
           "\"error\": 0.1}, \"f0\": {\"value\": " +
           std::to_string(f0) + ", \"error\": " + std::to_string(f0_err) + "}}}}";
  };
  // lowest layer left out; <f>/<f+> = 0.5 and 0.8; a layer without <f+> (older forces.json) has
  // an f0 over <f> but none over <f+>
  write("forces.json", "[" + layer(1.0, ", \"mean_positive_force_N\": 9.0", 5.0, 0.1) + "," +
                           layer(1.0, ", \"mean_positive_force_N\": 2.0", 2.0, 0.2) + "," +
                           layer(0.8, ", \"mean_positive_force_N\": 1.0", 1.5, 0.1) + "," +
                           layer(1.0, "", 1.0, 0.1) + "]");
  const auto row = read_sweep_row(dir_);
  ASSERT_TRUE(row.tail_f0 && row.tail_f0_repulsive);
  EXPECT_NEAR(row.tail_f0->value, (25 * 2.0 + 100 * 1.5 + 100 * 1.0) / 225.0, 1e-12);
  // 2.0 * 0.5 = 1.0 +- 0.1 and 1.5 * 0.8 = 1.2 +- 0.08, inverse-variance weighted
  const double w1 = 1.0 / (0.1 * 0.1), w2 = 1.0 / (0.08 * 0.08);
  EXPECT_NEAR(row.tail_f0_repulsive->value, (w1 * 1.0 + w2 * 1.2) / (w1 + w2), 1e-12);
  EXPECT_NEAR(row.tail_f0_repulsive->error, 1.0 / std::sqrt(w1 + w2), 1e-12);
}

TEST_F(SweepFolder, ReadsTheEigenDirections)
{
  write_ok_run();
  write("forces.json", R"([{"status": "ok", "n_contacts": 10, "mean_force_N": 1.0,
    "shaebani_mean_force_N": 1.0, "fraction_attractive": 0.0, "directions": {
      "compressive": {"n_contacts": 4, "mean_force_N": 1.5, "relative_mean_force_N": 0.5,
        "pdf": {"bins": [{"lo": 1.0, "hi": 1.2, "density": 2.5, "error": 0.1}]}},
      "tensile": {"n_contacts": 3, "mean_force_N": 0.8, "relative_mean_force_N": -0.2},
      "neutral": {"n_contacts": 2, "mean_force_N": 0.9, "relative_mean_force_N": -0.1}}}])");
  const auto row = read_sweep_row(dir_);
  ASSERT_EQ(row.layers.size(), 1u);
  const auto &d = row.layers[0].directions;
  EXPECT_EQ(d[0].n_contacts, 4u);
  EXPECT_DOUBLE_EQ(d[0].relative_mean_force_N, 0.5);
  ASSERT_EQ(d[0].pdf_f.size(), 1u);
  EXPECT_DOUBLE_EQ(d[0].pdf_f[0], 1.1);
  EXPECT_DOUBLE_EQ(d[0].pdf_density[0], 2.5);
  EXPECT_EQ(d[1].n_contacts, 3u);
  EXPECT_DOUBLE_EQ(d[1].relative_mean_force_N, -0.2);
  EXPECT_DOUBLE_EQ(d[2].relative_mean_force_N, -0.1);
  EXPECT_TRUE(d[1].pdf_f.empty());
}

TEST_F(SweepFolder, MissingOrMalformedFilesAreNamed)
{
  write_ok_run();
  std::filesystem::remove(dir_ / "bond.json");
  try {
    read_sweep_row(dir_);
    FAIL() << "no error for a missing bond.json";
  } catch (const std::runtime_error &e) {
    EXPECT_CONTAINS(e.what(), "bond.json: cannot open");
  }
  write_ok_run();
  write("fit.json", R"({"Rs_m": 0.0425})");
  try {
    read_sweep_row(dir_);
    FAIL() << "no error for a fit.json without H";
  } catch (const std::runtime_error &e) {
    EXPECT_CONTAINS(e.what(), "fit.json: no number 'H_m'");
  }
  write("fit.json", "{\"H_m\": 0.0");
  EXPECT_THROW(read_sweep_row(dir_), std::runtime_error);
  write_ok_run();
  write("scene.env", "scene=half\nkc=fifty\n");
  try {
    read_sweep_row(dir_);
    FAIL() << "no error for kc = fifty";
  } catch (const std::runtime_error &e) {
    EXPECT_CONTAINS(e.what(), "kc = 'fifty' is not a number");
  }
}

} // namespace

namespace {

splitbottom::VariantMeasures variant(const std::string &name, double beta0, double beta50,
                                     double W0, double W50)
{
  splitbottom::VariantMeasures v;
  v.name = name;
  v.parameters = "kp500 viscous luding/fn";
  for (const auto &[kc, beta, W] : {std::tuple{0.0, beta0, W0}, std::tuple{50.0, beta50, W50}}) {
    splitbottom::SweepRow r;
    r.kc_N_per_m = kc;
    r.beta = splitbottom::Measured{beta, 0.05};
    r.W_top_m = splitbottom::Measured{W, 1e-4};
    v.rows.push_back(r);
  }
  return v;
}

// the column of a named measure (measure_names.size() when absent)
std::size_t measure_column(const splitbottom::Comparison &c, const std::string &name)
{
  return static_cast<std::size_t>(std::find(c.measure_names.begin(), c.measure_names.end(), name) -
                                  c.measure_names.begin());
}

} // namespace

TEST(VariantComparison, SetsVariantsAgainstTheReferenceScatter)
{
  // references: beta at kc = 0 of 2.5 and 2.7 (mean 2.6, sd 0.1414); a variant at 3.0 is
  // (3.0 - 2.6) / 0.1414 = 2.8 sd away
  const auto c = splitbottom::compare_variants(
      {variant("ref-a", 2.5, 2.6, 7e-3, 7e-3), variant("ref-b", 2.7, 2.8, 8e-3, 7e-3)},
      {variant("spring", 3.0, 2.7, 7.5e-3, 9e-3)});
  ASSERT_EQ(c.kcs, (std::vector<double>{0.0, 50.0}));
  EXPECT_EQ(c.measure_names.front(), "beta@kc0");
  EXPECT_EQ(c.measure_names.back(), "paper W ratio");
  EXPECT_EQ(c.reference[0].n, 2u);
  EXPECT_NEAR(c.reference[0].mean, 2.6, 1e-12);
  EXPECT_NEAR(c.reference[0].sd, std::sqrt(0.02), 1e-12);
  EXPECT_EQ(c.reference[1].n, 0u); // gamma was not measured
  const auto md = splitbottom::comparison_markdown(c);
  EXPECT_CONTAINS(md, "| reference (mean ± sd, n) | | 2.600 ± 0.141 (2) | — |");
  EXPECT_CONTAINS(md, "| spring | kp500 viscous luding/fn, z0 floor | 3.000 (+2.8 sd) |");
  // W_top ratio: references 1.0 and 0.875 (mean 0.9375, sd 0.0884), the variant 1.2
  EXPECT_CONTAINS(md, "1.200 (+3.0 sd)"); // (1.2 - 0.9375) / 0.0884
  EXPECT_CONTAINS(md, "Only 2 references: their sd is itself uncertain by about 71 %");
  EXPECT_CONTAINS(md, "kc = 50 against kc = 0 N/m (the first reference's highest and lowest)");
  const auto three = splitbottom::compare_variants({variant("ref-a", 2.5, 2.6, 7e-3, 7e-3),
                                                    variant("ref-b", 2.7, 2.8, 8e-3, 7e-3),
                                                    variant("ref-c", 2.6, 2.7, 8e-3, 7e-3)},
                                                   {});
  EXPECT_EQ(splitbottom::comparison_markdown(three).find("Only"), std::string::npos);
  EXPECT_THROW(splitbottom::compare_variants({variant("ref-a", 2.5, 2.6, 7e-3, 7e-3)}, {}),
               std::invalid_argument);
}

TEST(VariantComparison, TakesTheResponseBetweenTheFirstReferencesKc)
{
  // ref-b also ran kc = 200, three times as wide: its response must still be kc 50 against 0
  auto b = variant("ref-b", 2.7, 2.8, 8e-3, 7e-3);
  splitbottom::SweepRow r200 = b.rows.back();
  r200.kc_N_per_m = 200.0;
  r200.W_top_m = splitbottom::Measured{24e-3, 1e-4};
  b.rows.push_back(r200);
  auto spring = variant("spring", 3.0, 2.7, 7.5e-3, 9e-3);
  spring.rows.erase(spring.rows.begin()); // no kc = 0: no response
  const auto c =
      splitbottom::compare_variants({variant("ref-a", 2.5, 2.6, 7e-3, 7e-3), b}, {spring});
  EXPECT_EQ(c.kcs, (std::vector<double>{0.0, 50.0}));
  EXPECT_EQ(c.kc_lo, 0.0);
  EXPECT_EQ(c.kc_hi, 50.0);
  const auto ratio = measure_column(c, "W_top ratio");
  ASSERT_LT(ratio, c.measure_names.size());
  ASSERT_TRUE(c.values[1][ratio]);
  EXPECT_DOUBLE_EQ(*c.values[1][ratio], 7e-3 / 8e-3);
  EXPECT_FALSE(c.values[2][ratio]);
  EXPECT_TRUE(c.responses[2].empty());
  EXPECT_NEAR(c.reference[ratio].mean, 0.5 * (1.0 + 7.0 / 8.0), 1e-12);
}

TEST(VariantComparison, ComparesTheChosenKcOnly)
{
  // both references also ran kc = 200; chosen 0 and 50, the response is kc 50 against 0 and the
  // kc = 200 columns are gone; a kc the first reference lacks is named
  auto a = variant("ref-a", 2.5, 2.6, 7e-3, 7e-3), b = variant("ref-b", 2.7, 2.8, 8e-3, 7e-3);
  for (auto *v : {&a, &b}) {
    splitbottom::SweepRow r200 = v->rows.back();
    r200.kc_N_per_m = 200.0;
    r200.W_top_m = splitbottom::Measured{24e-3, 1e-4};
    v->rows.push_back(r200);
  }
  const auto all = splitbottom::compare_variants({a, b}, {});
  EXPECT_EQ(all.kc_hi, 200.0);
  const auto c = splitbottom::compare_variants({a, b}, {}, {50.0, 0.0, 50.0});
  EXPECT_EQ(c.kcs, (std::vector<double>{0.0, 50.0}));
  EXPECT_EQ(c.kc_hi, 50.0);
  const auto ratio = measure_column(c, "W_top ratio");
  ASSERT_LT(ratio, c.measure_names.size());
  ASSERT_TRUE(c.values[0][ratio]);
  EXPECT_DOUBLE_EQ(*c.values[0][ratio], 1.0);
  EXPECT_DOUBLE_EQ(*c.values[1][ratio], 7e-3 / 8e-3);
  EXPECT_EQ(std::count(c.measure_names.begin(), c.measure_names.end(), "beta@kc200"), 0);
  EXPECT_CONTAINS(splitbottom::comparison_markdown(c), "(the highest and lowest chosen)");
  try {
    (void)splitbottom::compare_variants({a, b}, {}, {0.0, 75.0});
    ADD_FAILURE() << "kc = 75 is in no reference";
  } catch (const std::invalid_argument &e) {
    EXPECT_CONTAINS(std::string(e.what()), "kc = 75 N/m: the first reference, ref-a");
  }
}

TEST(VariantComparison, PairedDifferencesPoolBySeedStem)
{
  EXPECT_EQ(splitbottom::variant_stem("floor-s4711"), "floor");
  EXPECT_EQ(splitbottom::variant_stem("rate1"), "rate1");
  EXPECT_EQ(splitbottom::variant_stem("long-sx"), "long-sx");
  EXPECT_EQ(splitbottom::variant_stem("a-s"), "a-s");
  // beta at kc = 0: references 2.5 and 2.7 (sd 0.1414); floor adds 0.5 and 0.7 on them, rate1 0.2
  const auto c = splitbottom::compare_variants(
      {variant("ref-s1", 2.5, 2.6, 7e-3, 7e-3), variant("ref-s2", 2.7, 2.8, 8e-3, 7e-3)},
      {variant("floor-s1", 3.0, 3.1, 7e-3, 7e-3), variant("floor-s2", 3.4, 3.5, 8e-3, 7e-3),
       variant("rate1", 2.9, 2.6, 7e-3, 7e-3)});
  const auto groups = splitbottom::paired_differences(
      c, {{"floor-s1", "ref-s1"}, {"rate1", "ref-s2"}, {"floor-s2", "ref-s2"}});
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].stem, "floor");
  ASSERT_EQ(groups[0].pairs.size(), 2u);
  EXPECT_EQ(groups[0].difference[0].n, 2u);
  EXPECT_NEAR(groups[0].difference[0].mean, 0.6, 1e-12);
  EXPECT_NEAR(groups[0].difference[0].sd, std::sqrt(0.02), 1e-12);
  EXPECT_EQ(groups[1].stem, "rate1");
  EXPECT_NEAR(groups[1].difference[0].mean, 0.2, 1e-12);
  EXPECT_EQ(groups[1].difference[0].sd, 0.0);
  const auto md = splitbottom::paired_markdown(c, groups);
  EXPECT_CONTAINS(
      md, "| floor | floor-s1 - ref-s1, floor-s2 - ref-s2 | +0.600 ± 0.141 (2) [+4.2 sd] |");
  EXPECT_CONTAINS(md, "| rate1 | rate1 - ref-s2 | +0.200 [+1.4 sd] |");
  // the realization scatter from both groups as nulls: rms of 0.5, 0.7 and 0.2 = sqrt(0.26)
  const auto nulls = splitbottom::null_scatter(groups, {"floor", "rate1"});
  ASSERT_EQ(nulls[0].n, 3u);
  EXPECT_NEAR(nulls[0].sd, std::sqrt(0.26), 1e-12);
  const auto with_nulls = splitbottom::paired_markdown(c, groups, nulls);
  EXPECT_CONTAINS(with_nulls, "| realization scatter | rms of the null variants' differences (n) | "
                              "0.510 (3) |");
  EXPECT_CONTAINS(with_nulls, "+0.600 ± 0.141 (2) [+4.2 sd, +1.2 null] |");
  EXPECT_THROW(splitbottom::null_scatter(groups, {"dt25"}), std::invalid_argument);
  EXPECT_THROW(splitbottom::paired_differences(c, {{"floor-s3", "ref-s1"}}), std::invalid_argument);
  EXPECT_THROW(splitbottom::paired_differences(c, {{"floor-s1", "ref-s9"}}), std::invalid_argument);
}

namespace {

// Two kc rows with erf rows on different z/H grids (each run has its own H): at kc = 0 W and Rc
// linear in z/H, at kc = 100 W `ratio` times as wide and Rc `shift_m` further, up to z/H `top`.
splitbottom::VariantMeasures layered(const std::string &name, double ratio, double shift_m,
                                     double top)
{
  splitbottom::VariantMeasures v;
  v.name = name;
  for (const double kc : {0.0, 100.0}) {
    splitbottom::SweepRow r;
    r.kc_N_per_m = kc;
    const bool cohesive = kc > 0.0;
    for (double z = cohesive ? 0.07 : 0.05; z <= (cohesive ? top : 0.95) + 1e-9; z += 0.11) {
      const double W = (5e-3 + 1e-2 * z) * (cohesive ? ratio : 1.0);
      const double Rc = 0.083 - 6e-3 * z + (cohesive ? shift_m : 0.0);
      r.rows.push_back({z, {Rc, 1e-4}, {W, 1e-4}});
    }
    v.rows.push_back(r);
  }
  return v;
}

} // namespace

TEST(VariantComparison, GivesTheResponsePerHeightAgainstTheReferenceScatter)
{
  // linear in z/H on both grids, so the interpolation is exact: the ratio and the shift are the
  // same at every level both runs reach
  const auto c = splitbottom::compare_variants(
      {layered("ref-s1", 1.2, -1e-3, 0.95), layered("ref-s2", 1.1, -2e-3, 0.95)},
      {layered("split", 1.3, 0.5e-3, 0.75)});
  ASSERT_EQ(c.levels.size(), 9u);
  EXPECT_NEAR(c.levels.front(), 0.1, 1e-12);
  EXPECT_NEAR(c.levels.back(), 0.9, 1e-12);
  ASSERT_EQ(c.responses.size(), 3u);
  for (std::size_t l = 0; l < c.levels.size(); ++l) {
    EXPECT_EQ(c.reference_width_ratio[l].n, 2u);
    EXPECT_NEAR(c.reference_width_ratio[l].mean, 1.15, 1e-12);
    EXPECT_NEAR(c.reference_width_ratio[l].sd, std::sqrt(0.005), 1e-12);
    EXPECT_NEAR(c.reference_centre_shift_m[l].mean, -1.5e-3, 1e-12);
    const auto &r = c.responses[2][l];
    if (c.levels[l] <= 0.75) { // the variant's cohesive rows end at z/H 0.73
      ASSERT_TRUE(r.width_ratio && r.centre_shift_m) << c.levels[l];
      EXPECT_NEAR(*r.width_ratio, 1.3, 1e-12);
      EXPECT_NEAR(*r.centre_shift_m, 0.5e-3, 1e-12);
    }
  }
  EXPECT_FALSE(c.responses[2][7].width_ratio); // z/H 0.8: above its rows
  const auto md = splitbottom::height_response_markdown(c);
  EXPECT_CONTAINS(md, "| 0.3 | 1.150 ± 0.071 (2) | -1.50 ± 0.71 (2) | 1.200 / -1.00 | "
                      "1.100 / -2.00 | 1.300 / +0.50 |");
  EXPECT_CONTAINS(md, "| 0.8 | 1.150 ± 0.071 (2) | -1.50 ± 0.71 (2) | 1.200 / -1.00 | "
                      "1.100 / -2.00 | — / — |");
  // variants of one kc have no response, and no table when none has two
  auto single = layered("one", 1.0, 0.0, 0.95);
  single.rows.pop_back();
  EXPECT_EQ(
      splitbottom::height_response_markdown(splitbottom::compare_variants({single, single}, {})),
      "");
}
