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

#ifdef GRAN_SUB_MOD_CLASS
// clang-format off
GranSubModStyle(luding,GranSubModNormalLuding,NORMAL);
GranSubModStyle(luding/fn,GranSubModNormalLudingFn,NORMAL);
// clang-format on
#else

#ifndef GRAN_SUB_MOD_NORMAL_LUDING_H
#define GRAN_SUB_MOD_NORMAL_LUDING_H

#include "gran_sub_mod_normal.h"
#include "gran_sub_mod_normal_luding_kernel.h"

namespace LAMMPS_NS {
namespace Granular_NS {

  /* ---------------------------------------------------------------------- */

  class GranSubModNormalLuding : public GranSubModNormal {
   public:
    GranSubModNormalLuding(class GranularModel *, class LAMMPS *);
    void coeffs_to_local() override;
    void init() override;
    double calculate_forces() override;
    void set_fncrit() override;

    const LudingLaw &get_law() const { return law; }

   protected:
    LudingLaw law;
  };

  /* ----------------------------------------------------------------------
     The same law with the Coulomb limit mu |f_n| of the other normal models
     (as MercuryDPM): cohesion then does not delay sliding.
  ------------------------------------------------------------------------- */

  class GranSubModNormalLudingFn : public GranSubModNormalLuding {
   public:
    GranSubModNormalLudingFn(class GranularModel *, class LAMMPS *);
  };

}    // namespace Granular_NS
}    // namespace LAMMPS_NS

#endif /* GRAN_SUB_MOD_NORMAL_LUDING_H */
#endif /* GRAN_SUB_MOD_CLASS */
