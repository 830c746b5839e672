// Coefficient validation, type mixing and unsupported combinations of the luding model.
#include "two_spheres.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace splitbottom::test;

namespace {

// a LAMMPS instance with two atom types, ready for pair_coeff
class Box : public ::testing::Test {
 protected:
  void SetUp() override
  {
    lmp.command("plugin load " SPLITBOTTOM_PLUGIN_PATH);
    lmp.commands("units si\natom_style sphere\nboundary f f f\ncomm_modify vel yes\n"
                 "region box block -0.01 0.01 -0.01 0.01 -0.01 0.01\ncreate_box 2 box\n"
                 "create_atoms 1 single 0 0 0\ncreate_atoms 2 single 0.0021 0 0\n"
                 "set type * diameter 0.0022 density 2000\npair_style granular\n");
  }

  // the error message of a pair_coeff command that must fail
  std::string error_of(const std::string &coeffs)
  {
    try {
      lmp.command("pair_coeff * * " + coeffs + " " + TwoSpheres::TAIL);
    } catch (const LammpsError &e) {
      return e.what();
    }
    return "";
  }

  LammpsSession lmp;
};

} // namespace

TEST_F(Box, EachBadCoefficientIsNamed)
{
  EXPECT_NE(error_of("luding -1 0.002 110 50 0.05").find("k1 = -1"), std::string::npos);
  EXPECT_NE(error_of("luding 0 0.002 110 50 0.05").find("k1 = 0"), std::string::npos);
  EXPECT_NE(error_of("luding 100 -0.5 110 50 0.05").find("eta_n0 = -0.5"), std::string::npos);
  EXPECT_NE(error_of("luding 100 0.002 90 50 0.05").find("kp = 90"), std::string::npos);
  EXPECT_NE(error_of("luding 100 0.002 100 50 0.05").find("kp = 100"), std::string::npos);
  EXPECT_NE(error_of("luding 100 0.002 110 -5 0.05").find("kc = -5"), std::string::npos);
  EXPECT_NE(error_of("luding 100 0.002 110 50 0").find("phi_f = 0"), std::string::npos);
  EXPECT_NE(error_of("luding 100 0.002 110 50 1.5").find("phi_f = 1.5"), std::string::npos);
  try {
    lmp.command("pair_coeff * * luding 100 0.002 110 50");
    FAIL() << "four coefficients accepted";
  } catch (const LammpsError &e) {
    EXPECT_NE(std::string(e.what()).find("Insufficient arguments"), std::string::npos) << e.what();
  }
}

TEST_F(Box, GoodCoefficientsAreAccepted)
{
  EXPECT_EQ(error_of("luding 100 0.002 110 50 0.05"), "");
  EXPECT_EQ(error_of("luding 100 0 110 0 1"), "");
}

TEST_F(Box, CoefficientRestitutionDampingIsRejected)
{
  try {
    lmp.command("pair_coeff * * luding 100 0.5 110 50 0.05 damping coeff_restitution "
                "tangential linear_history 28.57 0.25 0.01");
    FAIL() << "coeff_restitution accepted";
  } catch (const LammpsError &e) {
    EXPECT_NE(std::string(e.what()).find("coeff_restitution"), std::string::npos) << e.what();
  }
}

TEST_F(Box, MixingWithAnotherNormalModelNeedsExplicitCoefficients)
{
  lmp.command("pair_coeff 1 1 luding 100 0.002 110 50 0.05 " + std::string(TwoSpheres::TAIL));
  lmp.command("pair_coeff 2 2 hooke 100 0.002 " + std::string(TwoSpheres::TAIL));
  try {
    lmp.command("run 0");
    FAIL() << "mixed luding with hooke";
  } catch (const LammpsError &e) {
    EXPECT_NE(std::string(e.what()).find("cannot mix"), std::string::npos) << e.what();
  }
}

TEST_F(Box, WallGranExplainsWhatToDoInstead)
{
  lmp.command("pair_coeff * * luding 100 0.002 110 50 0.05 " + std::string(TwoSpheres::TAIL));
  try {
    lmp.command("fix w all wall/gran granular luding 100 0.002 110 50 0.05 " +
                std::string(TwoSpheres::TAIL) + " zplane -0.005 NULL");
    FAIL() << "wall/gran accepted luding";
  } catch (const LammpsError &e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("does not support the plugin normal model 'luding'"), std::string::npos);
    EXPECT_NE(msg.find("hooke"), std::string::npos) << msg;
  }
  // a built-in model for the smooth wall still works
  lmp.command("fix w all wall/gran granular hooke 100 0.002 " + std::string(TwoSpheres::TAIL) +
              " zplane -0.005 NULL");
}

TEST(LudingMixing, TypePairsMixGeometrically)
{
  LudingParams a, b;
  b.k1 = 400.0;
  b.kp = 500.0;
  b.kc = 10.0;
  b.phi_f = 0.2;
  LudingParams mixed = a;
  mixed.k1 = std::sqrt(a.k1 * b.k1);
  mixed.kp = std::sqrt(a.kp * b.kp);
  mixed.kc = std::sqrt(a.kc * b.kc);
  mixed.phi_f = std::sqrt(a.phi_f * b.phi_f);
  ReferenceLaw ref{mixed};

  TwoSpheres s(a, "pair_coeff 1 1 " + a.coeffs() + " " + TwoSpheres::TAIL + "\n" +
                      "pair_coeff 2 2 " + b.coeffs() + " " + TwoSpheres::TAIL + "\n");
  const double ds = ref.dstar();
  auto c = s.ramp(0.0, 0.5 * ds, 20);
  EXPECT_EQ(c.branch, 1);
  EXPECT_NEAR(c.force, mixed.k1 * 0.5 * ds, 1e-10 * mixed.k1 * ds);
  c = s.ramp(0.5 * ds, 1.2 * ds, 20);
  EXPECT_EQ(c.branch, 3);
  EXPECT_NEAR(c.force, mixed.kp * (1.2 * ds - mixed.phi_f * ref.a12()), 1e-10 * mixed.kp * ds);
  // the adhesive branch of the mixed pair uses the mixed kc
  const double dmin = (ref.k2(1.2 * ds) - mixed.k1) / (ref.k2(1.2 * ds) + mixed.kc) * ds;
  c = s.ramp(1.2 * ds, 0.5 * dmin, 40);
  EXPECT_EQ(c.branch, 4) << c.force << " " << c.dmax << " " << ds << " " << dmin;
  EXPECT_NEAR(c.force, -mixed.kc * 0.5 * dmin, 1e-10 * mixed.k1 * ds);
}
