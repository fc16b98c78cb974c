/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#include "omp_compat.h"
#include "bond_cement_omp.h"
#include "bond_cement_impl.h"

#include "atom.h"
#include "comm.h"
#include "neighbor.h"
#include "suffix.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

BondCementOMP::BondCementOMP(LAMMPS *_lmp) : BondCement(_lmp), ThrOMP(_lmp, THR_BOND)
{
  suffix_flag |= Suffix::OMP;
}

/* ---------------------------------------------------------------------- */

void BondCementOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (!begin_compute()) return;

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int inum = neighbor->nbondlist;
  changes_thr.resize(nthreads);
  power_thr.assign(nthreads, 0.0);

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    changes_thr[tid].clear();
    ThrPass pass{{thr->get_f(), &changes_thr[tid], 0.0}, this, thr};
    if (inum > 0) run_pass(ifrom, ito, pass);
    power_thr[tid] = pass.power;
    thr->timer(Timer::BOND);
    reduce_thr(this, eflag, vflag, thr);
  }

  // each thread's share of the list is contiguous and in order: thread by thread, its changes
  // are those of the list in list order
  double power = 0.0;
  size_t total = changes.size();
  for (int t = 0; t < nthreads; ++t) total += changes_thr[t].size();
  changes.reserve(total);
  for (int t = 0; t < nthreads; ++t) {
    power += power_thr[t];
    changes.insert(changes.end(), changes_thr[t].begin(), changes_thr[t].end());
    release_changes(changes_thr[t]);
  }
  after_passes(power);
}

/* ---------------------------------------------------------------------- */

double BondCementOMP::memory_usage()
{
  return memory_usage_thr() + BondCement::memory_usage();
}
