/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   What differs between the LAMMPS versions the plugin is built against
   (LAMMPS 4Feb2025 and 4Jul2026, tools/setup.sh), in one place. Not a
   style. CEMENT_LAMMPS_VERSION (yyyymmdd) comes from version.h through
   lammps-package/CMakeLists.txt.
------------------------------------------------------------------------- */

#ifndef LMP_CEMENT_COMPAT_H
#define LMP_CEMENT_COMPAT_H

#include "bond_hybrid.h"
#include "domain.h"

#include <cstdlib>

#ifndef CEMENT_LAMMPS_VERSION
#error "CEMENT_LAMMPS_VERSION (yyyymmdd) must be defined by the build"
#endif

namespace LAMMPS_NS {
namespace CementCompat {

  // bond_style hybrid and pair_style hybrid copy a sub-style's extra single() values
  // (svector) in copy_svector(), which before lammps/lammps pull request 4809 (merged December
  // 2025) never stops: compute bond/local or pair/local on a sub-style with extra values
  // crashes (tools/lammps-patches/20250204/0001, which defines LMP_HYBRID_COPY_SVECTOR_BOUNDED).
  // And BondHybrid::single() copies them before the sub-style has computed them, so they are
  // the previous bond's, in every LAMMPS up to 4Jul2026 at least (tools/lammps-patches/*/
  // *-bond-hybrid-single-copies-svector-after.patch, which defines
  // LMP_BOND_HYBRID_SVECTOR_AFTER_SINGLE). On a LAMMPS without these (a user's own), a style
  // inside a hybrid offers no extra values (LAMMPS's own error if they are asked for) instead
  // of a crash or wrong values. CEMENT_TEST_UNBOUNDED_HYBRID=1 makes the plugin act as on such
  // a LAMMPS (tests).
#if defined(LMP_HYBRID_COPY_SVECTOR_BOUNDED) || CEMENT_LAMMPS_VERSION > 20251212
  constexpr bool HYBRID_SVECTOR_BOUNDED = true;
#else
  constexpr bool HYBRID_SVECTOR_BOUNDED = false;
#endif
#if defined(LMP_BOND_HYBRID_SVECTOR_AFTER_SINGLE)
  constexpr bool BOND_HYBRID_SVECTOR_CURRENT = true;
#else
  constexpr bool BOND_HYBRID_SVECTOR_CURRENT = false;
#endif
  inline bool test_unbounded()
  {
    const char *test = std::getenv("CEMENT_TEST_UNBOUNDED_HYBRID");
    return test && test[0] == '1';
  }

  // the extra single() values a style may offer: none inside a hybrid that would crash on them
  // or pass wrong ones (called from the style's constructor: bond_style hybrid and pair_style
  // hybrid make their sub-styles while they are force->bond / force->pair)
  inline int bond_single_extra_for(bool inside_hybrid, int wanted)
  {
    const bool safe = HYBRID_SVECTOR_BOUNDED && BOND_HYBRID_SVECTOR_CURRENT && !test_unbounded();
    return (inside_hybrid && !safe) ? 0 : wanted;
  }
  // pair_style hybrid (not hybrid/overlay or hybrid/scaled, whose copy_svector() is right)
  inline int pair_single_extra_for(bool inside_plain_hybrid, int wanted)
  {
    const bool safe = HYBRID_SVECTOR_BOUNDED && !test_unbounded();
    return (inside_plain_hybrid && !safe) ? 0 : wanted;
  }

  // Domain::minimum_image(): minimum_image(delta) up to LAMMPS 4Feb2025,
  // minimum_image(FLERR, delta) (naming the caller in its error) in LAMMPS 4Jul2026; whichever
  // this LAMMPS has
  template <class D>
  auto minimum_image_of(D *domain, double *delta, int) -> decltype(domain->minimum_image(FLERR, delta))
  {
    return domain->minimum_image(FLERR, delta);
  }
  template <class D> void minimum_image_of(D *domain, double *delta, long)
  {
    domain->minimum_image(delta);
  }
  inline void minimum_image(Domain *domain, double *delta)
  {
    minimum_image_of(domain, delta, 0);
  }

}    // namespace CementCompat
}    // namespace LAMMPS_NS

#endif
