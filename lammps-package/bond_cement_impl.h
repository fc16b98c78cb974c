/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   bond_style cement: the force loop over a range of the bond list, as
   templates over where a pass puts what it finds (the plain style's, or one
   thread's in the OPENMP form, OPENMP/bond_cement_omp.cpp), included by both.
------------------------------------------------------------------------- */

#ifndef LMP_BOND_CEMENT_IMPL_H
#define LMP_BOND_CEMENT_IMPL_H

#include "bond_cement.h"

#include "cement_law.h"
#include "cement_state.h"

#include "atom.h"
#include "force.h"
#include "neighbor.h"

#include <cmath>

namespace LAMMPS_NS {

using namespace CementKernel;

/* ----------------------------------------------------------------------
   the loop over bonds nfrom..nto-1 of the list, compiled per case as
   LAMMPS's OPT styles are: the energy and the tallies are compiled out when
   not asked for, and so is the damping when no type has any
------------------------------------------------------------------------- */

template <class Pass> void BondCement::run_pass(int nfrom, int nto, Pass &pass)
{
  const int damped = any_damped;
  if (evflag) {
    if (force->newton_bond) damped ? eval<1, 1, 1>(nfrom, nto, pass) : eval<1, 1, 0>(nfrom, nto, pass);
    else damped ? eval<1, 0, 1>(nfrom, nto, pass) : eval<1, 0, 0>(nfrom, nto, pass);
  } else {
    if (force->newton_bond) damped ? eval<0, 1, 1>(nfrom, nto, pass) : eval<0, 1, 0>(nfrom, nto, pass);
    else damped ? eval<0, 0, 1>(nfrom, nto, pass) : eval<0, 0, 0>(nfrom, nto, pass);
  }
}

/* ---------------------------------------------------------------------- */

template <int EVFLAG, int NEWTON_BOND, int DAMPED, class Pass>
void BondCement::eval(int nfrom, int nto, Pass &pass)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = pass.f;
  int **bondlist = neighbor->bondlist;
  const int nlocal = atom->nlocal;
  const CementLaw *laws = law.data();
  unsigned char *state_of = bond_state;
  const FastBond *fast_of = fast_bond;
  const double *gamma_type = gamma_of.data();
  double power = 0.0;    // of the dashpots, this processor's part

  for (int n = nfrom; n < nto; n++) {
    const int i1 = fast_of[n].i1;
    const int i2 = fast_of[n].i2;

    // (x1 - x2)^2 and (x2 - x1)^2 are the same to the bit, so two processors holding a copy of
    // this bond (newton_bond off) compute the same r and decide a break identically, whichever
    // way round their bond lists have it
    const double delx = x[i1][0] - x[i2][0];
    const double dely = x[i1][1] - x[i2][1];
    const double delz = x[i1][2] - x[i2][2];
    const double rsq = delx * delx + dely * dely + delz * delz;
    const double r = sqrt(rsq);

    // the common case: a 4-zone law in zone 1 or 2 at the last look and now, whose force
    // depends on r alone (see FastBond); every other bond, a broken one too, goes off it
    const double r0 = fast_of[n].r0;
    const double z2 = fast_of[n].w[0];
    if (!(r < r0 + z2)) {
      power += off_fast_path<EVFLAG, NEWTON_BOND, DAMPED>(n, delx, dely, delz, rsq, r, pass);
      continue;
    }
    int zone;
    double ebond = 0.0;
    double force_r;
    if (EVFLAG)
      force_r = cement_force<EVFLAG>(cement_law_zones(laws[bondlist[n][2]], r0), r, ebond, zone);
    else
      force_r = cement_force_near_rest(r0, fast_of[n].w, r, zone);
    state_of[n] = static_cast<unsigned char>(zone);    // a break counts under the zone before

    power += force_tail<EVFLAG, NEWTON_BOND, DAMPED>(
        pass, f, v, nlocal, i1, i2, DAMPED ? gamma_type[bondlist[n][2]] : 0.0, force_r, ebond,
        delx, dely, delz, rsq, r);
  }
  pass.power += power;
}

/* ----------------------------------------------------------------------
   bond n of the list (distance r) off the 4-zone fast path, the whole of it
   (force, dashpot, tallies): broken (nothing), a fixed node law near rest
   (its own fast path: the force from r alone), else law_general(). Returns
   the dashpot's power.
------------------------------------------------------------------------- */

template <int EVFLAG, int NEWTON_BOND, int DAMPED, class Pass>
double BondCement::off_fast_path(int n, double delx, double dely, double delz, double rsq,
                                 double r, Pass &pass)
{
  const int type = neighbor->bondlist[n][2];
  if (type <= 0) return 0.0;    // broken
  // (the atoms read here, not passed: passing them costs the fast path two moves per bond)
  const int i1 = neighbor->bondlist[n][0];
  const int i2 = neighbor->bondlist[n][1];
  const CementLaw &p = law[type];
  double ebond = 0.0;
  double force_r;
  bool damped = true;    // zones 1 to 3 (stateless: 4 is not broken, but free)
  const double d = r - p.r0;
  if (d < nodes_dfast[type]) {
    int segment;
    force_r = cement_nodes_force<EVFLAG>(p.nodes, d, ebond, segment, nodes_kend[type]);
    if (static_cast<unsigned>(bond_state[n] - 1) <= 1u)    // near rest: see `watched`
      bond_state[n] = (d < 0.0) ? ZONE_STOP : ZONE_COHESION;
  } else {
    int zone;
    force_r = law_general<EVFLAG>(n, i1, i2, type, r, ebond, zone, *pass.changes);
    if (zone < 0) return 0.0;    // broken now
    damped = (zone != ZONE_FREE);
  }
  return force_tail<EVFLAG, NEWTON_BOND, DAMPED>(pass, pass.f, atom->v, atom->nlocal, i1, i2,
                                                 damped ? gamma_of[type] : 0.0, force_r, ebond,
                                                 delx, dely, delz, rsq, r);
}

/* ----------------------------------------------------------------------
   what every evaluated bond ends with, on and off the fast paths: the force
   over r, the dashpot (none where gamma is 0), the forces on the atoms this
   processor updates and the tallies. Returns the dashpot's power. (Inline,
   and given the arrays the fast path holds: read here, or not inlined, they
   cost the damped fast path about 5 instructions per bond, callgrind.)
------------------------------------------------------------------------- */

template <int EVFLAG, int NEWTON_BOND, int DAMPED, class Pass>
inline double BondCement::force_tail(Pass &pass, double **f, double **v, int nlocal, int i1,
                                     int i2, double gamma, double force_r, double ebond,
                                     double delx, double dely, double delz, double rsq, double r)
{
  double fbond = (r > 0.0) ? force_r / r : 0.0;
  double power = 0.0;
  if (DAMPED)
    power = dashpot<NEWTON_BOND>(gamma, v, i1, i2, nlocal, delx, dely, delz, rsq, r, fbond);
  // (the force's components made once, before both tests: so the compiler keeps the indices
  // where the fast path needs them)
  const double fx = delx * fbond, fy = dely * fbond, fz = delz * fbond;
  if (NEWTON_BOND || i1 < nlocal) {
    f[i1][0] += fx;
    f[i1][1] += fy;
    f[i1][2] += fz;
  }
  if (NEWTON_BOND || i2 < nlocal) {
    f[i2][0] -= fx;
    f[i2][1] -= fy;
    f[i2][2] -= fz;
  }
  if (EVFLAG) pass.tally(i1, i2, nlocal, NEWTON_BOND, ebond, fbond, delx, dely, delz);
  return power;
}

/* ----------------------------------------------------------------------
   bond n of the list (atoms i1 i2, distance r) outside the fast paths: its
   rest length, force and energy, its new state (in the cache), and what
   must outlive the loop (found, made by apply()). zone = -1: broken now,
   no force.
------------------------------------------------------------------------- */

template <bool ENERGY>
double BondCement::law_general(int n, int i1, int i2, int type, double r, double &energy,
                               int &zone, std::vector<Change> &found)
{
  const CementLaw &p = law[type];
  const int previous = bond_state[n];
  const double r0 = cement_rest_length(p, previous != 0, fast_bond[n].r0, r);
  if (!previous && p.set) check_set_rest_length(i1, i2, type, r0);
  const double force_r = cement_law_force<ENERGY>(p, r0, r, energy, zone);

  const int state = cement_next_state(previous, zone, stateless);
  bond_state[n] = static_cast<unsigned char>(state);
  fast_bond_entry(n, type, r0, state);    // its 4-zone fast path from now on, or none
  const bool stored = cement_state_stored(previous, state);
  if (!previous || stored)
    found.push_back({n, static_cast<unsigned char>(previous), static_cast<unsigned char>(state), r0, r});
  if (stored && cement_state_breaks(state, stateless)) {
    zone = -1;
    return 0.0;
  }
  return force_r;
}

}    // namespace LAMMPS_NS

#endif
