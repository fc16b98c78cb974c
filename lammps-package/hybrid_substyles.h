/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)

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
