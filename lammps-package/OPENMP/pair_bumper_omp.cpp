/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#include "omp_compat.h"
#include "pair_bumper_omp.h"
#include "pair_bumper_impl.h"

#include "atom.h"
#include "comm.h"
#include "neigh_list.h"
#include "suffix.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PairBumperOMP::PairBumperOMP(LAMMPS *_lmp) : PairBumper(_lmp), ThrOMP(_lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
}

/* ---------------------------------------------------------------------- */

void PairBumperOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int inum = list->inum;
  sums_thr.assign(nthreads, LoopSums());

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    ThrTally tally{this, thr};
    LoopSums mine;  // on the thread's own stack, stored once (the entries share cache lines)
    loop(ifrom, ito, thr->get_f(), tally, mine);
    sums_thr[tid] = mine;
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }

  // the ledger's shares in thread order (the same sum for the same partition of the list)
  LoopSums sums;
  for (const auto &s : sums_thr) {
    sums.power += s.power;
    sums.contact += s.contact;
    sums.slipped += s.slipped;
  }
  book(sums);
}

/* ---------------------------------------------------------------------- */

double PairBumperOMP::memory_usage()
{
  return memory_usage_thr() + PairBumper::memory_usage();
}
