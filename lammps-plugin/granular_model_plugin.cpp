/* ----------------------------------------------------------------------
   Split-bottom project: granular sub models provided by a plugin.
   GPL-2.0, as LAMMPS.
------------------------------------------------------------------------- */

#include "granular_model_plugin.h"

#include "gran_sub_mod.h"
#include "gran_sub_mod_normal_luding.h"

using namespace LAMMPS_NS;
using namespace Granular_NS;

namespace {
template <typename T> GranSubMod *creator(GranularModel *gm, LAMMPS *lmp)
{
  return new T(gm, lmp);
}

struct PluginSubModel {
  const char *name;
  GranSubMod *(*create)(GranularModel *, LAMMPS *);
  SubModelType type;
};

// the sub models this plugin adds to pair granular
const PluginSubModel plugin_sub_models[] = {
    {"luding", &creator<GranSubModNormalLuding>, NORMAL},
    {"luding/fn", &creator<GranSubModNormalLudingFn>, NORMAL},
};
}    // namespace

/* ---------------------------------------------------------------------- */

GranularModelPlugin::GranularModelPlugin(LAMMPS *lmp) : GranularModel(lmp)
{
  const int nextra = sizeof(plugin_sub_models) / sizeof(plugin_sub_models[0]);
  const int ntotal = nclass + nextra;

  auto classes = new GranSubModCreator[ntotal];
  auto names = new char *[ntotal];
  auto types = new int[ntotal];
  for (int i = 0; i < nclass; i++) {
    classes[i] = gran_sub_mod_class[i];
    names[i] = gran_sub_mod_names[i];
    types[i] = gran_sub_mod_types[i];
  }
  for (int i = 0; i < nextra; i++) {
    classes[nclass + i] = plugin_sub_models[i].create;
    names[nclass + i] = const_cast<char *>(plugin_sub_models[i].name);
    types[nclass + i] = plugin_sub_models[i].type;
  }

  // the base destructor deletes these arrays (not the names, which are literals)
  delete[] gran_sub_mod_class;
  delete[] gran_sub_mod_names;
  delete[] gran_sub_mod_types;
  gran_sub_mod_class = classes;
  gran_sub_mod_names = names;
  gran_sub_mod_types = types;
  nclass = ntotal;
}

/* ---------------------------------------------------------------------- */

bool GranularModelPlugin::provides(const std::string &name, SubModelType type)
{
  for (const auto &m : plugin_sub_models)
    if (m.type == type && name == m.name) return true;
  return false;
}

/* ---------------------------------------------------------------------- */

bool GranularModelPlugin::uses_plugin_models(const GranularModel *model)
{
  for (int i = 0; i < NSUBMODELS; i++) {
    const GranSubMod *sub = model->sub_models[i];
    if (sub && provides(sub->name, static_cast<SubModelType>(i))) return true;
  }
  return false;
}
