/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(cement/omp,BondCementOMP);
// clang-format on
#else

#ifndef LMP_BOND_CEMENT_OMP_H
#define LMP_BOND_CEMENT_OMP_H

#include "bond_cement.h"
#include "thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

// bond_style cement on OpenMP threads, as LAMMPS's OPENMP bond styles: each thread takes a
// contiguous share of the bond list. What the loop finds that outlives it (first evaluations,
// stored changes of state, breaks and their records, the set report) is kept per thread and made
// after the parallel region in thread order, i.e. in list order: the same breaks, records and
// reports whatever the number of threads. The forces and tallies are reduced by ThrOMP, the
// dashpots' power summed in thread order.
class BondCementOMP : public BondCement, public ThrOMP {
 public:
  BondCementOMP(class LAMMPS *);
  void compute(int, int) override;
  double memory_usage() override;

 private:
  struct ThrPass : PassOut {
    BondCementOMP *bond;
    ThrData *thr;
    void tally(int i1, int i2, int nlocal, int newton, double ebond, double fbond, double dx,
               double dy, double dz)
    {
      bond->ev_tally_thr(bond, i1, i2, nlocal, newton, ebond, fbond, dx, dy, dz, thr);
    }
  };
  std::vector<std::vector<Change>> changes_thr;
  std::vector<double> power_thr;
};

}    // namespace LAMMPS_NS

#endif
#endif
