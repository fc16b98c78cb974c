/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)

   What differs between the LAMMPS versions the plugin is built against
   (LAMMPS 4Feb2025 and 4Jul2026, tools/setup.sh), in one place. Not a
   style. CEMENT_LAMMPS_VERSION (yyyymmdd) comes from version.h through
   lammps-package/CMakeLists.txt.
------------------------------------------------------------------------- */

#ifndef LMP_CEMENT_COMPAT_H
#define LMP_CEMENT_COMPAT_H

#include "bond_hybrid.h"

#include <cstdlib>

#ifndef CEMENT_LAMMPS_VERSION
#error "CEMENT_LAMMPS_VERSION (yyyymmdd) must be defined by the build"
#endif

namespace LAMMPS_NS {
namespace CementCompat {

  // bond_style hybrid and pair_style hybrid copy a sub-style's extra single() values
  // (svector) in copy_svector(), which before lammps/lammps pull request 4809 (merged December
  // 2025) never stops: compute bond/local or pair/local on a sub-style with extra values
  // crashes. tools/setup.sh patches LAMMPS 4Feb2025 (the patch defines
  // LMP_HYBRID_COPY_SVECTOR_BOUNDED); a user's own older LAMMPS may lack it, and then a style
  // inside a hybrid offers no extra values (LAMMPS's own error if they are asked for) instead
  // of a crash. CEMENT_TEST_UNBOUNDED_HYBRID=1 makes the plugin act as on such a LAMMPS (tests).
#if defined(LMP_HYBRID_COPY_SVECTOR_BOUNDED) || CEMENT_LAMMPS_VERSION > 20251212
  constexpr bool HYBRID_SVECTOR_BOUNDED = true;
#else
  constexpr bool HYBRID_SVECTOR_BOUNDED = false;
#endif
  inline bool hybrid_svector_safe()
  {
    const char *test = std::getenv("CEMENT_TEST_UNBOUNDED_HYBRID");
    if (test && test[0] == '1') return false;
    return HYBRID_SVECTOR_BOUNDED;
  }

  // the extra single() values a style may offer: none inside a plain hybrid on a LAMMPS whose
  // copy_svector() does not stop (called from the style's constructor: bond_style hybrid and
  // pair_style hybrid make their sub-styles while they are force->bond / force->pair)
  inline int single_extra_for(bool inside_plain_hybrid, int wanted)
  {
    return (inside_plain_hybrid && !hybrid_svector_safe()) ? 0 : wanted;
  }

}    // namespace CementCompat
}    // namespace LAMMPS_NS

#endif
