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

namespace {

// the oracle, from the equation: a linear spring k on the reduced mass meff with viscous damping
double collision_time(double k, double meff, double eta)
{
  return M_PI / std::sqrt(k / meff - eta * eta / (4.0 * meff * meff));
}

double variable(LammpsSession &lmp, const char *name)
{
  auto *p = static_cast<double *>(lammps_extract_variable(lmp.handle(), name, nullptr));
  if (!p) throw LammpsError(std::string("no variable ") + name);
  const double v = *p;
  lammps_free(p);
  return v;
}

std::string error_of_command(LammpsSession &lmp, const std::string &cmd)
{
  try {
    lmp.command(cmd);
  } catch (const LammpsError &e) {
    return e.what();
  }
  return "";
}

} // namespace

// The deck's time step comes from luding/collision_time: the stiffest branch of the coefficients
// set (kp, kc, or 7/2 kt of a tangential spring), for the mass given or the lightest atom.
TEST_F(Box, CollisionTimeIsTheStiffestBranchOfTheLaw)
{
  const double m = 1e-5, eta = 0.002;
  lmp.command("pair_coeff * * luding 100 0.002 500 50 0.05 " + std::string(TwoSpheres::TAIL));
  lmp.command("luding/collision_time tc mass 1e-5 stiffness k");
  EXPECT_EQ(variable(lmp, "k"), 500.0);
  EXPECT_NEAR(variable(lmp, "tc"), collision_time(500.0, m / 2, eta), 1e-15 * variable(lmp, "tc"));
  // kc above kp, then a tangential spring above both (7/2 kt = 1050 N/m)
  lmp.command("pair_coeff * * luding 100 0.002 500 700 0.05 " + std::string(TwoSpheres::TAIL));
  lmp.command("luding/collision_time tc mass 1e-5 stiffness k");
  EXPECT_EQ(variable(lmp, "k"), 700.0); // the same variables again: updated, not kept
  EXPECT_NEAR(variable(lmp, "tc"), collision_time(700.0, m / 2, eta), 1e-15 * variable(lmp, "tc"));
  lmp.command("pair_coeff * * luding 100 0.002 500 700 0.05 damping velocity tangential "
              "linear_history 300 0.25 0.01");
  lmp.command("luding/collision_time tc mass 1e-5 stiffness k");
  EXPECT_EQ(variable(lmp, "k"), 1050.0);
  // without a mass: the lightest atom (diameter 2.2 mm, 2000 kg/m^3)
  lmp.command("luding/collision_time tc");
  const double m_atom = 2000.0 * M_PI / 6.0 * std::pow(0.0022, 3);
  EXPECT_NEAR(variable(lmp, "tc"), collision_time(1050.0, m_atom / 2, eta),
              1e-12 * variable(lmp, "tc"));
}

TEST_F(Box, CollisionTimeNamesWhatIsMissing)
{
  EXPECT_NE(error_of_command(lmp, "luding/collision_time tc").find("no pair coefficients"),
            std::string::npos);
  lmp.command("pair_coeff * * luding 100 0.002 500 50 0.05 " + std::string(TwoSpheres::TAIL));
  EXPECT_NE(error_of_command(lmp, "luding/collision_time tc mass -2").find("mass = -2 must be > 0"),
            std::string::npos);
  EXPECT_NE(
      error_of_command(lmp, "luding/collision_time tc weight 2").find("unknown keyword weight"),
      std::string::npos);
  lmp.command("variable busy equal 1.0");
  EXPECT_NE(error_of_command(lmp, "luding/collision_time busy").find("busy exists and is not"),
            std::string::npos);
  lmp.command("pair_style lj/cut 0.001");
  EXPECT_NE(error_of_command(lmp, "luding/collision_time tc").find("needs pair_style granular"),
            std::string::npos);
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
