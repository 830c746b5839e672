/* ----------------------------------------------------------------------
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
   Luding's adhesive elasto-plastic normal contact (sub model "luding")

   pair_coeff * * luding k1 eta_n0 kp kc phi_f ...
   pair_coeff * * luding/fn k1 eta_n0 kp kc phi_f ...  (friction limit mu |f_n|)

   History: one value per contact, the maximum overlap dm. It is a scalar,
   so it keeps its sign when a contact moves between owners.
   svector: branch, dm, current pull-off force.
------------------------------------------------------------------------- */

#include "gran_sub_mod_normal_luding.h"

#include "citeme.h"
#include "error.h"
#include "gran_sub_mod_damping.h"
#include "granular_model.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;

static const char cite_luding[] =
    "Luding adhesive elasto-plastic contact model: doi:10.1007/s10035-008-0099-x\n\n"
    "@Article{luding2008,\n"
    " author =  {Luding, Stefan},\n"
    " title =   {Cohesive, frictional powders: contact models for tension},\n"
    " journal = {Granular Matter},\n"
    " year =    {2008},\n"
    " volume =  {10},\n"
    " pages =   {235--246},\n"
    "}\n\n";

// kp must exceed k1 by this fraction, otherwise delta* = kp/(kp-k1) phi_f a12 is unbounded
static constexpr double MIN_PLASTIC_CONTRAST = 1.0e-8;

/* ---------------------------------------------------------------------- */

GranSubModNormalLuding::GranSubModNormalLuding(GranularModel *gm, LAMMPS *lmp) :
    GranSubModNormal(gm, lmp)
{
  num_coeffs = 5;
  size_history = 1;
  nsvector = 3;

  // dm is a magnitude: copy it unchanged when the partner atom takes over the contact
  nondefault_history_transfer = 1;
  transfer_history_factor = new double[size_history];
  transfer_history_factor[0] = 1.0;

  if (lmp->citeme) lmp->citeme->add(cite_luding);
}

/* ---------------------------------------------------------------------- */

void GranSubModNormalLuding::coeffs_to_local()
{
  law.k1 = coeffs[0];
  damp = coeffs[1];
  law.kp = coeffs[2];
  law.kc = coeffs[3];
  law.phi_f = coeffs[4];

  // negated comparisons so that NaN is rejected too
  if (!(law.k1 > 0.0))
    error->all(FLERR, "Illegal luding normal model: loading stiffness k1 = {} must be > 0", law.k1);
  if (!(damp >= 0.0))
    error->all(FLERR, "Illegal luding normal model: damping eta_n0 = {} must be >= 0", damp);
  if (!(law.kp > law.k1 * (1.0 + MIN_PLASTIC_CONTRAST)))
    error->all(FLERR,
               "Illegal luding normal model: limit stiffness kp = {} must be larger than "
               "k1 = {} (kp = k1 makes the plastic limit overlap infinite)",
               law.kp, law.k1);
  if (!(law.kc >= 0.0))
    error->all(FLERR, "Illegal luding normal model: adhesion stiffness kc = {} must be >= 0",
               law.kc);
  if (!(law.phi_f > 0.0 && law.phi_f <= 1.0))
    error->all(FLERR, "Illegal luding normal model: plastic fraction phi_f = {} must be in (0,1]",
               law.phi_f);
  if (!std::isfinite(law.k1 + law.kp + law.kc + damp))
    error->all(FLERR, "Illegal luding normal model: coefficients must be finite");

  cohesive_flag = (law.kc > 0.0) ? 1 : 0;
}

/* ---------------------------------------------------------------------- */

void GranSubModNormalLuding::init()
{
  // coeff_restitution damping assumes a Hertzian contact for every normal model but hooke
  if (gm->damping_model && gm->damping_model->name == "coeff_restitution")
    error->all(FLERR,
               "Luding normal model cannot use damping coeff_restitution (it assumes a Hertzian "
               "contact); use damping velocity or mass_velocity");
}

/* ---------------------------------------------------------------------- */

double GranSubModNormalLuding::calculate_forces()
{
  // a12 = 2 a1 a2 / (a1 + a2) = 2 Reff; for a flat wall Reff = a_i, so a12 = 2 a_i
  const double a12 = 2.0 * gm->Reff;
  double *history = &gm->history[history_index];

  const LudingLaw::State s = law.evaluate(gm->delta, history[0], a12);
  if (gm->history_update) history[0] = s.dmax;

  if (gm->calculate_svector) {
    gm->svector[index_svector] = s.branch;
    gm->svector[index_svector + 1] = s.dmax;
    gm->svector[index_svector + 2] = law.pulloff_force(s.dmax, a12);
  }

  return s.force;
}

/* ----------------------------------------------------------------------
   Coulomb limit mu |f_n + kc delta|, Luding (2008): measured from the
   adhesive limit, so that contacts under tension still carry friction.
   luding/fn uses mu |f_n|; both reduce to the stock |f_n| for kc = 0.
------------------------------------------------------------------------- */

void GranSubModNormalLuding::set_fncrit()
{
  Fncrit = law.friction_normal_force(gm->Fntot, gm->delta);
}

/* ---------------------------------------------------------------------- */

GranSubModNormalLudingFn::GranSubModNormalLudingFn(GranularModel *gm, LAMMPS *lmp) :
    GranSubModNormalLuding(gm, lmp)
{
  law.friction_from_adhesive_limit = false;
}
