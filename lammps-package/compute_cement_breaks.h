/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(cement/breaks,ComputeCementBreaks);
// clang-format on
#else

#ifndef LMP_COMPUTE_CEMENT_BREAKS_H
#define LMP_COMPUTE_CEMENT_BREAKS_H

#include "compute.h"

namespace LAMMPS_NS {

// The running count of the cement bonds broken by bond_style cement: scalar = all breaks,
// vector[1..4] = breaks by the zone the bond came from (1 stop, 2 cohesion, 3 anti-reassembly,
// 4 made beyond r2); in stateless mode vector[5] = separations, vector[6] = re-assemblies.
class ComputeCementBreaks : public Compute {
 public:
  ComputeCementBreaks(class LAMMPS *, int, char **);
  ~ComputeCementBreaks() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

 private:
  class BondCement *bond;
  void sum(double *all);
};

}    // namespace LAMMPS_NS

#endif
#endif
