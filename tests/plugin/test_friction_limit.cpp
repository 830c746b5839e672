// The Coulomb limit of the tangential force: mu |f_n + kc delta| for luding (Luding 2008) and
// mu |f_n| for luding/fn, on both kernels. Sphere 2 is given a tangential velocity far above what
// the spring and damper can hold, so that the contact slides at once and |f_t| is the limit.
#include "two_spheres.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace splitbottom::test;

namespace {

constexpr double MU = 0.01;           // the friction coefficient of TwoSpheres::TAIL
constexpr double SLIDE_SPEED = 100.0; // m/s: damping alone 0.25 * 0.002 * 100 = 0.05 N >> mu f_n

struct Kernel {
  const char *name;
  bool fast;
};
const Kernel KERNELS[] = {{"fast", true}, {"generic", false}};

std::string pair_lines(const LudingParams &p, bool fast)
{
  return std::string(fast ? "" : "pair_style granular fast no\n") + "pair_coeff * * " + p.coeffs() +
         " " + TwoSpheres::TAIL + "\n";
}

struct Sliding {
  ContactSample normal;
  double tangential = 0.0; // |f_y| on sphere 2, N
};

// loads to dm, unloads to delta (if below dm), then slides for one step
Sliding slide(const LudingParams &p, bool fast, double dm, double delta)
{
  TwoSpheres s(p, pair_lines(p, fast));
  Sliding out;
  out.normal = s.ramp(0.0, dm, 20);
  if (delta < dm) out.normal = s.ramp(dm, delta, 20);
  s.lmp().command("set atom 2 vy " + num(SLIDE_SPEED));
  s.lmp().command("run 1 pre no post no");
  const auto f = s.lmp().gather3("f")[1];
  out.tangential = std::abs(f[1]);
  out.normal.force = f[0];
  return out;
}

} // namespace

TEST(FrictionLimit, LoadingContactSlidesAtMuTimesFnPlusKcDelta)
{
  for (const auto &k : KERNELS) {
    LudingParams p;
    ReferenceLaw ref{p};
    const double delta = 0.5 * ref.dstar();
    const auto s = slide(p, k.fast, delta, delta);
    ASSERT_EQ(s.normal.branch, 1) << k.name;
    EXPECT_NEAR(s.normal.force, p.k1 * delta, 1e-9 * p.k1 * delta) << k.name;
    const double limit = MU * (p.k1 + p.kc) * delta;
    EXPECT_NEAR(s.tangential, limit, 1e-9 * limit) << k.name;
  }
}

TEST(FrictionLimit, LudingFnSlidesAtMuTimesFn)
{
  for (const auto &k : KERNELS) {
    LudingParams p;
    p.model = "luding/fn";
    ReferenceLaw ref{p};
    const double delta = 0.5 * ref.dstar();
    const auto s = slide(p, k.fast, delta, delta);
    ASSERT_EQ(s.normal.branch, 1) << k.name;
    const double limit = MU * p.k1 * delta;
    EXPECT_NEAR(s.tangential, limit, 1e-9 * limit) << k.name;
  }
}

// On the adhesive branch f_n = -kc delta: luding's limit is zero there, luding/fn's mu kc delta.
TEST(FrictionLimit, AdhesiveContactSlidesFreelyOnlyWithTheAdhesiveLimit)
{
  for (const auto &k : KERNELS) {
    for (const std::string model : {"luding", "luding/fn"}) {
      LudingParams p;
      p.model = model;
      ReferenceLaw ref{p};
      const double dm = 0.5 * ref.dstar();
      // the k2 line meets -kc delta at k2 delta0 / (k2 + kc); go halfway below it
      const double delta = 0.5 * ref.k2(dm) * ref.delta0(dm) / (ref.k2(dm) + p.kc);
      const auto s = slide(p, k.fast, dm, delta);
      ASSERT_EQ(s.normal.branch, 4) << k.name << " " << model;
      EXPECT_NEAR(s.normal.force, -p.kc * delta, 1e-9 * p.kc * delta) << k.name << " " << model;
      const double limit = model == "luding" ? 0.0 : MU * p.kc * delta;
      EXPECT_NEAR(s.tangential, limit, 1e-9 * MU * p.kc * delta) << k.name << " " << model;
    }
  }
}

// Without adhesion the two limits are the stock mu |f_n|.
TEST(FrictionLimit, WithoutAdhesionBothAreTheStockLimit)
{
  for (const std::string model : {"luding", "luding/fn"}) {
    LudingParams p;
    p.model = model;
    p.kc = 0.0;
    ReferenceLaw ref{p};
    const double delta = 0.3 * ref.dstar();
    const auto s = slide(p, true, delta, delta);
    const double limit = MU * p.k1 * delta;
    EXPECT_NEAR(s.tangential, limit, 1e-9 * limit) << model;
  }
}
