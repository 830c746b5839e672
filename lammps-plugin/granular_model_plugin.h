/* -*- c++ -*- ----------------------------------------------------------
   Split-bottom project: granular sub models provided by a plugin.
   GPL-2.0, as LAMMPS.
------------------------------------------------------------------------- */

#ifndef LMP_GRANULAR_MODEL_PLUGIN_H
#define LMP_GRANULAR_MODEL_PLUGIN_H

#include "granular_model.h"

#include <string>

namespace LAMMPS_NS {
namespace Granular_NS {

  /* ----------------------------------------------------------------------
     A GranularModel whose sub model table also holds the plugin's models.

     LAMMPS builds the table of sub models per GranularModel instance from
     the style headers compiled into it, and every construction by name
     (add_sub_model, construct_sub_model, mix_coeffs, read_restart) looks it
     up there. Extending the (protected) table in the constructor therefore
     makes the plugin's models usable everywhere a model is built by name.
  ------------------------------------------------------------------------- */

  class GranularModelPlugin : public GranularModel {
   public:
    GranularModelPlugin(class LAMMPS *);

    // true if the sub model of this name and type comes from the plugin
    static bool provides(const std::string &name, SubModelType type);

    // true if any of the sub models of a model comes from the plugin
    static bool uses_plugin_models(const GranularModel *);
  };

}    // namespace Granular_NS
}    // namespace LAMMPS_NS

#endif
