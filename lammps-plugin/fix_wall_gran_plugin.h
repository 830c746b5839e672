/* -*- c++ -*- ----------------------------------------------------------
   Split-bottom project: fix wall/gran and wall/gran/region that explain
   why the plugin's normal models are not available for walls;
   wall/gran/region on a dynamic group.
   GPL-2.0, as LAMMPS.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_WALL_GRAN_PLUGIN_H
#define LMP_FIX_WALL_GRAN_PLUGIN_H

#include "fix_wall_gran.h"
#include "fix_wall_gran_region.h"

namespace LAMMPS_NS {

// Registered under the built-in names. The built-in classes build their GranularModel and size
// their per-atom history in the constructor, from the stock table of sub models, so a plugin model
// cannot be swapped in afterwards. Without these classes LAMMPS would answer "Illegal model type
// luding". wall/gran/region also accepts a dynamic group (the grains near the wall) when the
// group's region contains every point within reach of the wall.
class FixWallGranPlugin : public FixWallGran {
 public:
  FixWallGranPlugin(class LAMMPS *, int, char **);
};

class FixWallGranRegionPlugin : public FixWallGranRegion {
 public:
  FixWallGranRegionPlugin(class LAMMPS *, int, char **);
};

}    // namespace LAMMPS_NS

#endif
