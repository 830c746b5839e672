/* -*- c++ -*- ----------------------------------------------------------
   Split-bottom project: the luding/collision_time command.
   GPL-2.0, as LAMMPS.
------------------------------------------------------------------------- */

#ifndef LMP_LUDING_COLLISION_TIME_H
#define LMP_LUDING_COLLISION_TIME_H

#include "command.h"

#include <string>

namespace LAMMPS_NS {

/* ----------------------------------------------------------------------
   luding/collision_time NAME [mass M] [stiffness KNAME]

   Sets the internal-style variable NAME to the collision time [s] of the
   stiffest branch of the luding pair coefficients (the one the time-step
   report of pair granular uses), for a pair of two grains of mass M [kg]
   (default: the lightest atom present), and KNAME to that branch's
   stiffness [N/m]. So that a deck derives its time step from the law the
   plugin applies, not from a copy of its formula.
------------------------------------------------------------------------- */

class LudingCollisionTime : public Command {
 public:
  LudingCollisionTime(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  void set_internal(const std::string &, double);
};

}    // namespace LAMMPS_NS

#endif
