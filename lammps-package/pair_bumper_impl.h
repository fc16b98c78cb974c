/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   pair_style bumper: the loop over the neighbour list and its pairs, as
   templates over the tallies (the plain style's, or one thread's in the
   OPENMP form, OPENMP/pair_bumper_omp.cpp), included by both.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_BUMPER_IMPL_H
#define LMP_PAIR_BUMPER_IMPL_H

#include "pair_bumper.h"

#include "bumper.h"

#include "atom.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>

namespace LAMMPS_NS {

using CementKernel::Bumper;
using CementKernel::GroundContact;
using CementKernel::GroundForce;

/* ----------------------------------------------------------------------
   the pairs within L of the type pairs without friction: the bumper
   (kernels/bumper.h), the elastic law alone where gamma = 0, the dashpots'
   power for the ledger (counted once over all processors, as ev_tally()
   counts the energy)
------------------------------------------------------------------------- */

template <int EVFLAG, int NEWTON_PAIR, int DAMPING, class Tally>
void PairBumper::bump(int i, int j, const Param &c, double factor_lj, double delx, double dely,
                      double delz, double rsq, double **v, double **f, int nlocal, double fi[3],
                      double &power, Tally &tally)
{
  double fpair, ebump;
  if (DAMPING && c.gamma != 0.0) {
    const double dxdv =
        delx * (v[i][0] - v[j][0]) + dely * (v[i][1] - v[j][1]) + delz * (v[i][2] - v[j][2]);
    double pdamp;
    ebump = factor_lj * CementKernel::bumper_pair(Bumper{c.k, c.L, c.gamma}, rsq, dxdv, fpair,
                                                  &pdamp);
    power += (NEWTON_PAIR || j < nlocal) ? factor_lj * pdamp : 0.5 * factor_lj * pdamp;
  } else {
    ebump = factor_lj * CementKernel::bumper_pair_elastic(c.k, c.L, rsq, fpair);
  }
  fpair *= factor_lj;

  fi[0] += delx * fpair;
  fi[1] += dely * fpair;
  fi[2] += delz * fpair;
  if (NEWTON_PAIR || j < nlocal) {
    f[j][0] -= delx * fpair;
    f[j][1] -= dely * fpair;
    f[j][2] -= delz * fpair;
  }
  if (EVFLAG) tally.central(i, j, nlocal, NEWTON_PAIR, ebump, fpair, delx, dely, delz);
}

/* ----------------------------------------------------------------------
   a listed pair of a type pair with friction: the ground's contact law on
   the relative motion and the ledger of fix ground, one step of it
   (kernels/bumper.h, bumper_friction_leave() and _step()), its history h in fix
   NEIGH_HISTORY (touch: its "touching" flag), its force added to fi and to j
------------------------------------------------------------------------- */

template <int EVFLAG, int NEWTON_PAIR, class Tally>
void PairBumper::contact_with_friction(int i, int j, int itype, int jtype, const Param &c,
                                       double Lsq_ij, double delx, double dely, double delz,
                                       double rsq, double *h, int &touch, bool dynamics, bool advance,
                                       double dt, double **v, double **f, int nlocal,
                                       double fi[3], double &contact, double &slipped,
                                       Tally &tally)
{
  // counted once over all processors, as ev_tally() counts the energy
  const double share = (NEWTON_PAIR || j < nlocal) ? 1.0 : 0.5;
  const double dv[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
  if (rsq >= Lsq_ij) {
    CementKernel::bumper_friction_leave(dv, dt, advance, 1.0, share, h, touch, contact);
    return;
  }

  const GroundContact law = CementKernel::bumper_friction_law(
      Bumper{c.k, c.L, c.gamma},
      CementKernel::BumperFriction{kt[itype][jtype], gamma_t[itype][jtype], mu_s[itype][jtype],
                                   mu_d[itype][jtype]});
  const double dx[3] = {delx, dely, delz};
  GroundForce gf;
  CementKernel::bumper_friction_step(law, c.L, dx, rsq, dv, dt, dynamics, advance, 1.0, share, h,
                                     touch, gf, contact, slipped);
  const double *fc = gf.f;
  fi[0] += fc[0];
  fi[1] += fc[1];
  fi[2] += fc[2];
  if (NEWTON_PAIR || j < nlocal) {
    f[j][0] -= fc[0];
    f[j][1] -= fc[1];
    f[j][2] -= fc[2];
  }
  if (EVFLAG) tally.xyz(i, j, nlocal, NEWTON_PAIR, gf.energy, fc, delx, dely, delz);
}

/* ----------------------------------------------------------------------
   the loop over atoms iifrom..iito-1 of the neighbour list, their forces
   and their partners' in f, the tallies through `tally`, what the pairs
   dissipated added to `sums` (booked by book(), once per step)
------------------------------------------------------------------------- */

template <int EVFLAG, int NEWTON_PAIR, int MASKED, int DAMPING, int FRICTION, class Tally>
void PairBumper::eval(int iifrom, int iito, double **f, Tally &tally, LoopSums &sums)
{
  double **x = atom->x;
  double **v = atom->v;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const double *special_lj = force->special_lj;

  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = FRICTION ? fix_history->firstflag : nullptr;
  double **firsthist = FRICTION ? fix_history->firstvalue : nullptr;

  // advance the friction histories and book the ledger only in the steps of a run (not at its
  // set-up, not in a minimization)
  const bool dynamics = (update->whichflag == 1);
  const bool advance = dynamics && !update->setupflag;
  const double dt = update->dt * dt_level;

  double power = 0.0;    // of the dashpots of the pairs without friction, this processor's part
  double contact = 0.0, slipped = 0.0;    // dissipated by the pairs with friction, slip part

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double *Lsqi = Lsq[itype];
    const Param *ci = param[itype];
    const double *mui = FRICTION ? mu_s[itype] : nullptr;
    int *touch = FRICTION ? firsttouch[i] : nullptr;
    double *allhist = FRICTION ? firsthist[i] : nullptr;
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    double fi[3] = {0.0, 0.0, 0.0};

    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      // a masked pair is skipped before its position is read (pair bpm/spring's order)
      const double factor_lj = special_lj[sbmask(j)];
      if (MASKED && factor_lj == 0.0) continue;
      j &= NEIGHMASK;

      const double delx = xi - x[j][0];
      const double dely = yi - x[j][1];
      const double delz = zi - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const int jtype = type[j];
      if (FRICTION && mui[jtype] != 0.0) {
        contact_with_friction<EVFLAG, NEWTON_PAIR>(
            i, j, itype, jtype, ci[jtype], Lsqi[jtype], delx, dely, delz, rsq,
            &allhist[NHISTORY * jj], touch[jj], dynamics, advance, dt, v, f, nlocal, fi, contact,
            slipped, tally);
        continue;
      }
      if (rsq >= Lsqi[jtype]) continue;
      bump<EVFLAG, NEWTON_PAIR, DAMPING>(i, j, ci[jtype], factor_lj, delx, dely, delz, rsq, v, f,
                                         nlocal, fi, power, tally);
    }
    f[i][0] += fi[0];
    f[i][1] += fi[1];
    f[i][2] += fi[2];
  }
  sums.power += power;
  sums.contact += contact;
  sums.slipped += slipped;
}

