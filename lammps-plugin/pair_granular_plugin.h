/* -*- c++ -*- ----------------------------------------------------------
   Split-bottom project: pair_style granular with the plugin's sub models.
   GPL-2.0, as LAMMPS.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_GRANULAR_PLUGIN_H
#define LMP_PAIR_GRANULAR_PLUGIN_H

#include "gran_sub_mod_normal_luding.h"
#include "pair_granular.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

/* ----------------------------------------------------------------------
   Registered by the plugin under the name "granular", replacing the
   built-in style. Decks without plugin sub models run exactly as with the
   built-in style: every override falls through to PairGranular for them.

   PairGranular hard-codes "new GranularModel" in coeff(), init_one() and
   read_restart(), and keeps cutoff_type, cutoff_global and heat_flag
   private. So the base class parses and mixes a built-in stand-in
   (hooke k1 eta_n0) in place of each plugin model, which keeps its own
   bookkeeping correct, and the real model is then swapped into the public
   models_list. LAMMPS internals relied on (4Feb2025): the layout of
   PairGranular and GranularModel, the protected sub model table of
   GranularModel, and the restart layout of PairGranular::write_restart().
------------------------------------------------------------------------- */

class PairGranularPlugin : public PairGranular {
 public:
  PairGranularPlugin(class LAMMPS *);
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;

  // Collision time of the stiffest branch over the type pairs with a luding normal model, for a
  // pair of reduced mass meff; kmax receives that branch's stiffness. Infinite without a luding
  // model. Shared by the stability report and the luding/collision_time command.
  double collision_time(double meff, double &kmax) const;
  double lightest_mass() const;    // of the atoms present, over all ranks (inf without atoms)

 protected:
  double cutoff_global_setting;    // copy of the private cutoff_global, for restarts
  double reported_dt;              // time step of the last stability report

  // Specialised kernel for the split-bottom combination: luding normal, damping velocity,
  // tangential linear_history, nothing else. Same arithmetic and history layout as the generic
  // path; chosen per run when every type pair uses that combination ("pair_style granular
  // fast no" keeps the generic path).
  struct FastCoeffs {
    Granular_NS::LudingLaw law;
    double plastic_fraction;    // law.plastic_fraction(), kept: a division less per contact
    double damp, kt, xt, mu;
    int limit_damping, normal_index, tangential_index;
    int tangential_history;    // 1: linear_history (spring), 0: linear_nohistory (viscous)
  };
  int fast_allowed;                       // user setting
  int fast_state;                         // -1: not yet decided for this run, 0: generic, 1: fast
  std::vector<FastCoeffs> fast_coeffs;    // per type pair, (ntypes+1)^2
  // scratch: the touching neighbours of one atom, with the separation pass 1 found for each
  struct FastTouch {
    double dx[3], rsq;
    int jj;
  };
  std::vector<FastTouch> fast_touching;
  // per-atom copies the kernel works on: what the overlap test reads, and what a contact reads
  // (velocities) and writes (force, torque), each packed in one struct
  struct alignas(32) FastGeometry {
    double x[3], radius;
  };
  struct alignas(32) FastMotion {
    double v[3], omega[3], f[3], torque[3];
  };
  std::vector<FastGeometry> fast_geometry;
  std::vector<FastMotion> fast_motion;

  bool setup_fast_path();
  void compute_fast(int, int);

  Granular_NS::GranularModel *make_standin(Granular_NS::GranularModel *);
  void report_stability();
};

}    // namespace LAMMPS_NS

#endif
