/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(bumper/omp,PairBumperOMP);
// clang-format on
#else

#ifndef LMP_PAIR_BUMPER_OMP_H
#define LMP_PAIR_BUMPER_OMP_H

#include "pair_bumper.h"
#include "thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

// pair_style bumper on OpenMP threads, as LAMMPS's OPENMP pair styles: each thread takes a
// contiguous share of the neighbour list (its atoms i, whose friction histories only it writes),
// its forces and tallies are reduced by ThrOMP, the ledger's shares summed in thread order.
class PairBumperOMP : public PairBumper, public ThrOMP {
 public:
  PairBumperOMP(class LAMMPS *);
  void compute(int, int) override;
  double memory_usage() override;

 private:
  // one thread's tallies (ThrOMP's)
  struct ThrTally {
    PairBumperOMP *pair;
    ThrData *thr;
    void central(int i, int j, int nlocal, int newton, double e, double fpair, double dx,
                 double dy, double dz)
    {
      pair->ev_tally_thr(pair, i, j, nlocal, newton, e, 0.0, fpair, dx, dy, dz, thr);
    }
    void xyz(int i, int j, int nlocal, int newton, double e, const double *fi, double dx,
             double dy, double dz)
    {
      pair->ev_tally_xyz_thr(pair, i, j, nlocal, newton, e, 0.0, fi[0], fi[1], fi[2], dx, dy, dz,
                             thr);
    }
  };
  std::vector<LoopSums> sums_thr;
};

}    // namespace LAMMPS_NS

#endif
#endif
