/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Stateless arithmetic of the luding normal law, without LAMMPS includes:
   the one home of its closed forms, shared by the sub model
   (gran_sub_mod_normal_luding.cpp), the specialised pair kernel and the
   post-run analysis.
------------------------------------------------------------------------- */

#ifndef GRAN_SUB_MOD_NORMAL_LUDING_KERNEL_H
#define GRAN_SUB_MOD_NORMAL_LUDING_KERNEL_H

#include <cmath>

namespace LAMMPS_NS {
namespace Granular_NS {

  /* ----------------------------------------------------------------------
     Luding's adhesive elasto-plastic normal contact law
     (S. Luding, Granular Matter 10, 235 (2008)), with the self-consistent
     update of the history on the adhesive branch.

     The arithmetic lives in LudingLaw so that any specialised kernel
     evaluates exactly the same equations as the generic sub model.
  ------------------------------------------------------------------------- */

  struct LudingLaw {
    enum Branch { NONE = 0, LOADING = 1, UNLOADING = 2, LIMIT = 3, ADHESIVE = 4 };

    struct State {
      double force;    // elastic-plastic-adhesive normal force (> 0 repulsive)
      double dmax;     // updated maximum overlap (the history)
      int branch;      // which part of the law applies
    };

    // min() of two overlaps that are never NaN: std::fmin's NaN rule makes it a library call
    static double least(double a, double b) { return a < b ? a : b; }

    // relative band (of k2 delta) within which a force on the k2 line counts as on the adhesive one
    static constexpr double ADHESIVE_TOLERANCE = 1.0e-10;

    double k1, kp, kc, phi_f;
    // Coulomb limit from the adhesive limit, mu |f_n + kc delta| (Luding 2008); else mu |f_n|
    bool friction_from_adhesive_limit = true;

    // the normal force that bounds friction, given the total normal force (damping included)
    double friction_normal_force(double fn_total, double delta) const
    {
      return std::fabs(friction_from_adhesive_limit ? fn_total + kc * delta : fn_total);
    }

    // delta* / a12 = kp / (kp - k1) phi_f, and delta* = that a12: overlap at which k2 reaches kp
    double plastic_fraction() const { return kp / (kp - k1) * phi_f; }
    double plastic_limit(double a12) const { return plastic_fraction() * a12; }

    // k2(dm) = k1 + (kp - k1) min(dm, delta*) / delta*
    double k2(double dmax, double dstar) const
    {
      return k1 + (kp - k1) * least(dmax, dstar) / dstar;
    }

    // pull-off force -kc delta_min, delta_min = (k2 - k1) min(dm, delta*) / (k2 + kc)
    double pulloff_force(double dmax, double a12) const
    {
      const double dstar = plastic_limit(a12);
      const double k2m = k2(dmax, dstar);
      return -kc * (k2m - k1) * least(dmax, dstar) / (k2m + kc);
    }

    State evaluate(double delta, double dmax, double a12) const
    {
      return evaluate(delta, dmax, a12, plastic_limit(a12));
    }

    // the same, with delta* = plastic_limit(a12) given (a kernel that keeps plastic_fraction())
    State evaluate(double delta, double dmax, double a12, double dstar) const
    {
      if (delta >= dmax) dmax = delta;

      // limit branch: f = kp (delta - phi_f a12), reversible
      if (delta >= dstar) return {kp * (delta - phi_f * a12), dmax, LIMIT};

      // virgin loading: f = k1 delta
      if (delta >= dmax) return {k1 * delta, dmax, LOADING};

      // un-/reloading: f = k2 (delta - delta0), delta0 = (1 - k1/k2) min(dm, delta*)
      const double dm = least(dmax, dstar);
      const double k2m = k1 + (kp - k1) * dm / dstar;
      const double fhys = k2m * (delta - (1.0 - k1 / k2m) * dm);
      // a contact left on the adhesive line by the previous step stays adhesive despite round-off
      if (fhys + kc * delta > ADHESIVE_TOLERANCE * k2m * delta) return {fhys, dmax, UNLOADING};

      // adhesive branch: f = -kc delta, and dm lowered so that the k2(dm) line passes through
      // (delta, -kc delta). With c = (kp - k1)/delta* the condition
      //   (k1 + c dm) delta - c dm^2 = -kc delta
      // has the positive root below; its lagged form dm = (k2_old + kc)/(k2_old - k1) delta
      // would make the result depend on the step size.
      const double c = (kp - k1) / dstar;
      const double dnew = 0.5 * delta + std::sqrt(0.25 * delta * delta + (k1 + kc) * delta / c);
      return {-kc * delta, dnew, ADHESIVE};
    }
  };

  /* ----------------------------------------------------------------------
     collision time of a linear spring k on a pair of reduced mass m_eff with
     viscous damping eta: t_c = pi / sqrt(k / m_eff - (eta / (2 m_eff))^2),
     bounded by the undamped value when overdamped
  ------------------------------------------------------------------------- */

  inline double luding_collision_time(double k, double meff, double eta)
  {
    double omega2 = k / meff - 0.25 * eta * eta / (meff * meff);
    if (omega2 <= 0.0) omega2 = k / meff;
    return M_PI / std::sqrt(omega2);
  }

}    // namespace Granular_NS
}    // namespace LAMMPS_NS

#endif /* GRAN_SUB_MOD_NORMAL_LUDING_KERNEL_H */
