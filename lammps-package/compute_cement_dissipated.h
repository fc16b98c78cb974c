/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(cement/dissipated,ComputeCementDissipated);
// clang-format on
#else

#ifndef LMP_COMPUTE_CEMENT_DISSIPATED_H
#define LMP_COMPUTE_CEMENT_DISSIPATED_H

#include "compute.h"

namespace LAMMPS_NS {

// The energy ledger of a scene: what the dashpots and the friction have dissipated,
// summed over processors. vector[1] = total, [2] = bond styles, [3] = pair styles,
// [4] = fix ground (friction + dashpots), [5] = the pair styles' friction (part of [3]), [6] =
// fix ground's friction (part of [4]); scalar = total. The bond and pair styles (also inside
// hybrid) are found by their extract("dissipated"); see doc/compute_cement_dissipated.rst.
class ComputeCementDissipated : public Compute {
 public:
  ComputeCementDissipated(class LAMMPS *, int, char **);
  ~ComputeCementDissipated() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

 private:
  void sum(double *all);
};

}    // namespace LAMMPS_NS

#endif
#endif
