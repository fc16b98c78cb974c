/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ground/omp,FixGroundOMP);
// clang-format on
#else

#ifndef LMP_FIX_GROUND_OMP_H
#define LMP_FIX_GROUND_OMP_H

#include "fix_ground.h"

#include <vector>

namespace LAMMPS_NS {

// fix ground on OpenMP threads, as LAMMPS's OPENMP fixes (fix gravity/omp): the local atoms
// shared out in contiguous chunks, each atom's force and history written by its thread alone,
// the sums and ledgers added up in thread order.
class FixGroundOMP : public FixGround {
 public:
  FixGroundOMP(class LAMMPS *, int, char **);

 protected:
  void ground_forces(bool setup) override;
  std::vector<RangeSums> sums_thr;
};

}    // namespace LAMMPS_NS

#endif
#endif
