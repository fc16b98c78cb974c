/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(viscoelastic/omp,BondViscoelasticOMP);
// clang-format on
#else

#ifndef LMP_BOND_VISCOELASTIC_OMP_H
#define LMP_BOND_VISCOELASTIC_OMP_H

#include "bond_viscoelastic.h"
#include "thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

// bond_style viscoelastic on OpenMP threads, as LAMMPS's OPENMP bond styles: each thread takes a
// contiguous share of the bond list, its forces and tallies are reduced by ThrOMP, the dashpots'
// power (in the thread's Tally) summed in thread order for the ledger.
class BondViscoelasticOMP : public BondViscoelastic, public ThrOMP {
 public:
  BondViscoelasticOMP(class LAMMPS *);
  void compute(int, int) override;

 private:
  // what one thread tallies itself: ThrOMP tallies central bond forces only, and the damping of
  // a zero-length link is not central (Bond::ev_tally_xyz())
  struct Tally {
    double power = 0.0;    // of the thread's dashpots
    double energy = 0.0, virial[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    double *eatom = nullptr;     // this thread's share of the per-atom arrays (as ThrOMP lays
    double **vatom = nullptr;    // them out: thread tid at tid * nall)
  };
  std::vector<Tally> tally_thr;

  template <int EVFLAG, int EFLAG, int NEWTON_BOND, int DAMPED>
  double eval_thr(int ifrom, int ito, Tally &tally, ThrData *thr);
  void tally_xyz(Tally &t, int i, int j, int nlocal, int newton_bond, double ebond,
                 const double *fi, const double *del) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
