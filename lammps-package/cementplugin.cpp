/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS: plugin entry point.

   Registers every style whose header is listed in the generated
   cement_styles.h, using the styles' own BondStyle()/PairStyle()/
   FixStyle()/ComputeStyle() lines, as LAMMPS's style_*.h files do.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "cement_styles.h"    // first pass: the class declarations

using namespace LAMMPS_NS;

namespace {

template <class T> void *create_v1(LAMMPS *lmp)
{
  return new T(lmp);
}

template <class T> void *create_v2(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}

struct Registrar {
  void *lmp, *handle;
  lammpsplugin_regfunc reg;

  void add(const char *style, const char *name, const char *info, lammpsplugin_factory1 *v1,
           lammpsplugin_factory2 *v2)
  {
    lammpsplugin_t plugin;
    plugin.version = LAMMPS_VERSION;
    plugin.style = style;
    plugin.name = name;
    plugin.info = info;
    plugin.author = "lammps-cement developers";
    if (v1)
      plugin.creator.v1 = v1;
    else
      plugin.creator.v2 = v2;
    plugin.handle = handle;
    (*reg)(&plugin, lmp);
  }
};

}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  Registrar r{lmp, handle, (lammpsplugin_regfunc) regfunc};

  // second pass: each header's style line becomes one registration
#define BOND_CLASS
#define BondStyle(key, Class) \
  r.add("bond", #key, "CEMENT v" CEMENT_VERSION " bond style " #key, (lammpsplugin_factory1 *) &create_v1<Class>, nullptr);
#include "cement_styles.h"
#undef BondStyle
#undef BOND_CLASS

#define PAIR_CLASS
#define PairStyle(key, Class) \
  r.add("pair", #key, "CEMENT v" CEMENT_VERSION " pair style " #key, (lammpsplugin_factory1 *) &create_v1<Class>, nullptr);
#include "cement_styles.h"
#undef PairStyle
#undef PAIR_CLASS

#define FIX_CLASS
#define FixStyle(key, Class) \
  r.add("fix", #key, "CEMENT v" CEMENT_VERSION " fix style " #key, nullptr, (lammpsplugin_factory2 *) &create_v2<Class>);
#include "cement_styles.h"
#undef FixStyle
#undef FIX_CLASS

#define COMPUTE_CLASS
#define ComputeStyle(key, Class) \
  r.add("compute", #key, "CEMENT v" CEMENT_VERSION " compute style " #key, nullptr, (lammpsplugin_factory2 *) &create_v2<Class>);
#include "cement_styles.h"
#undef ComputeStyle
#undef COMPUTE_CLASS
}
