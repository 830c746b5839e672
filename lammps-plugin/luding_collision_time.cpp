/* ----------------------------------------------------------------------
   Split-bottom project: the luding/collision_time command.
   GPL-2.0, as LAMMPS.
------------------------------------------------------------------------- */

#include "luding_collision_time.h"

#include "error.h"
#include "force.h"
#include "input.h"
#include "pair_granular_plugin.h"
#include "variable.h"

#include <cmath>
#include <string>

using namespace LAMMPS_NS;

void LudingCollisionTime::command(int narg, char **arg)
{
  if (narg < 1) utils::missing_cmd_args(FLERR, "luding/collision_time", error);
  const std::string name = arg[0];
  double mass = 0.0;    // 0: the lightest atom present
  std::string kname;
  for (int iarg = 1; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg)
      utils::missing_cmd_args(FLERR, std::string("luding/collision_time ") + arg[iarg], error);
    const std::string key = arg[iarg];
    if (key == "mass") {
      mass = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(mass > 0.0))
        error->all(FLERR, "luding/collision_time: mass = {} must be > 0", arg[iarg + 1]);
    } else if (key == "stiffness") {
      kname = arg[iarg + 1];
    } else {
      error->all(FLERR, "luding/collision_time: unknown keyword {}", key);
    }
  }

  auto pair = dynamic_cast<PairGranularPlugin *>(force->pair_match("granular", 1));
  if (!pair)
    error->all(FLERR, "luding/collision_time needs pair_style granular of the luding plugin");
  if (mass == 0.0) {
    mass = pair->lightest_mass();
    if (!std::isfinite(mass) || mass <= 0.0)
      error->all(FLERR, "luding/collision_time: no atoms with a mass; give mass M");
  }
  double kmax = 0.0;
  const double tc = pair->collision_time(0.5 * mass, kmax);
  if (!std::isfinite(tc))
    error->all(FLERR, "luding/collision_time: no pair coefficients with the luding normal model");

  set_internal(name, tc);
  if (!kname.empty()) set_internal(kname, kmax);
}

/* ----------------------------------------------------------------------
   internal variables keep the double exactly, as v_NAME in formulas.
   An existing one is set directly: the variable command of 4Feb2025 does
   not update an internal variable that exists already.
------------------------------------------------------------------------- */

void LudingCollisionTime::set_internal(const std::string &name, double value)
{
  const int ivar = input->variable->find(name.c_str());
  if (ivar < 0) {
    input->one(fmt::format("variable {} internal {:.17g}", name, value));
  } else if (input->variable->internalstyle(ivar)) {
    input->variable->internal_set(ivar, value);
  } else {
    error->all(FLERR, "luding/collision_time: variable {} exists and is not internal-style", name);
  }
}