/* ----------------------------------------------------------------------
   the loop, compiled for each case as LAMMPS's OPT styles are: the tallies
   when asked for, newton_pair; the special_bonds test before the position
   is read when the list holds pairs of weight 0 (a bonded solid, whose
   listed neighbours are mostly such pairs; elsewhere the contact test comes
   first, and the pairs of weight 0 are not in the list or not there at
   all); the damped law when some type pair has gamma > 0; the friction when
   some has mu_s > 0 (its weights are 0 or 1: init_style(), and its damping
   is per type pair)
------------------------------------------------------------------------- */

template <class Tally>
void PairBumper::loop(int iifrom, int iito, double **f, Tally &tally, LoopSums &sums)
{
  bool masked = false;
  for (int m = 1; m < 4; m++)
    if (force->special_lj[m] == 0.0 && neighbor->special_flag[m] == 2) masked = true;
  if (friction) masked ? loop_newton<1, 1, 1>(iifrom, iito, f, tally, sums)
                       : loop_newton<0, 1, 1>(iifrom, iito, f, tally, sums);
  else if (masked) damping ? loop_newton<1, 1, 0>(iifrom, iito, f, tally, sums)
                           : loop_newton<1, 0, 0>(iifrom, iito, f, tally, sums);
  else damping ? loop_newton<0, 1, 0>(iifrom, iito, f, tally, sums)
               : loop_newton<0, 0, 0>(iifrom, iito, f, tally, sums);
}

template <int MASKED, int DAMPING, int FRICTION, class Tally>
void PairBumper::loop_newton(int iifrom, int iito, double **f, Tally &tally, LoopSums &sums)
{
  if (evflag) {
    if (force->newton_pair) eval<1, 1, MASKED, DAMPING, FRICTION>(iifrom, iito, f, tally, sums);
    else eval<1, 0, MASKED, DAMPING, FRICTION>(iifrom, iito, f, tally, sums);
  } else {
    if (force->newton_pair) eval<0, 1, MASKED, DAMPING, FRICTION>(iifrom, iito, f, tally, sums);
    else eval<0, 0, MASKED, DAMPING, FRICTION>(iifrom, iito, f, tally, sums);
  }
}

}    // namespace LAMMPS_NS

#endif
