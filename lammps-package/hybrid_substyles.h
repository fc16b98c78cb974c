/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The sub-styles of bond_style hybrid and pair_style hybrid (hybrid/overlay,
   hybrid/scaled), in their order, or the style itself when it is not a
   hybrid. Not a style: no source next to it (lammps-package/CMakeLists.txt).
------------------------------------------------------------------------- */

#ifndef LMP_CEMENT_HYBRID_SUBSTYLES_H
#define LMP_CEMENT_HYBRID_SUBSTYLES_H

#include "bond_hybrid.h"
#include "pair_hybrid.h"

#include <vector>

namespace LAMMPS_NS {
namespace CementHybrid {

  // PairHybrid keeps its sub-styles protected (only Force and Respa are its friends;
  // BondHybrid's are public). A derived class may name them, and the member pointers it hands
  // out apply to any PairHybrid: the standard way to read them without editing LAMMPS.
  // Never instantiated.
  struct PairHybridAccess : public PairHybrid {
    static constexpr int PairHybrid::*nstyles_of = &PairHybridAccess::nstyles;
    static constexpr Pair **PairHybrid::*styles_of = &PairHybridAccess::styles;
    static constexpr int **PairHybrid::*nmap_of = &PairHybridAccess::nmap;
    static constexpr int ***PairHybrid::*map_of = &PairHybridAccess::map;
  };

  // index m is the sub-style number run_style respa's 'hybrid' keyword refers to
  inline std::vector<Pair *> pair_styles(Pair *pair)
  {
    if (auto *hybrid = dynamic_cast<PairHybrid *>(pair)) {
      Pair **styles = hybrid->*PairHybridAccess::styles_of;
      return {styles, styles + hybrid->*PairHybridAccess::nstyles_of};
    }
    if (pair) return {pair};
    return {};
  }

  // the sub-styles that pair_coeff assigned to the type pair (itype, jtype), or the style itself
  // when it is not a hybrid
  inline std::vector<Pair *> pair_styles_of_types(Pair *pair, int itype, int jtype)
  {
    if (auto *hybrid = dynamic_cast<PairHybrid *>(pair)) {
      Pair **styles = hybrid->*PairHybridAccess::styles_of;
      int **nmap = hybrid->*PairHybridAccess::nmap_of;
      int ***map = hybrid->*PairHybridAccess::map_of;
      std::vector<Pair *> out;
      if (nmap && map)
        for (int k = 0; k < nmap[itype][jtype]; k++) out.push_back(styles[map[itype][jtype][k]]);
      return out;
    }
    if (pair) return {pair};
    return {};
  }

  inline std::vector<Bond *> bond_styles(Bond *bond)
  {
    if (auto *hybrid = dynamic_cast<BondHybrid *>(bond))
      return {hybrid->styles, hybrid->styles + hybrid->nstyles};
    if (bond) return {bond};
    return {};
  }

}    // namespace CementHybrid
}    // namespace LAMMPS_NS

#endif
