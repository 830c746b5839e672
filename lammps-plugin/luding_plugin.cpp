/* ----------------------------------------------------------------------
   Split-bottom project: plugin entry point.
   Makes the "luding" normal sub model available to pair_style granular by
   registering pair and fix styles under the built-in names, and the
   luding/collision_time command.
   GPL-2.0, as LAMMPS.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "fix_sector_periodic.h"
#include "fix_wall_gran_plugin.h"
#include "luding_collision_time.h"
#include "pair_granular_plugin.h"
#include "version.h"

using namespace LAMMPS_NS;

static Pair *pair_granular_creator(LAMMPS *lmp)
{
  return new PairGranularPlugin(lmp);
}

static Command *collision_time_creator(LAMMPS *lmp)
{
  return new LudingCollisionTime(lmp);
}

static Fix *fix_wall_gran_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new FixWallGranPlugin(lmp, narg, arg);
}

static Fix *fix_sector_periodic_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new FixSectorPeriodic(lmp, narg, arg);
}

static Fix *fix_wall_gran_region_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new FixWallGranRegionPlugin(lmp, narg, arg);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.handle = handle;
  plugin.author = "splitbottom project";

  plugin.style = "pair";
  plugin.name = "granular";
  plugin.info = "pair granular with the luding normal sub model v0.1";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_granular_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "wall/gran";
  plugin.info = "fix wall/gran, rejecting plugin normal models with advice v0.1";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_wall_gran_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "wall/gran/region";
  plugin.info = "fix wall/gran/region, rejecting plugin normal models with advice v0.1";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_wall_gran_region_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "sector/periodic";
  plugin.info =
      "angular periodic boundaries: the sector 2 pi / N about z, faces glued by rotation v0.1";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_sector_periodic_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "command";
  plugin.name = "luding/collision_time";
  plugin.info = "collision time of the luding law's stiffest branch, for the time step v0.1";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &collision_time_creator;
  (*register_plugin)(&plugin, lmp);
}
