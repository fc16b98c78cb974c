/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#include "omp_compat.h"
#include "bond_viscoelastic_omp.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "neighbor.h"
#include "suffix.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

BondViscoelasticOMP::BondViscoelasticOMP(LAMMPS *_lmp) :
    BondViscoelastic(_lmp), ThrOMP(_lmp, THR_BOND)
{
  suffix_flag |= Suffix::OMP;
}

/* ---------------------------------------------------------------------- */

void BondViscoelasticOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  bool damped = false;
  for (int t = 1; t <= atom->nbondtypes; ++t) damped = damped || (setflag[t] && gamma[t] != 0.0);

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int inum = neighbor->nbondlist;
  tally_thr.assign(nthreads, Tally());

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag, damped)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    Tally tally;  // on the thread's own stack, stored once below (the entries share cache lines)
    if (eflag_atom) tally.eatom = eatom + tid * nall;
    if (vflag_atom) tally.vatom = vatom + tid * nall;

    double power = 0.0;
    if (inum > 0) {
      const int nb = force->newton_bond;
      if (evflag) {
        if (eflag) {
          if (nb) power = damped ? eval_thr<1, 1, 1, 1>(ifrom, ito, tally, thr) : eval_thr<1, 1, 1, 0>(ifrom, ito, tally, thr);
          else power = damped ? eval_thr<1, 1, 0, 1>(ifrom, ito, tally, thr) : eval_thr<1, 1, 0, 0>(ifrom, ito, tally, thr);
        } else {
          if (nb) power = damped ? eval_thr<1, 0, 1, 1>(ifrom, ito, tally, thr) : eval_thr<1, 0, 1, 0>(ifrom, ito, tally, thr);
          else power = damped ? eval_thr<1, 0, 0, 1>(ifrom, ito, tally, thr) : eval_thr<1, 0, 0, 0>(ifrom, ito, tally, thr);
        }
      } else {
        if (nb) power = damped ? eval_thr<0, 0, 1, 1>(ifrom, ito, tally, thr) : eval_thr<0, 0, 1, 0>(ifrom, ito, tally, thr);
        else power = damped ? eval_thr<0, 0, 0, 1>(ifrom, ito, tally, thr) : eval_thr<0, 0, 0, 0>(ifrom, ito, tally, thr);
      }
    }
    tally.power = power;
    tally_thr[tid] = tally;
    thr->timer(Timer::BOND);
    reduce_thr(this, eflag, vflag, thr);
  }

  // the global tallies and the dashpots' power in thread order (the per-atom tallies ThrOMP's
  // reduce_thr() summed)
  double power = 0.0;
  for (const auto &t : tally_thr) {
    power += t.power;
    if (eflag_global) energy += t.energy;
    if (vflag_global)
      for (int m = 0; m < 6; ++m) virial[m] += t.virial[m];
  }
  if (update->whichflag == 1)
    ledger.add(power, update->setupflag ? 0.0 : update->dt * dt_level);
}

/* ----------------------------------------------------------------------
   bonds ifrom..ito-1 into this thread's forces; returns their dashpots' power
------------------------------------------------------------------------- */

template <int EVFLAG, int EFLAG, int NEWTON_BOND, int DAMPED>
double BondViscoelasticOMP::eval_thr(int ifrom, int ito, Tally &tally, ThrData *const thr)
{
  const double *const *const x = atom->x;
  const double *const *const v = atom->v;
  double *const *const f = thr->get_f();
  const int *const *const bondlist = neighbor->bondlist;
  const int nlocal = atom->nlocal;

  double dx[3], fi[3], ebond;
  double power = 0.0;
  for (int n = ifrom; n < ito; n++) {
    power += link<EFLAG, NEWTON_BOND, DAMPED>(bondlist[n], x, v, f, nlocal, fi, dx, ebond);
    if (EVFLAG)
      tally_xyz(tally, bondlist[n][0], bondlist[n][1], nlocal, NEWTON_BOND, EFLAG ? ebond : 0.0,
                fi, dx);
  }
  return power;
}

/* ----------------------------------------------------------------------
   Bond::ev_tally_xyz() into one thread's tally
------------------------------------------------------------------------- */

void BondViscoelasticOMP::tally_xyz(Tally &t, int i, int j, int nlocal, int newton_bond,
                                    double ebond, const double *fi, const double *del) const
{
  if (eflag_either) {
    const double half = 0.5 * ebond;
    if (eflag_global)
      t.energy += newton_bond ? ebond : half * ((i < nlocal) + (j < nlocal));
    if (eflag_atom) {
      if (newton_bond || i < nlocal) t.eatom[i] += half;
      if (newton_bond || j < nlocal) t.eatom[j] += half;
    }
  }
  if (vflag_either) {
    const double v[6] = {del[0] * fi[0], del[1] * fi[1], del[2] * fi[2],
                         del[0] * fi[1], del[0] * fi[2], del[1] * fi[2]};
    if (vflag_global) {
      const double w = newton_bond ? 1.0 : 0.5 * ((i < nlocal) + (j < nlocal));
      for (int m = 0; m < 6; ++m) t.virial[m] += w * v[m];
    }
    if (vflag_atom) {
      if (newton_bond || i < nlocal)
        for (int m = 0; m < 6; ++m) t.vatom[i][m] += 0.5 * v[m];
      if (newton_bond || j < nlocal)
        for (int m = 0; m < 6; ++m) t.vatom[j][m] += 0.5 * v[m];
    }
  }
}
