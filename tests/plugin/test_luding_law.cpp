// The luding normal law, branch by branch, against the closed forms of the design notes.
#include "two_spheres.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace splitbottom::test;

namespace {

constexpr double REL = 1e-10; // force comparisons: round-off of positions (1e-3 m) and forces

void expect_force(double expected, double actual, double scale)
{
  EXPECT_NEAR(expected, actual, REL * scale + 1e-15) << "expected " << expected;
}

} // namespace

TEST(LudingLaw, VirginLoadingFollowsK1)
{
  LudingParams p;
  ReferenceLaw ref{p};
  TwoSpheres s(p);
  for (int k = 1; k <= 10; k++) {
    const double delta = 0.05 * k * ref.dstar();
    const auto c = s.at(delta);
    expect_force(p.k1 * delta, c.force, p.k1 * ref.dstar());
    EXPECT_EQ(c.branch, 1);
    EXPECT_NEAR(c.dmax, delta, 1e-12 * delta);
  }
}

TEST(LudingLaw, UnloadAndReloadAlongK2AreReversible)
{
  LudingParams p;
  ReferenceLaw ref{p};
  TwoSpheres s(p);
  const double dm = 0.4 * ref.dstar();
  s.ramp(0.0, dm, 20);
  const double scale = p.k1 * dm;

  // partial unload, then reload: the same k2(dm) line both ways
  for (double x : {0.95, 0.9, 0.8, 0.85, 0.95}) {
    const auto c = s.at(x * dm);
    expect_force(ref.unloading(x * dm, dm), c.force, scale);
    EXPECT_EQ(c.branch, 2);
    EXPECT_NEAR(c.dmax, dm, 1e-12 * dm);
  }
  // back past dm: virgin loading again, and the history follows
  const auto c = s.at(1.1 * dm);
  expect_force(p.k1 * 1.1 * dm, c.force, scale);
  EXPECT_EQ(c.branch, 1);
  EXPECT_NEAR(c.dmax, 1.1 * dm, 1e-12 * dm);
  // the unloading stiffness grew with dm: compare slopes measured on two unloading lines
  const double f1 = s.at(1.05 * dm).force, f2 = s.at(1.0 * dm).force;
  EXPECT_NEAR((f1 - f2) / (0.05 * dm), ref.k2(1.1 * dm), 1e-6 * p.kp);
  EXPECT_GT(ref.k2(1.1 * dm), ref.k2(dm));
}

TEST(LudingLaw, LimitBranchIsReversibleWithKp)
{
  LudingParams p;
  ReferenceLaw ref{p};
  TwoSpheres s(p);
  const double ds = ref.dstar();
  s.ramp(0.0, 1.5 * ds, 30);
  const double scale = p.kp * ds;
  for (double x : {1.5, 1.3, 1.1, 1.4}) {
    const auto c = s.at(x * ds);
    expect_force(p.kp * (x * ds - p.phi_f * ref.a12()), c.force, scale);
    EXPECT_EQ(c.branch, 3);
  }
  // below delta*, unloading stays on the kp line through delta0 = phi_f a12
  const auto c = s.at(0.9 * ds);
  expect_force(p.kp * (0.9 * ds - p.phi_f * ref.a12()), c.force, scale);
  EXPECT_EQ(c.branch, 2);
  // the limit and loading branches meet at delta*
  EXPECT_NEAR(p.kp * (ds - p.phi_f * ref.a12()), p.k1 * ds, 1e-12 * p.k1 * ds);
}

