/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#include "omp_compat.h"
#include "fix_ground_omp.h"

#include "atom.h"
#include "comm.h"

#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixGroundOMP::FixGroundOMP(LAMMPS *_lmp, int narg, char **arg) : FixGround(_lmp, narg, arg) {}

/* ---------------------------------------------------------------------- */

void FixGroundOMP::ground_forces(bool setup)
{
  assign_rows();    // serial: the threads then write only the rows of their own atoms
  const int nlocal = atom->nlocal;
  const int nthreads = comm->nthreads;
  sums_thr.assign(nthreads, RangeSums());

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(setup)
#endif
  {
#if defined(_OPENMP)
    const int tid = omp_get_thread_num();
#else
    const int tid = 0;
#endif
    // (the chunks of LAMMPS's loop_setup_thr())
    const int idelta = 1 + nlocal / nthreads;
    const int ifrom = tid * idelta;
    const int ito = (ifrom + idelta > nlocal) ? nlocal : ifrom + idelta;
    // summed on the thread's own stack and stored once: the threads' entries of sums_thr share
    // cache lines, which per-contact updates would make the threads fight over
    RangeSums mine;
    ground_range(setup, ifrom, ito, mine);
    sums_thr[tid] = mine;
  }

  RangeSums sums;
  for (const auto &s : sums_thr) sums += s;
  book(sums);
}
