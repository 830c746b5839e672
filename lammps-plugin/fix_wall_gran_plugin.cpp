/* ----------------------------------------------------------------------
   Split-bottom project: fix wall/gran and wall/gran/region that explain
   why the plugin's normal models are not available for walls.
   GPL-2.0, as LAMMPS.
------------------------------------------------------------------------- */

#include "fix_wall_gran_plugin.h"

#include "error.h"
#include "granular_model_plugin.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace Granular_NS;

// runs before the base constructor parses the arguments
static char **reject_plugin_models(LAMMPS *lmp, int narg, char **arg)
{
  if (narg > 4 && strcmp(arg[3], "granular") == 0 && GranularModelPlugin::provides(arg[4], NORMAL))
    lmp->error->all(FLERR,
                    "Fix {} does not support the plugin normal model '{}': use a built-in model "
                    "for a smooth wall (for example 'granular hooke k1 eta_n0 damping velocity "
                    "tangential linear_history kt xgammat mu'), or build the wall from frozen or "
                    "moving particles so that pair granular applies '{}' to wall contacts",
                    arg[2], arg[4], arg[4]);
  return arg;
}

FixWallGranPlugin::FixWallGranPlugin(LAMMPS *lmp, int narg, char **arg) :
    FixWallGran(lmp, narg, reject_plugin_models(lmp, narg, arg))
{
}

FixWallGranRegionPlugin::FixWallGranRegionPlugin(LAMMPS *lmp, int narg, char **arg) :
    FixWallGranRegion(lmp, narg, reject_plugin_models(lmp, narg, arg))
{
  // A dynamic group of the grains near the wall (the split-bottom deck's) saves the distance test
  // for all others. The per-atom wall history is kept for every atom and cleared when a contact
  // ends inside the group; an atom touching the wall lies in the region that defines the group,
  // so it cannot leave it while in contact, and one that enters is not in contact yet.
  dynamic_group_allow = 1;
}