TEST(LudingLaw, AdhesiveBranchThenReloadAndSeparate)
{
  LudingParams p;
  ReferenceLaw ref{p};
  TwoSpheres s(p);
  const double dm = 0.8 * ref.dstar();
  s.ramp(0.0, dm, 40);
  const double scale = p.k1 * dm;

  // the pull-off point of this contact
  const double dmin = (ref.k2(dm) - p.k1) / (ref.k2(dm) + p.kc) * dm;
  auto c = s.at(1.01 * dmin);
  EXPECT_EQ(c.branch, 2);
  EXPECT_NEAR(c.pulloff, ref.pulloff(dm), 1e-10 * scale);
  EXPECT_NEAR(c.pulloff, -p.kc * dmin, 1e-10 * scale);

  // unload below it: f = -kc delta, and the k2 line through (delta, -kc delta) defines the new dm
  const double delta = 0.5 * dmin;
  c = s.ramp(1.01 * dmin, delta, 10);
  expect_force(-p.kc * delta, c.force, scale);
  EXPECT_EQ(c.branch, 4);
  const double dnew = c.dmax;
  EXPECT_LT(dnew, dm);
  EXPECT_NEAR(ref.unloading(delta, dnew), -p.kc * delta, 1e-9 * scale);

  // reload: along the new k2(dnew) line, rejoining virgin loading at dnew
  for (double x : {0.3, 0.6, 0.9}) {
    const double d = delta + x * (dnew - delta);
    c = s.at(d);
    expect_force(ref.unloading(d, dnew), c.force, scale);
    EXPECT_EQ(c.branch, 2);
  }
  c = s.at(1.05 * dnew);
  expect_force(p.k1 * 1.05 * dnew, c.force, scale);
  EXPECT_EQ(c.branch, 1);

  // separate: the contact ends and its history resets; touching again is virgin loading
  c = s.at(-0.1 * dm);
  EXPECT_EQ(c.branch, 0);
  EXPECT_NEAR(c.force, 0.0, 1e-15);
  c = s.at(0.1 * dm);
  expect_force(p.k1 * 0.1 * dm, c.force, scale);
  EXPECT_EQ(c.branch, 1);
  EXPECT_NEAR(c.dmax, 0.1 * dm, 1e-12 * dm);
}

TEST(LudingLaw, AdhesiveHistoryDoesNotDependOnStepSize)
{
  LudingParams p;
  ReferenceLaw ref{p};
  const double dm = 0.8 * ref.dstar();
  const double dmin = (ref.k2(dm) - p.k1) / (ref.k2(dm) + p.kc) * dm;
  const double target = 0.5 * dmin; // deep on the adhesive branch
  auto run = [&](int nsteps) {
    TwoSpheres s(p);
    s.ramp(0.0, dm, 40);
    return s.ramp(dm, target, nsteps);
  };
  const auto coarse = run(3), fine = run(300);
  EXPECT_EQ(coarse.branch, 4);
  EXPECT_EQ(fine.branch, 4);
  EXPECT_NEAR(coarse.dmax, fine.dmax, 1e-12 * dm);
  EXPECT_NEAR(coarse.force, fine.force, 1e-10 * p.k1 * dm);
  // the lagged update dm = (k2 + kc)/(k2 - k1) delta, iterated from the old k2, differs visibly
  const double k2old = ref.k2(dm);
  const double lagged = (k2old + p.kc) / (k2old - p.k1) * target;
  EXPECT_GT(std::fabs(lagged - fine.dmax), 1e-3 * dm);
}

TEST(LudingLaw, UnequalRadiiUseTheReducedRadius)
{
  LudingParams p;
  p.a2 = 0.55e-3;
  ReferenceLaw ref{p};
  EXPECT_NEAR(ref.a12(), 2.0 * 1.1e-3 * 0.55e-3 / 1.65e-3, 1e-18);
  TwoSpheres s(p);
  const double ds = ref.dstar();
  auto c = s.ramp(0.0, 0.98 * ds, 40);
  EXPECT_EQ(c.branch, 1);
  c = s.at(1.2 * ds);
  EXPECT_EQ(c.branch, 3);
  expect_force(p.kp * (1.2 * ds - p.phi_f * ref.a12()), c.force, p.kp * ds);
}

TEST(LudingLaw, WithoutAdhesionForceVanishesBelowDelta0)
{
  LudingParams p;
  p.kc = 0.0;
  ReferenceLaw ref{p};
  TwoSpheres s(p);
  const double dm = 0.8 * ref.dstar();
  s.ramp(0.0, dm, 40);
  const double d0 = ref.delta0(dm);
  auto c = s.at(0.5 * d0);
  EXPECT_NEAR(c.force, 0.0, 1e-15);
  EXPECT_EQ(c.branch, 4);
  EXPECT_NEAR(c.pulloff, 0.0, 1e-18);
  // the plastic overlap shrank to the current one: reloading starts from there with no force
  EXPECT_NEAR(ref.delta0(c.dmax), 0.5 * d0, 1e-9 * d0);
  c = s.at(0.5 * d0 + 0.1 * (dm - d0));
  EXPECT_GT(c.force, 0.0);
  EXPECT_NEAR(c.force, ref.unloading(0.5 * d0 + 0.1 * (dm - d0), c.dmax), 1e-10 * p.k1 * dm);
}
