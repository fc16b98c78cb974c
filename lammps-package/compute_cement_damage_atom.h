/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(cement/damage/atom,ComputeCementDamageAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_CEMENT_DAMAGE_ATOM_H
#define LMP_COMPUTE_CEMENT_DAMAGE_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

// Per atom: the number of its bonds that are broken (type 0 in the topology, where bond_style
// cement leaves a broken bond, as quartic and BPM do), counted at both atoms of each bond
// whatever newton_bond and wherever the partner is now; 0 outside the group. For dump custom,
// dump image coloring, compute reduce.
class ComputeCementDamageAtom : public Compute {
 public:
  ComputeCementDamageAtom(class LAMMPS *, int, char **);
  ~ComputeCementDamageAtom() override;
  void init() override {}
  void compute_peratom() override;
  double memory_usage() override;

 private:
  int nmax;
  double *damage;
};

}    // namespace LAMMPS_NS

#endif
#endif
