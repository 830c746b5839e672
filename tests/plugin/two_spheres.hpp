// Two spheres on the x axis driven along a prescribed overlap path.
//
// Sphere 1 sits at the origin, sphere 2 is placed at x = a1 + a2 - delta before each step; no
// integrator runs, so velocities stay zero (no damping, no tangential motion) and each step
// evaluates the normal law at the given overlap, updating its history as in a real run.
#pragma once

#include "lammps_session.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace splitbottom::test {

inline std::string num(double x)
{
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

struct LudingParams {
  double k1 = 100.0;  // N/m
  double eta = 0.002; // kg/s
  double kp = 110.0;  // N/m
  double kc = 50.0;   // N/m
  double phi_f = 0.05;
  double a1 = 1.1e-3;           // m
  double a2 = 1.1e-3;           // m
  std::string model = "luding"; // or luding/fn: friction limit mu |f_n|

  std::string coeffs() const
  {
    return model + " " + num(k1) + " " + num(eta) + " " + num(kp) + " " + num(kc) + " " +
           num(phi_f);
  }
};

// The law as written in the design notes, as an independent oracle for the tests.
struct ReferenceLaw {
  LudingParams p;
  double a12() const { return 2.0 * p.a1 * p.a2 / (p.a1 + p.a2); }
  double dstar() const { return p.kp / (p.kp - p.k1) * p.phi_f * a12(); }
  double k2(double dm) const { return p.k1 + (p.kp - p.k1) * std::min(dm, dstar()) / dstar(); }
  double delta0(double dm) const { return (1.0 - p.k1 / k2(dm)) * std::min(dm, dstar()); }
  double unloading(double delta, double dm) const { return k2(dm) * (delta - delta0(dm)); }
  double pulloff(double dm) const
  {
    return -p.kc * (k2(dm) - p.k1) / (k2(dm) + p.kc) * std::min(dm, dstar());
  }
};

struct ContactSample {
  double force = 0.0; // normal force on sphere 2 along +x (repulsive > 0), N
  int branch = 0;     // 0 none, 1 loading, 2 un/reloading, 3 limit, 4 adhesive
  double dmax = 0.0;  // history: maximum overlap, m
  double pulloff = 0.0;
};

class TwoSpheres {
 public:
  // the rest of a pair_coeff line: damping and tangential model
  static constexpr const char *TAIL = "damping velocity tangential linear_history 28.57 0.25 0.01";

  // `pair_coeffs` replaces the default "pair_coeff * * <p> ..." line when given
  explicit TwoSpheres(const LudingParams &p, const std::string &pair_coeffs = "") : p_(p)
  {
    lmp_.command("plugin load " SPLITBOTTOM_PLUGIN_PATH);
    lmp_.commands(
        "units si\n"
        "atom_style sphere\n"
        "atom_modify map array\n"
        "boundary f f f\n"
        "comm_modify vel yes\n"
        "region box block -0.01 0.01 -0.01 0.01 -0.01 0.01\n"
        "create_box 2 box\n"
        "create_atoms 1 single 0 0 0\n"
        "create_atoms 2 single " +
        num(p.a1 + p.a2 + 1e-4) +
        " 0 0\n"
        "set atom 1 diameter " +
        num(2 * p.a1) +
        " density 2000\n"
        "set atom 2 diameter " +
        num(2 * p.a2) +
        " density 2000\n"
        "velocity all set 0 0 0\n"
        "pair_style granular\n" +
        (pair_coeffs.empty() ? "pair_coeff * * " + p.coeffs() + " " + TAIL + "\n" : pair_coeffs) +
        "neighbor 0.002 bin\n"
        "neigh_modify every 1 delay 0 check yes\n"
        "compute pl all pair/local p13 p14 p15\n"
        "timestep 1e-6\n"
        "thermo 0\n"
        "run 0\n");
  }

  ContactSample at(double delta)
  {
    lmp_.command("set atom 2 x " + num(p_.a1 + p_.a2 - delta));
    lmp_.command("run 1 pre no post no");
    ContactSample s;
    s.force = lmp_.gather3("f")[1][0];
    for (const auto &row : lmp_.local_rows("pl", 3)) {
      if (row[0] > 0.0) {
        s.branch = static_cast<int>(row[0]);
        s.dmax = row[1];
        s.pulloff = row[2];
      }
    }
    return s;
  }

  // walks from the current overlap to `to` in n equal steps and returns the last sample
  ContactSample ramp(double from, double to, int n)
  {
    ContactSample s;
    for (int k = 1; k <= n; k++) s = at(from + (to - from) * k / n);
    return s;
  }

  LammpsSession &lmp() { return lmp_; }

 private:
  LudingParams p_;
  LammpsSession lmp_;
};

} // namespace splitbottom::test
